// The QP check at full size: 1000 random stance configurations, the active-set
// solution against Ipopt with the same pyramid and with the exact cone (about 10 s).
#include <gtest/gtest.h>

#include "stance_cases.h"

namespace pronk::control {
namespace {

TEST(ForceDistributionIpopt, ThousandRandomStances) { test::check_against_ipopt(1000, 2); }

}  // namespace
}  // namespace pronk::control
