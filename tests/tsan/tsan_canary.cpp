// The TSan stage's canary: a data race in pronk's code on purpose, which the
// ThreadSanitizer build must report (tests/tsan.cmake expects the report, so the stage
// fails if TSan stops seeing races in pronk's libraries, e.g. a lost -fsanitize=thread
// or a suppression that covers pronk frames).
//
// Two threads record into one gait::ContactStrip with nothing ordering them. The second
// starts only after the first has finished in wall time (a sleep, which orders nothing
// for TSan), so the two never actually overlap: the program cannot crash or corrupt the
// strip, and exits 0 without TSan; only the missing happens-before is there to report.
#include <chrono>
#include <cstdio>
#include <thread>

#include "gait/contact_strip.h"
#include "gait/schedule.h"

int main() {
  using namespace std::chrono_literals;
  pronk::gait::ApsParams aps;
  pronk::gait::ContactStrip strip;  // shared, unguarded: the race
  auto record = [&](double t0) {
    for (double t = t0; t < t0 + 0.2; t += 0.01)
      strip.add(aps, pronk::gait::schedule_at(aps, t), {true, false, true, false});
  };
  std::thread first([&] { record(0.0); });
  std::thread second([&] {
    std::this_thread::sleep_for(200ms);
    record(0.2);
  });
  first.join();
  second.join();
  std::printf("tsan_canary: %zu samples; without TSan this race goes unnoticed\n", strip.samples(0).size());
  return 0;
}
