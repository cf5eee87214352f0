#pragma once
// Telemetry: one CSV row per control tick of a Simulation, for pandas, PlotJuggler or a
// spreadsheet. What the controller was told (command), what it believed (the estimate)
// and what was true (the physics), per joint what was asked and what arrived, per foot
// what was planned and what happened. Column names carry their units; the columns are
// listed in docs/telemetry.md.
#include <filesystem>
#include <string>
#include <vector>

#include "rollout/simulation.h"

namespace pronk::rollout {

class TraceRecorder {
 public:
  TraceRecorder();
  // Call after every Simulation::step(); a row is kept when the step ran a control tick.
  void record(const Simulation& sim);
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  // Every row's values at full precision, row after row (rows() x columns().size()): what
  // the Python module hands out as arrays. The CSV rounds them to 6 digits.
  const std::vector<double>& values() const { return values_; }
  // The CSV text: a header line, then the rows.
  std::string csv() const;
  // Writes csv() atomically. Throws io::IoError naming the file.
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::size_t rows_ = 0;
};

}  // namespace pronk::rollout
