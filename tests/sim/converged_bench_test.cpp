// The controller on the converged bench (the defaults: sim::PlantConfig{}, a partner that
// pulls with a force, the firmware's force filter): what the partner does to the robot seated,
// the state machine's transitions on it, and the stand-up (docs/simulation.md, "The controller
// on the converged bench").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pact_icub_model.hpp"
#include "sit_to_stand_run.hpp"

namespace {

using pact::demo::RunOptions;
using pact::demo::RunSummary;
using pact::partner::PartnerMode;

RunOptions converged_run(PartnerMode partner, double duration_s) {
  RunOptions o;
  o.experiment.partner = partner;
  o.duration_s = duration_s;
  return o;
}

// The helping run of 14 s with 5 % mass error, `seed` choosing which links are heavier.
RunOptions with_mass_error(unsigned seed) {
  RunOptions o = converged_run(PartnerMode::kHelping, 14.0);
  o.experiment.robot_mass_error = 0.05;
  o.experiment.robot_mass_error_seed = seed;
  return o;
}

// State 1 ends on the partner's pull, the state machine reading its 50 ms force average: before
// state 2 the hands' mean pull is over the threshold, not a noisy sample of a weak one.
TEST(ConvergedBench, StateOneEndsOnThePartnersPullNotOnSensorNoise) {
  const RunSummary r = pact::demo::run_sit_to_stand(converged_run(PartnerMode::kHelping, 4.0));
  ASSERT_GE(r.states.size(), 2u);
  EXPECT_EQ(r.states[1].state, 2);
  EXPECT_GT(r.states[1].time_s, 3.0);
  EXPECT_GT(r.force_filter_time_constant_s, 0.0) << "the firmware's filter, not single samples";
  for (int h = 0; h < 2; ++h) {
    EXPECT_GT(r.pull_before_lean_N[h], r.hand_pull_threshold_N) << "hand " << h;
  }
  // The pull is over the threshold for the whole last half second of state 1, not only at its
  // end (14.5 N at the least; twice the threshold, as the issue asks, it is not yet).
  double min_pull_N = 1e9;
  for (const auto& t : r.records) {
    if (t.time_s < r.states[1].time_s - 0.5 || t.time_s >= r.states[1].time_s) continue;
    min_pull_N = std::min({min_pull_N, t.hand_force_x_N[0], t.hand_force_x_N[1]});
  }
  EXPECT_GT(min_pull_N, r.hand_pull_threshold_N);
}

// The stand-up with a helper: the interval verdict of the summary (RunSummary::stood_up over
// the final 2 s) and, on the same window, the tighter bounds of a robot that stands: the pelvis
// within 3 degrees of upright, the CoM within 1 cm of its reference (the plant's CoM, 3-D), no
// torque over its limit, nothing on the chair.
void expect_standing(const RunSummary& r, const char* what) {
  ASSERT_EQ(r.states.size(), 4u) << what;
  EXPECT_EQ(r.faults, 0u) << what;
  EXPECT_TRUE(r.stood_up) << what;
  EXPECT_LE(r.max_torque_over_limit_Nm, 0.0) << what;
  ASSERT_FALSE(r.records.empty());
  const double end_s = r.records.back().time_s;
  int window = 0;
  double worst_tilt = 0.0, worst_com = 0.0, worst_chair = 0.0;
  for (const auto& t : r.records) {
    if (t.time_s <= end_s - pact::demo::kStandingWindow_s) continue;
    ++window;
    worst_tilt = std::max(worst_tilt, t.base_tilt_rad);
    double e2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      e2 += (t.com_m[k] - t.com_desired_m[k]) * (t.com_m[k] - t.com_desired_m[k]);
    }
    worst_com = std::max(worst_com, std::sqrt(e2));
    worst_chair = std::max(worst_chair, t.chair_force_magnitude_N);
  }
  EXPECT_GT(window, 1900) << what;
  EXPECT_LT(worst_tilt, 3.0 * M_PI / 180.0) << what;
  EXPECT_LT(worst_com, 0.01) << what;
  EXPECT_LT(worst_chair, 5.0) << what;
}

// 14 s: the CoM settles within 1 cm of its reference by 10-11 s (the momentum observer's 1 s
// filter takes up the model's height error) and the heels leave the chair's face by 12 s.
TEST(ConvergedBench, WithAHelperItStandsUp) {
  expect_standing(pact::demo::run_sit_to_stand(converged_run(PartnerMode::kHelping, 14.0)),
                  "nominal");
}

