#pragma once
// The bytes a roll-out task and its result travel as between the ranks of a job.
// Doubles are copied bit for bit (the ranks run one build, fingerprint.h), so a worker
// rolls out exactly the setup rank 0 made and rank 0 computes exactly the cost it would
// have computed from its own roll-out.
//
// What travels:
//   batch:  the model's joint limits (a curriculum stage; the rest of the model is the
//           shipped file every rank loads), every setup as its visit() scalars plus the
//           knot counts, the scenarios field by field, the roll-out length
//   result: the RolloutMetrics fields rollout_cost (optimize/cost.cpp) reads, the ones
//           the optimizer's history records (flight fraction, mean speed), the ones the
//           stress table shows (fall time and reason, speeds, lowest base height), and
//           whether the obstacle was reached; every other field arrives at its default.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/byte_wire.h"
#include "rollout/batch.h"

namespace pronk::parallel {

struct WireError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using WireWriter = io::ByteWriter;

// Reads what a WireWriter wrote, in the same order; throws WireError past the end.
class WireReader : public io::ByteReader<WireError> {
 public:
  explicit WireReader(std::string_view bytes) : io::ByteReader<WireError>(bytes, "a farm message") {}
};

void write_setup(WireWriter& w, const rollout::Setup& s);
rollout::Setup read_setup(WireReader& r);
void write_scenario(WireWriter& w, const rollout::Scenario& s);
rollout::Scenario read_scenario(WireReader& r);
void write_result(WireWriter& w, const rollout::ScenarioResult& r);
rollout::ScenarioResult read_result(WireReader& r);

// A batch as a worker holds it: it owns what its RolloutBatch view points to.
struct ReceivedBatch {
  explicit ReceivedBatch(model::RobotModel m) : model(std::move(m)) {}
  model::RobotModel model;
  std::vector<rollout::Setup> setups;
  std::optional<std::vector<rollout::Scenario>> scenarios;
  double seconds = 0.0;
  rollout::RolloutBatch view() const { return {&model, &setups, scenarios ? &*scenarios : nullptr, seconds}; }
};

void write_batch(WireWriter& w, const rollout::RolloutBatch& b);
// `shipped` is this rank's copy of the robot model file; the batch's joint limits go on
// it. Throws WireError when the batch's model differs from it beyond those limits.
ReceivedBatch read_batch(WireReader& r, const model::RobotModel& shipped);

}  // namespace pronk::parallel
