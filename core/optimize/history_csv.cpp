#include "optimize/history_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "io/one_line.h"
#include "io/read_file.h"
#include "optimize/cost.h"
#include "optimize/gait_optimizer.h"
#include "optimize/settings.h"

namespace pronk::optimize {
namespace {

// pronk optimize writes one row per roll-out, at most its largest budget.
constexpr long kMaxRows = kMaxEvaluations;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw HistoryError(io::one_line(source + ": " + what));
}

// The next line of `text` from `at` (without its "\n" or "\r\n"); false at the end.
bool next_line(std::string_view text, std::size_t& at, std::string_view& line) {
  if (at >= text.size()) return false;
  const std::size_t nl = text.find('\n', at);
  const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
  line = text.substr(at, end - at);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  at = nl == std::string_view::npos ? text.size() : nl + 1;
  return true;
}

// The leading whole number of `field`, 0 if there is none or it is out of range.
long leading_evaluation(std::string_view field) {
  long v = 0;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  return r.ec == std::errc() && v >= 1 && v <= kMaxRows ? v : 0;
}

}  // namespace

long history_row_evaluation(std::string_view row) { return leading_evaluation(row.substr(0, row.find(','))); }

std::vector<std::string> history_term_names() {
  std::vector<std::string> names;
  for (const auto& [name, v] : rollout_cost({}, 1.0, {}, {}).terms) names.push_back(name);
  for (const char* name : kRobustCostTerms) names.emplace_back(name);
  return names;
}

std::string history_header(const std::vector<std::string>& free_names) {
  std::string out = std::string(kHistoryHeader) + ",flight_fraction,mean_speed_mps";
  for (const auto& name : history_term_names()) out += ",term." + name;
  for (const auto& name : free_names) out += "," + name;
  return out + "\n";
}

std::string history_row(const RolloutRecord& r) {
  char buf[64];
  std::string out = std::to_string(r.evaluation) + "," + std::to_string(r.generation) + "," + std::to_string(r.stage) + ",";
  std::snprintf(buf, sizeof buf, "%.10g,%d,%.6g,%.6g", r.cost.total, r.fell ? 1 : 0, r.flight_fraction, r.mean_speed_mps);
  out += buf;
  static const std::vector<std::string> terms = history_term_names();
  for (const auto& name : terms) {
    const auto it = r.cost.terms.find(name);
    std::snprintf(buf, sizeof buf, ",%.8g", it == r.cost.terms.end() ? 0.0 : it->second);
    out += buf;
  }
  for (Eigen::Index k = 0; k < r.x.size(); ++k) {
    std::snprintf(buf, sizeof buf, ",%.10g", r.x[k]);
    out += buf;
  }
  return out + "\n";
}

CostHistory parse_history(std::string_view text, const std::string& source) {
  std::size_t at = 0;
  std::string_view line;
  if (!next_line(text, at, line) || !line.starts_with(kHistoryHeader))
    fail(source, "not a pronk optimize history (expected the header " + std::string(kHistoryHeader) + ",...)");
  CostHistory h;
  float best = std::numeric_limits<float>::infinity();
  long row = 1;
  while (next_line(text, at, line)) {
    ++row;
    if (row - 1 > kMaxRows)
      fail(source, "has more than " + std::to_string(kMaxRows) + " rows, more than a pronk optimize run writes");
    const std::string where = "row " + std::to_string(row);
    std::string_view field[5];
    std::size_t start = 0;
    for (int k = 0; k < 5; ++k) {
      if (start > line.size())
        fail(source, where + " has " + std::to_string(k) + " columns, expected at least 5 (evaluation,generation,stage,cost,fell)");
      const std::size_t comma = line.find(',', start);
      const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
      field[k] = line.substr(start, end - start);
      start = end + 1;
    }
    const long evaluation = leading_evaluation(field[0]);
    if (evaluation == 0 || field[0].find_first_not_of("0123456789") != std::string_view::npos)
      fail(source, where + ": evaluation must be a whole number in [1, " + std::to_string(kMaxRows) + "]");
    double cost = 0.0;
    const auto c = std::from_chars(field[3].data(), field[3].data() + field[3].size(), cost);
    // The plot draws floats: a cost beyond their range cannot be drawn either.
    if (c.ec != std::errc() || c.ptr != field[3].data() + field[3].size() || !std::isfinite(cost) ||
        std::fabs(cost) > std::numeric_limits<float>::max())
      fail(source, where + ": cost must be a finite number (within +-3.4e38)");
    if (field[4] != "0" && field[4] != "1") fail(source, where + ": fell must be 0 or 1");
    const float cf = static_cast<float>(cost);
    best = std::min(best, cf);
    h.evaluation.push_back(static_cast<float>(evaluation));
    h.cost.push_back(cf);
    h.best.push_back(best);
    h.falls += field[4] == "1";
  }
  if (h.cost.empty()) fail(source, "has no roll-outs");
  return h;
}

CostHistory read_history(const std::filesystem::path& path) {
  std::string text;
  try {
    text = io::read_text_file(path, kMaxHistoryBytes, "pronk optimize history");
  } catch (const io::IoError& e) {
    throw HistoryError(e.what());
  }
  return parse_history(text, path.string());
}

}  // namespace pronk::optimize
