#pragma once
// The bytes of one input of a fuzz target's corpus (tests/fuzz/corpus/<target>/<name>):
// the regression tests feed the fuzzer's findings (regress_*) to the readers again.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace pronk::test {

inline std::string fuzz_corpus_file(const std::string& target, const std::string& name) {
  std::ifstream in(std::string(PRONK_SOURCE_DIR) + "/tests/fuzz/corpus/" + target + "/" + name, std::ios::binary);
  EXPECT_TRUE(in) << target << "/" << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace pronk::test
