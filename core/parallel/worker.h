#pragma once
// A worker rank of a roll-out farm: it says hello to rank 0 (its fingerprint, thread
// count, pid and host), then keeps one request out per free thread, rolls out each task
// it gets on its own oneTBB threads and sends the result back by index, until rank 0
// says stop. It prints nothing and writes no file: rank 0 does both.
#include "model/robot_model.h"
#include "parallel/channel.h"
#include "parallel/farm_options.h"
#include "parallel/fingerprint.h"

namespace pronk::parallel {

enum class ServeEnd {
  stopped,   // rank 0 finished (also right after the start, say on a bad preset)
  refused,   // rank 0 refused this rank: another build or preset (rank 0 says why)
  failed,    // this rank could not go on and told rank 0 why (rank 0 says it)
};

// `shipped` is this rank's robot model as loaded from the model file; batches put their
// joint limits on it. Null when this rank could not load it: its fingerprint then says
// so, and rank 0 refuses it or stops on its own error. Throws FarmError when rank 0
// sends nothing for the timeout (it died).
ServeEnd serve(Channel& channel, const Fingerprint& mine, int threads, const model::RobotModel* shipped,
               const FarmOptions& options = {});

}  // namespace pronk::parallel
