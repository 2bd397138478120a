// The standing tasks' weight factor: off before standing, linear over the ramp, then whole.
#include "control/standing_ramp.hpp"

#include <gtest/gtest.h>

namespace {

using pact::firmware::standing_task_ramp;

TEST(StandingTaskRamp, RisesLinearlyFromZeroToOneOverTheRamp) {
  EXPECT_EQ(standing_task_ramp(-0.001, 1.0), 0.0);
  EXPECT_EQ(standing_task_ramp(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(standing_task_ramp(0.25, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(standing_task_ramp(0.5, 2.0), 0.25);
  EXPECT_EQ(standing_task_ramp(1.0, 1.0), 1.0);
  EXPECT_EQ(standing_task_ramp(30.0, 1.0), 1.0);
  double last = 0.0;
  for (int k = 0; k <= 1500; ++k) {
    const double r = standing_task_ramp(0.001 * k, 1.0);
    EXPECT_GE(r, last);
    last = r;
  }
}

TEST(StandingTaskRamp, WithoutARampTheTasksAreWholeFromTheFirstTick) {
  EXPECT_EQ(standing_task_ramp(0.0, 0.0), 1.0);
  EXPECT_EQ(standing_task_ramp(0.0, -1.0), 1.0);
  EXPECT_EQ(standing_task_ramp(-0.001, 0.0), 0.0);
}

}  // namespace
