// The firmware's controller on the simulated plant, through the HAL, in lockstep. What holds
// today: seated balancing with the bar held (also with model and sensor errors), the helping
// partner's pull detected at the right time and the robot loading its feet. The full stand-up
// does not yet succeed (see docs/simulation.md), so it is not asserted here.
#include <gtest/gtest.h>

#include <cmath>

#include "sit_to_stand_run.hpp"

namespace {

using pact::demo::RunOptions;
using pact::demo::RunSummary;
using pact::partner::PartnerMode;

void expect_balanced_seated(const RunSummary& r) {
  EXPECT_EQ(r.faults, 0u);
  ASSERT_FALSE(r.records.empty());
  const auto& end = r.records.back();
  EXPECT_EQ(end.state, 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(end.com_m[k], end.com_desired_m[k], 0.015) << k;
  EXPECT_LT(r.max_base_tilt_rad, 10.0 * M_PI / 180.0);
  EXPECT_GT(end.chair_force_N, 100.0) << "still sitting on the chair";
  EXPECT_LE(r.max_torque_over_limit_Nm, 0.0);
}

TEST(SitToStandSim, BalancesSeatedWithThePartnerHoldingTheBar) {
  RunOptions o;
  o.partner = PartnerMode::kPassive;
  o.duration_s = 3.0;
  expect_balanced_seated(pact::demo::run_sit_to_stand(o));
}

TEST(SitToStandSim, BalancesSeatedWithFivePercentMassErrorAndSensorNoise) {
  RunOptions o;
  o.partner = PartnerMode::kPassive;
  o.duration_s = 3.0;
  o.robot_mass_error = 0.05;
  o.sensor_noise = true;
  expect_balanced_seated(pact::demo::run_sit_to_stand(o));
}

// The pull ramps from 2 s to 4 s; state 1 may end only after 3 s, once both hands feel 10 N.
TEST(SitToStandSim, TheHelpingPullStartsTheCoMMoveAfterThreeSeconds) {
  RunOptions o;
  o.duration_s = 4.0;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_GE(r.states.size(), 2u);
  EXPECT_EQ(r.states[1].state, 2);
  EXPECT_GT(r.states[1].time_s, 3.0);
  EXPECT_LT(r.states[1].time_s, 4.0);
  EXPECT_GT(r.peak_hand_force_N, 10.0);
}

TEST(SitToStandSim, WithHelpTheFeetTakeTheWeightAndStateThreeStarts) {
  RunOptions o;
  o.duration_s = 6.0;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_GE(r.states.size(), 3u);
  EXPECT_EQ(r.states[2].state, 3);
  EXPECT_GE(r.states[2].time_s - r.states[1].time_s, 1.5);  // the state's minimum time
}

TEST(SitToStandSim, APassivePartnerNeverTriggersTheMove) {
  RunOptions o;
  o.partner = PartnerMode::kPassive;
  o.duration_s = 3.5;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_EQ(r.states.size(), 1u);
  EXPECT_EQ(r.states[0].state, 1);
}

}  // namespace
