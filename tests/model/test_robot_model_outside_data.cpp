// The URDF loader on outside data as the fuzzer (tests/fuzz/fuzz_urdf.cpp) feeds it: every
// refusal is one line naming the file, whatever bytes the file holds.
#include <gtest/gtest.h>

#include "fuzz_corpus.h"

#include <fstream>
#include <sstream>
#include <string>

#include "model/robot_model.h"

using namespace pronk::model;

namespace {

std::string error_of(const std::string& xml) {
  try {
    RobotModel::parse(xml, "r.urdf");
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("r.urdf: ", 0), 0u) << m;
    for (const char c : m) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << m;
    return m;
  }
  ADD_FAILURE() << "no error for " << xml;
  return {};
}

}  // namespace

TEST(RobotModelOutsideData, MalformedTextGivesOneLine) {
  EXPECT_NE(error_of("").find("not a valid URDF"), std::string::npos);
  EXPECT_NE(error_of("\xff\xfe<\x1b[2J").find("not a valid URDF"), std::string::npos);
  // A valid URDF of one link that is not a quadruped; its name quoted as one line.
  const std::string m = error_of("<robot name=\"r\"><link name=\"ba\nse\x7f\"/></robot>");
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(RobotModelOutsideData, HugeFileGivesOneLine) {
  try {
    RobotModel::load("/dev/zero");
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: is larger than 64 MiB, more than any URDF robot model");
  }
}

namespace {
std::string corpus_file(const std::string& name) { return pronk::test::fuzz_corpus_file("urdf", name); }
}  // namespace

// The fuzzer's finding: a box of size 0 was accepted (and reached Bullet and the renderer).
TEST(RobotModelOutsideData, ShapesOfSizeZeroOrNanNameTheLink) {
  EXPECT_NE(error_of(corpus_file("regress_zero_box_size.urdf")).find("link LF_THIGH: a visual box needs a size of three finite numbers > 0"),
            std::string::npos);
  EXPECT_NE(error_of(corpus_file("regress_fuzzer_zero_box.urdf")).find("r.urdf: "), std::string::npos);
  const std::string m = error_of(corpus_file("regress_nan_sphere.urdf"));
  EXPECT_NE(m.find("foot link LF_FOOT needs a sphere collision of finite radius > 0"), std::string::npos) << m;
}
