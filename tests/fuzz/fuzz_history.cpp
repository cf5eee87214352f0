// libFuzzer target: the history CSV reader of `pronk plot` on arbitrary text. It returns
// rows the plot can draw (finite, whole evaluations, best-so-far not rising) or throws
// HistoryError with one readable line naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "optimize/history_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pronk;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.csv";
  optimize::CostHistory h;
  try {
    h = optimize::parse_history(text, source);
  } catch (const optimize::HistoryError& e) {
    fuzz::check_message(e.what(), source);
    return 0;
  }
  fuzz::check(!h.cost.empty(), "a history without rows was accepted");
  fuzz::check(h.evaluation.size() == h.cost.size() && h.best.size() == h.cost.size(), "columns of different lengths");
  fuzz::check(h.falls >= 0 && h.falls <= static_cast<int>(h.cost.size()), "more falls than rows");
  for (std::size_t i = 0; i < h.cost.size(); ++i) {
    fuzz::check(std::isfinite(h.cost[i]) && std::isfinite(h.best[i]), "a cost the plot cannot draw");
    fuzz::check(h.evaluation[i] >= 1 && h.evaluation[i] == std::floor(h.evaluation[i]), "evaluation not a whole number >= 1");
    fuzz::check(h.best[i] <= h.cost[i] && (i == 0 || h.best[i] <= h.best[i - 1]), "best so far is not the running minimum");
  }
  return 0;
}
