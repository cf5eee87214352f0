// io::one_line (messages that quote outside data stay one readable line) and
// io::read_file (a folder, a missing file or a file over the cap give one line).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "io/json_depth.h"
#include "io/one_line.h"
#include "io/read_file.h"
#include "process_temp_dir.h"

using namespace pronk;

namespace {
constexpr char kTempStem[] = "test_io_read_tmp";
std::filesystem::path temp_dir() { return pronk::test::process_temp_dir<kTempStem>(); }
}  // namespace

TEST(OneLine, KeepsPrintableTextAndUtf8) {
  EXPECT_EQ(io::one_line("p.json: motion.x is not a known field"), "p.json: motion.x is not a known field");
  EXPECT_EQ(io::one_line("Länge 1 µm, 足 🦵"), "Länge 1 µm, 足 🦵");
}

TEST(OneLine, EscapesControlCharactersAndBytesThatAreNotUtf8) {
  EXPECT_EQ(io::one_line("a\nb\tc\x1b[31md\x7f"), "a\\x0ab\\x09c\\x1b[31md\\x7f");
  EXPECT_EQ(io::one_line(std::string("nul\0end", 7)), "nul\\x00end");
  // A lone continuation byte, an overlong '/', a surrogate, a cut-off sequence.
  EXPECT_EQ(io::one_line("\x80|\xc0\xaf|\xed\xa0\x80|\xe2\x82"), "\\x80|\\xc0\\xaf|\\xed\\xa0\\x80|\\xe2\\x82");
}

TEST(OneLine, CutsLongMessages) {
  const std::string m = io::one_line(std::string(5000, 'k'), 300);
  EXPECT_EQ(m, std::string(300, 'k') + "...");
  EXPECT_EQ(io::one_line(std::string(300, 'k'), 300), std::string(300, 'k'));
}

TEST(ReadFile, ReadsTheBytes) {
  const auto path = temp_dir() / "a.txt";
  std::ofstream(path, std::ios::binary) << std::string("x\0y\n", 4);
  EXPECT_EQ(io::read_file(path, 100, "test file"), std::string("x\0y\n", 4));
}

// A text reader stops at the first NUL byte: /dev/zero is refused at once, not after the cap.
TEST(ReadFile, ATextReaderRefusesNulBytesAtOnce) {
  const auto path = temp_dir() / "b.txt";
  std::ofstream(path, std::ios::binary) << std::string("evaluation\n\0x", 13);
  try {
    io::read_text_file(path, 100, "pronk optimize history");
    ADD_FAILURE() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": holds a NUL byte at byte 11, expected a text pronk optimize history");
  }
  try {
    io::read_text_file("/dev/zero", std::size_t{4} << 30, "pronk optimize history");
    ADD_FAILURE() << "no error for /dev/zero";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: holds a NUL byte at byte 0"), std::string::npos) << e.what();
  }
}

TEST(ReadFile, RefusesFoldersMissingFilesAndFilesOverTheCap) {
  const auto expect_error = [](const std::filesystem::path& p, std::size_t cap, const std::string& part) {
    try {
      io::read_file(p, cap, "pronk optimize checkpoint");
      ADD_FAILURE() << "no error for " << p;
    } catch (const io::IoError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p.string() + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(part), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  };
  expect_error(temp_dir(), 100, "is a directory, expected pronk optimize checkpoint");
  expect_error(temp_dir() / "missing.json", 100, "cannot be read: No such file or directory");
  const auto big = temp_dir() / "big.bin";
  std::ofstream(big, std::ios::binary) << std::string((3u << 20) + 1, 'z');
  expect_error(big, 3u << 20, "is larger than 3 MiB, more than any pronk optimize checkpoint");
  // A device that never ends: the cap stops it.
  expect_error("/dev/zero", 1u << 20, "is larger than 1 MiB");
}

TEST(JsonDepth, CountsArraysAndObjectsOutsideStrings) {
  EXPECT_EQ(io::json_nesting_depth("1"), 0u);
  EXPECT_EQ(io::json_nesting_depth(R"({"a": [1, {"b": []}]})"), 4u);
  EXPECT_EQ(io::json_nesting_depth(R"({"[[[": "\"[{"})"), 1u);
  EXPECT_EQ(io::json_nesting_depth(std::string(100000, '[')), 100000u);
}
