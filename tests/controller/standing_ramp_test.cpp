// The standing tasks' weight factor (off before standing, linear over the ramp, then whole) and
// the standing posture task's stiffness for each joint.
#include "control/standing_ramp.hpp"

#include "control/controller_config.hpp"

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

// A joint's stiffness in torque units, M_jj k_j, is at least the floor (twice the boards'
// Coulomb torque over 3 degrees, 12 N m/rad): an ankle (0.002 kg m^2) gets k_j = 6000 1/s^2 and
// a hip (0.5 kg m^2) 24; only a joint heavier than 1.2 kg m^2, none of this robot's, keeps the
// task's 10 1/s^2.
TEST(StandingPostureTask, EachJointIsAtLeastAsStiffAsTheFloor) {
  const pact::firmware::StandingPostureTask g;
  EXPECT_DOUBLE_EQ(g.min_stiffness_Nm_rad, 2.0 * 0.3 / 0.05);
  EXPECT_DOUBLE_EQ(g.stiffness_1_s2_for(0.002), 6000.0);
  EXPECT_DOUBLE_EQ(g.stiffness_1_s2_for(0.5), 24.0);
  EXPECT_DOUBLE_EQ(g.stiffness_1_s2_for(1.2), 10.0);
  EXPECT_DOUBLE_EQ(g.stiffness_1_s2_for(3.0), 10.0);
  for (double inertia : {1e-4, 0.003, 0.1, 0.5, 2.0}) {
    EXPECT_GE(inertia * g.stiffness_1_s2_for(inertia), g.min_stiffness_Nm_rad - 1e-12) << inertia;
    EXPECT_GE(g.stiffness_1_s2_for(inertia), g.stiffness_1_s2) << inertia;
  }
}

}  // namespace
