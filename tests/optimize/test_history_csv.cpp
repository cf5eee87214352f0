// The history CSV of `pronk optimize --history` and `pronk plot`: what the writer writes
// the reader reads back, and every kind of bad file gives one line naming the row. The
// tests/fuzz/corpus/history/regress_* inputs are the fuzzer's (tests/fuzz/fuzz_history.cpp).
#include <gtest/gtest.h>

#include "fuzz_corpus.h"

#include <fstream>
#include <sstream>
#include <string>

#include "optimize/gait_optimizer.h"
#include "optimize/history_csv.h"

using namespace pronk;
using optimize::HistoryError;

namespace {

const std::string kHeader = "evaluation,generation,stage,cost,fell,flight_fraction,mean_speed_mps\n";

std::string corpus_file(const std::string& name) { return pronk::test::fuzz_corpus_file("history", name); }

std::string error_of(const std::string& text) {
  try {
    optimize::parse_history(text, "h.csv");
  } catch (const HistoryError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("h.csv: ", 0), 0u) << m;
    for (const char c : m) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << m;
    return m;
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

}  // namespace

TEST(HistoryCsv, ReadsWhatTheWriterWrites) {
  optimize::RolloutRecord a, b;
  a.evaluation = 1;
  a.cost.total = 12.5;
  a.fell = true;
  a.x = Eigen::VectorXd::Constant(2, 0.25);
  b.evaluation = 2;
  b.generation = 1;
  b.cost.total = 3.0;
  b.x = Eigen::VectorXd::Constant(2, 0.5);
  const std::string text = optimize::history_header({"p1", "p2"}) + optimize::history_row(a) + optimize::history_row(b);
  EXPECT_EQ(text.rfind(std::string(optimize::kHistoryHeader), 0), 0u);
  const auto h = optimize::parse_history(text, "h.csv");
  ASSERT_EQ(h.cost.size(), 2u);
  EXPECT_EQ(h.evaluation[1], 2.0f);
  EXPECT_EQ(h.cost[0], 12.5f);
  EXPECT_EQ(h.best[1], 3.0f);
  EXPECT_EQ(h.falls, 1);
  EXPECT_EQ(optimize::history_row_evaluation(optimize::history_row(b)), 2);
  EXPECT_EQ(optimize::history_row_evaluation("x,1"), 0);
}

TEST(HistoryCsv, CrlfLinesAreRead) {
  const auto h = optimize::parse_history("evaluation,generation,stage,cost,fell\r\n1,0,0,2.5,0\r\n", "h.csv");
  EXPECT_EQ(h.cost.size(), 1u);
}

TEST(HistoryCsv, BadFilesNameTheRowAndField) {
  EXPECT_NE(error_of("a,b,c\n1,2,3\n").find("not a pronk optimize history"), std::string::npos);
  EXPECT_NE(error_of(kHeader).find("has no roll-outs"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "1,1,0\n").find("row 2 has 3 columns, expected at least 5"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,0,1,0\n").find("row 2: evaluation must be a whole number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "1.5,1,0,1,0\n").find("row 2: evaluation"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "1,1,0,1,2\n").find("row 2: fell must be 0 or 1"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "1,1,0,inf,0\n").find("row 2: cost must be a finite number"), std::string::npos);
}

TEST(HistoryCsv, FuzzerFindingsGiveOneLine) {
  EXPECT_NE(error_of(corpus_file("regress_nan_cost.csv")).find("row 3: cost must be a finite number"), std::string::npos);
  // A cost a float (what the plot draws) cannot hold.
  EXPECT_NE(error_of(corpus_file("regress_huge_cost.csv")).find("row 2: cost must be a finite number"), std::string::npos);
  EXPECT_NE(error_of(corpus_file("regress_control_char.csv")).find("row 2: cost"), std::string::npos);
}

TEST(HistoryCsv, ReadHistoryNamesTheFile) {
  try {
    optimize::read_history("/nonexistent/h.csv");
    ADD_FAILURE();
  } catch (const HistoryError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/h.csv: cannot be read: No such file or directory");
  }
}

// A robust run's records carry two more terms than a nominal roll-out's: every row still
// has one value per header column, each under its own name.
TEST(HistoryCsv, EveryRowHasTheHeadersColumnsWhateverTermsItCarries) {
  optimize::RolloutRecord nominal, robust;
  nominal.evaluation = 1;
  nominal.cost.terms = {{"fall", 0.0}, {"torque_squared", 0.5}};
  nominal.x = Eigen::VectorXd::Constant(1, 0.25);
  robust = nominal;
  robust.evaluation = 2;
  robust.cost.terms["nominal_feasibility"] = 42.0;
  robust.cost.terms["robust_over_nominal"] = 7.0;
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream in(line.substr(0, line.find('\n')));
    for (std::string x; std::getline(in, x, ',');) f.push_back(x);
    return f;
  };
  const auto header = split(optimize::history_header({"p1"}));
  const auto a = split(optimize::history_row(nominal)), b = split(optimize::history_row(robust));
  ASSERT_EQ(a.size(), header.size());
  ASSERT_EQ(b.size(), header.size());
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << name << " is not a column";
    return std::size_t{0};
  };
  EXPECT_EQ(b[column("term.nominal_feasibility")], "42");
  EXPECT_EQ(b[column("term.robust_over_nominal")], "7");
  EXPECT_EQ(a[column("term.nominal_feasibility")], "0");
  EXPECT_EQ(b[column("term.torque_squared")], "0.5");
  EXPECT_EQ(b[column("p1")], "0.25");
}