TEST(ConvergedBench, WithSensorNoiseItStandsToo) {
  RunOptions noisy = converged_run(PartnerMode::kHelping, 14.0);
  noisy.experiment.plant.noise.enabled = true;
  expect_standing(pact::demo::run_sit_to_stand(noisy), "noise");
}

// 5 % mass error, seed 5: the lift ends with the pelvis 30-35 degrees forward; with the
// pelvis's reference a step to upright the standing tasks righted it faster than the CoM could
// follow and the robot fell back at 9.5 s (the reference's minimum-jerk path).
TEST(ConvergedBench, WithFivePercentMassErrorSeedFiveItStands) {
  expect_standing(pact::demo::run_sit_to_stand(with_mass_error(5)), "mass error seed 5");
}

TEST(ConvergedBench, WithFivePercentMassErrorSeedOneItStands) {
  expect_standing(pact::demo::run_sit_to_stand(with_mass_error(1)), "mass error seed 1");
}

TEST(ConvergedBench, WithFivePercentMassErrorSeedSixItStands) {
  expect_standing(pact::demo::run_sit_to_stand(with_mass_error(6)), "mass error seed 6");
}

// The case: 5 % error on every link mass and the sensors' noise on, together.
TEST(ConvergedBench, WithMassErrorAndSensorNoiseItStands) {
  RunOptions o = with_mass_error(7);
  o.experiment.plant.noise.enabled = true;
  expect_standing(pact::demo::run_sit_to_stand(o), "mass error seed 7 and noise");
}

// Standing, the ankles' torques do not ring on the soles' contact. Each sole rocks on its
// contact at about 190 Hz; with the base's rate from the anchored sole held still, the
// controller read that rocking as the whole body turning about the ankle, and with 5 % mass
// error seed 9 the ankle pitch torques rang by 2.9 N m from tick to tick from 10 s on, growing
// until a sensor limit tripped at 19.4 s. With the gyro's rate they change by 0.4 N m at most.
TEST(ConvergedBench, StandingTheAnklesDoNotRingOnTheSolesContact) {
  using J = pact::model::pact_icub::Joint;
  const RunSummary r = pact::demo::run_sit_to_stand(with_mass_error(9));
  expect_standing(r, "mass error seed 9");
  ASSERT_GT(r.records.size(), 2000u);
  const double end_s = r.records.back().time_s;
  for (J j : {J::l_ankle_pitch, J::r_ankle_pitch}) {
    const int k = static_cast<int>(j);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 1; i < r.records.size(); ++i) {
      if (r.records[i].time_s <= end_s - pact::demo::kStandingWindow_s) continue;
      sum += std::abs(r.records[i].robot_torque_Nm[k] - r.records[i - 1].robot_torque_Nm[k]);
      ++n;
    }
    ASSERT_GT(n, 1900);
    EXPECT_LT(sum / n, 1.0) << "mean tick-to-tick change of joint " << k << ", N m";
  }
}

// A partner that holds the bar still, or pushes, never starts the move, and the robot stays
// seated and balanced: no transition on sensor noise.
TEST(ConvergedBench, APassiveOrOpposingPartnerLeavesTheRobotSeatedAndBalanced) {
  for (PartnerMode p : {PartnerMode::kPassive, PartnerMode::kOpposing}) {
    const RunSummary r = pact::demo::run_sit_to_stand(converged_run(p, 5.0));
    ASSERT_EQ(r.states.size(), 1u) << pact::partner::to_string(p);
    EXPECT_EQ(r.faults, 0u) << pact::partner::to_string(p);
    ASSERT_FALSE(r.records.empty());
    EXPECT_GT(r.records.back().chair_force_N, 100.0) << pact::partner::to_string(p);
    EXPECT_LT(r.max_base_tilt_rad, 15.0 * M_PI / 180.0) << pact::partner::to_string(p);
  }
}

// Partner-agnostic (the bar's pull a measured force, not modelled contacts), with a helping
// partner: still balanced on the seat until the pull starts the move.
TEST(ConvergedBench, RobotOnlyIsBalancedSeatedWithAHelper) {
  RunOptions o = converged_run(PartnerMode::kHelping, 2.9);
  o.experiment.mode = pact::firmware::ControlMode::kRobotOnly;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_EQ(r.states.size(), 1u);
  EXPECT_EQ(r.faults, 0u);
  ASSERT_FALSE(r.records.empty());
  EXPECT_GT(r.records.back().chair_force_N, 100.0);
  EXPECT_LT(r.max_base_tilt_rad, 15.0 * M_PI / 180.0);
}

}  // namespace
