// Preset files as the fuzzer (tests/fuzz/fuzz_preset.cpp) feeds them: the inputs in
// tests/fuzz/corpus/preset/regress_* each once crashed a reader or gave a message that was
// not one readable line. Each must give a PresetError whose every message is one line.
#include <gtest/gtest.h>

#include "fuzz_corpus.h"

#include <fstream>
#include <sstream>
#include <string>

#include "preset/preset.h"

using namespace pronk;

namespace {

std::string corpus_file(const std::string& name) { return pronk::test::fuzz_corpus_file("preset", name); }

// The one message of parsing `text`, which must fail with one readable line.
std::string error_of(const std::string& text) {
  try {
    preset::parse(text, "p.json");
  } catch (const preset::PresetError& e) {
    std::string all;
    for (const auto& f : e.errors()) {
      for (const char c : f.message) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << f.message;
      EXPECT_LE(f.message.size(), 310u) << f.message;
      all += f.message + "|";
    }
    return all;
  }
  ADD_FAILURE() << "no error";
  return {};
}

}  // namespace

TEST(PresetOutsideData, UnknownKeyWithControlCharactersIsQuotedOnOneLine) {
  const std::string m = error_of(corpus_file("regress_control_char_key.json"));
  EXPECT_NE(m.find("moti\\x7fn\\x0a is not a known field"), std::string::npos) << m;
  EXPECT_NE(m.find("x\\x1b[31m is not a known field"), std::string::npos) << m;
}

TEST(PresetOutsideData, NumberBeyondDoubleRangeNamesTheNumber) {
  const std::string m = error_of(corpus_file("regress_number_overflow.json"));
  EXPECT_NE(m.find("the number 1e999 is beyond the range of a double"), std::string::npos) << m;
}

TEST(PresetOutsideData, HugeFiniteCycleIsRefusedByItsRange) {
  // 1e300 s was a hang of `pronk gait` (the figures step through every touch-down).
  const std::string m = error_of(corpus_file("regress_huge_cycle.json"));
  EXPECT_NE(m.find("gait.cycle_fore_s"), std::string::npos) << m;
}

TEST(PresetOutsideData, BytesThatAreNotUtf8GiveOneLine) {
  const std::string m = error_of(corpus_file("regress_bad_utf8.json"));
  EXPECT_NE(m.find("not valid JSON"), std::string::npos) << m;
}

TEST(PresetOutsideData, DeepNestingGivesOneLine) {
  EXPECT_NE(error_of(corpus_file("regress_deep_nesting.json")), "");
  // Far deeper than the corpus keeps (it would slow the fuzzer): no stack overflow either.
  const std::string deep = R"({"schema": 1, "motion": )" + std::string(200000, '[') + std::string(200000, ']') + "}";
  EXPECT_NE(error_of(deep).find("nest deeper than 64 levels"), std::string::npos);
}

TEST(PresetOutsideData, HugeFilesAndFoldersGiveOneLine) {
  const auto message_of = [](const std::string& path) {
    try {
      preset::load(path);
    } catch (const preset::PresetError& e) {
      EXPECT_EQ(e.errors().size(), 1u);
      return std::string(e.what());
    }
    ADD_FAILURE() << path;
    return std::string();
  };
  EXPECT_EQ(message_of("/dev/zero"), "/dev/zero: is larger than 64 MiB, more than any preset file");
  EXPECT_EQ(message_of(PRONK_SOURCE_DIR), std::string(PRONK_SOURCE_DIR) + ": is a directory, expected preset file");
}
