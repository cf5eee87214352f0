// The active-set force distribution runs in every control tick of every roll-out, with
// rollouts in parallel: it must not touch the heap. This executable counts malloc calls
// (Eigen and operator new both end there) around solves of varied problems.
// AddressSanitizer owns malloc, so the count is only taken in uninstrumented builds
// (gcc says so with __SANITIZE_ADDRESS__, clang with __has_feature).
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "control/force_distribution.h"
#include "stance_cases.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PRONK_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(PRONK_ASAN)
#define PRONK_COUNT_MALLOC 0
#else
#define PRONK_COUNT_MALLOC 1
namespace {
std::atomic<long> g_mallocs{0};
}
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);
extern "C" void* malloc(std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
#endif

namespace pronk::control {
namespace {

TEST(ForceDistributionAlloc, ActiveSetSolveNeverAllocates) {
#if !PRONK_COUNT_MALLOC
  GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
#else
  const model::RobotModel robot = model::RobotModel::load_default();
  test::Random rng(9);
  std::vector<ForceDistributionProblem> problems;
  for (int c = 0; c < 200; ++c) problems.push_back(test::random_problem(robot, rng));
  // Degenerate ones too: no stance leg and infeasible limits (the relaxation path).
  problems.push_back(ForceDistributionProblem{});
  ForceDistributionProblem infeasible = problems[0];
  for (int i = 0; i < infeasible.num_feet; ++i) {
    TorqueLimits t;
    t.jacobian = Mat3::Identity() * 0.3;
    t.tau_min = Vec3::Constant(-0.01);
    t.tau_max = Vec3::Constant(0.01);
    infeasible.feet[i].torque_limits = t;
    infeasible.feet[i].f_min = 20.0;
  }
  problems.push_back(infeasible);

  // Sanity check that the counter sees allocations at all.
  const long before_probe = g_mallocs.load();
  std::vector<double>* probe = new std::vector<double>(100);
  delete probe;
  ASSERT_GT(g_mallocs.load(), before_probe);

  const ActiveSetForceSolver solver;
  int changes = 0, relaxed = 0;
  const long before = g_mallocs.load();
  for (const ForceDistributionProblem& p : problems) {
    const ForceDistributionResult r = solver.solve(p);
    changes += r.iterations;
    relaxed += r.status == ForceDistributionStatus::InfeasibleLeastViolation;
  }
  EXPECT_EQ(g_mallocs.load() - before, 0);
  EXPECT_GT(changes, 200);   // the active set did change, not only trivial solves
  EXPECT_EQ(relaxed, 1);
#endif
}

}  // namespace
}  // namespace pronk::control
