#pragma once
// Writing and reading the history CSV that `pronk optimize --history` writes (one row per roll-out:
// evaluation, generation, stage, cost, fell, ...): the columns `pronk plot` draws. Kept out
// of the app so the fuzz target (tests/fuzz/fuzz_history.cpp) links it without GL.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pronk::optimize {

// Why a history could not be read: one line, "<source>: <what is wrong and where>".
class HistoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CostHistory {
  std::vector<float> evaluation, cost, best;   // per row; best = the lowest cost so far
  int falls = 0;                               // rows with fell = 1
};

// The header every history starts with; more columns follow it.
inline constexpr std::string_view kHistoryHeader = "evaluation,generation,stage,cost,fell";

struct RolloutRecord;

// Writing, as pronk optimize does: the header line (with the cost terms and the free
// parameters' names) and one roll-out's row, each with its "\n".
std::string history_header(const std::vector<std::string>& free_names);
// The cost terms a history has a column for ("term.NAME"), in column order: every term of
// rollout_cost, then the robust cost's own (robust_over_nominal, nominal_feasibility;
// 0 in a run without scenarios). Every row has all of them, so the columns line up
// whatever terms a record carries.
std::vector<std::string> history_term_names();
std::string history_row(const RolloutRecord& r);

// The evaluation a row starts with, 0 if it starts with no whole number in range (how a
// resumed run finds the rows past its checkpoint).
long history_row_evaluation(std::string_view row);

// Parses the text of a history; `source` names it in messages. Throws HistoryError.
CostHistory parse_history(std::string_view text, const std::string& source);
// Reads and parses the file at `path` (at most kMaxHistoryBytes). Throws HistoryError.
CostHistory read_history(const std::filesystem::path& path);

// A longer run than any budget pronk optimize accepts would write (10^7 rows of a few
// hundred bytes would still fit): beyond it the file is not a history.
inline constexpr std::size_t kMaxHistoryBytes = std::size_t{4} << 30;

}  // namespace pronk::optimize
