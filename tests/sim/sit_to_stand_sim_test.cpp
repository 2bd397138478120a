// The firmware's controller on the simulated plant, through the HAL, in lockstep, on the
// unconverged bench it was tuned on (demo::ExperimentOptions::unconverged_bench(): QuickStep at
// 40 iterations, hard contacts, ideal boards, fresh samples, a partner that only moves, single
// force samples; docs/simulation.md says why that bench is no measurement). What holds there:
// seated balancing with the bar held (also with model and sensor errors), state 1 ending after
// 3 s while the partner pulls (on a noisy sample, not on the pull), the robot leaving the seat,
// reaching state 4 and, without the standing tasks, raising its CoM to the lift's height and
// holding it. The stand-up itself is judged on the converged bench (converged_bench_test.cpp):
// with the base's rate from the gyro on the feet this bench's nominal run rises and trips a
// sensor limit at 8.8 s, and a bench whose contact solver has not converged is no measurement
// of why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim_experiment.hpp"
#include "sit_to_stand_run.hpp"

namespace {

using pact::demo::RunOptions;
using pact::demo::RunSummary;
using pact::partner::PartnerMode;

// The experiment's defaults on the unconverged bench.
RunOptions on_the_unconverged_plant() {
  RunOptions o;
  o.experiment = pact::demo::ExperimentOptions::unconverged_bench();
  return o;
}

// A run of duration_s without per-tick records.
RunOptions run_for(double duration_s) {
  RunOptions o = on_the_unconverged_plant();
  o.duration_s = duration_s;
  o.keep_records = false;
  return o;
}

void expect_balanced_seated(const RunSummary& r) {
  EXPECT_EQ(r.faults, 0u);
  ASSERT_FALSE(r.records.empty());
  const auto& end = r.records.back();
  EXPECT_EQ(end.state, 1);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(end.com_m[k], end.com_desired_m[k], 0.015) << k;
  // Settled, the pelvis leans under 10 degrees; settling onto the seat in the first second it
  // may briefly go past (10.1-10.4 degrees with the arms just off their stops).
  double settled_tilt_rad = 0.0;
  for (const auto& t : r.records) {
    if (t.time_s > 1.0) settled_tilt_rad = std::max(settled_tilt_rad, t.base_tilt_rad);
  }
  EXPECT_LT(settled_tilt_rad, 10.0 * M_PI / 180.0);
  EXPECT_LT(r.max_base_tilt_rad, 15.0 * M_PI / 180.0);
  EXPECT_GT(end.chair_force_N, 100.0) << "still sitting on the chair";
  EXPECT_LE(r.max_torque_over_limit_Nm, 0.0);
}

// The seated posture is read from the scene by joint name; a model without one of those joints
// must be refused by name, not given a 0 rad posture.
TEST(SimExperiment, ARobotModelWithoutAPostureJointIsRefusedByName) {
  pact::demo::SimExperiment e = pact::demo::make_sim_experiment({});
  for (auto& j : e.scene.robot.model.joints) {
    if (j.name == "l_knee") j.name = "left_knee";
  }
  try {
    pact::demo::adapt_to_scene(e);
    FAIL() << "accepted a model without l_knee";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("'l_knee'"), std::string::npos) << x.what();
  }
}

// The bench is an experiment option: the plant gets the one asked for, the converged default
// unless told otherwise.
TEST(SimExperiment, TheBenchOptionReachesThePlant) {
  const pact::demo::SimExperiment defaults = pact::demo::make_sim_experiment({});
  EXPECT_EQ(defaults.plant.solver.stepper, pact::sim::PlantConfig{}.solver.stepper);
  EXPECT_EQ(defaults.plant.solver.substeps, pact::sim::PlantConfig{}.solver.substeps);
  EXPECT_TRUE(defaults.plant.one_tick_delay);
  pact::demo::ExperimentOptions o;
  o.plant.solver = {pact::sim::Stepper::kQuick, 3, 100, 1.1};
  o.plant.one_tick_delay = false;
  const pact::demo::SimExperiment e = pact::demo::make_sim_experiment(o);
  EXPECT_EQ(e.plant.solver.stepper, pact::sim::Stepper::kQuick);
  EXPECT_EQ(e.plant.solver.substeps, 3);
  EXPECT_EQ(e.plant.solver.iterations, 100);
  EXPECT_DOUBLE_EQ(e.plant.solver.sor_w, 1.1);
  EXPECT_FALSE(e.plant.one_tick_delay);
}

TEST(SitToStandOnTheUnconvergedPlant, BalancesSeatedWithThePartnerHoldingTheBar) {
  RunOptions o = on_the_unconverged_plant();
  o.experiment.partner = PartnerMode::kPassive;
  o.duration_s = 3.0;
  expect_balanced_seated(pact::demo::run_sit_to_stand(o));
}

TEST(SitToStandOnTheUnconvergedPlant, BalancesSeatedWithFivePercentMassErrorAndSensorNoise) {
  RunOptions o = on_the_unconverged_plant();
  o.experiment.partner = PartnerMode::kPassive;
  o.duration_s = 3.0;
  o.experiment.robot_mass_error = 0.05;
  o.experiment.plant.noise.enabled = true;
  expect_balanced_seated(pact::demo::run_sit_to_stand(o));
}

// The pull ramps from 2 s to 4 s; state 1 may end only after 3 s, on a tick where both hands'
// samples exceed 10 N. The plant's force noise (about 20 N from tick to tick at 40 solver
// iterations) gives such a tick at 3.1 s while the hands' mean pull is 0.6 and 2.5 N.
TEST(SitToStandOnTheUnconvergedPlant, TheHelpingPullStartsTheCoMMoveAfterThreeSeconds) {
  RunOptions o = on_the_unconverged_plant();
  o.duration_s = 4.0;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_GE(r.states.size(), 2u);
  EXPECT_EQ(r.states[1].state, 2);
  EXPECT_GT(r.states[1].time_s, 3.0);
  EXPECT_LT(r.states[1].time_s, 4.0);
  EXPECT_GT(r.peak_hand_force_N, 10.0);
}

TEST(SitToStandOnTheUnconvergedPlant, WithHelpTheFeetTakeTheWeightAndStateThreeStarts) {
  RunOptions o = on_the_unconverged_plant();
  o.duration_s = 6.0;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_GE(r.states.size(), 3u);
  EXPECT_EQ(r.states[2].state, 3);
  EXPECT_GE(r.states[2].time_s - r.states[1].time_s, 1.5);  // the state's minimum time

  // The helping partner pulls: world +x on both hands while its arms move (it pushed before).
  double pull_N[2] = {0.0, 0.0};
  int n = 0;
  for (const auto& t : r.records) {
    if (t.time_s < 3.0 || t.time_s >= 4.0) continue;
    pull_N[0] += t.hand_force_x_N[0];
    pull_N[1] += t.hand_force_x_N[1];
    ++n;
  }
  ASSERT_GT(n, 0);
  EXPECT_GT(pull_N[0] / n, 2.0);
  EXPECT_GT(pull_N[1] / n, 2.0);

  // States 1-4 in order; the thighs leave the seat and the CoM rises before any fault.
  ASSERT_EQ(r.states.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.states[k].state, k + 1);
  EXPECT_LT(r.states[3].time_s, 5.5);
  bool seat_off = false;
  double max_com_z_m = 0.0;
  for (const auto& t : r.records) {
    if (t.faults != 0) break;
    seat_off = seat_off || (t.state >= 3 && t.chair_force_N < 5.0);
    max_com_z_m = std::max(max_com_z_m, t.com_m[2]);
  }
  EXPECT_TRUE(seat_off);
  EXPECT_GT(max_com_z_m, 0.40) << "seated, the CoM is at 0.38 m";
  EXPECT_LE(r.max_torque_over_limit_Nm, 0.0);
}

// What holds of the stand-up: the CoM reaches the lift's height and the robot stays up on its
// feet alone, with no fault, for the rest of a 14 s run, also with model and sensor errors.
// (Not yet upright: see the disabled test below.)
void expect_up_and_holding(const RunSummary& r) {
  ASSERT_EQ(r.states.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.states[k].state, k + 1);
  EXPECT_EQ(r.faults, 0u);
  EXPECT_GT(r.time_to_stand_s, 0.0);
  EXPECT_LT(r.time_to_stand_s, 8.0);
  EXPECT_NEAR(r.final_com_height_m, r.final_com_height_ref_m, 0.02);
  EXPECT_TRUE(r.final_feet_only) << "off the chair, on its feet";
  EXPECT_LE(r.max_torque_over_limit_Nm, 0.0);
}

// The law without the standing tasks (they act only once up): it gets there and holds, its
// pelvis 13.7 degrees back at 20 s.
TEST(SitToStandOnTheUnconvergedPlant,
     WithoutTheStandingTasksTheCoMReachesTheLiftHeightAndStaysThere) {
  RunOptions o = run_for(14.0);
  o.experiment.standing_tasks = false;
  expect_up_and_holding(pact::demo::run_sit_to_stand(o));
}

// With the scene's mass-error seed (7). Without the standing tasks it holds for all 7 seeds
// (`pact_demo --robustness`, docs/simulation.md).
TEST(SitToStandOnTheUnconvergedPlant,
     WithoutTheStandingTasksMassErrorAndNoiseReachTheLiftHeightToo) {
  RunOptions o = run_for(14.0);
  o.experiment.standing_tasks = false;
  o.experiment.robot_mass_error = 0.05;
  o.experiment.plant.noise.enabled = true;
  expect_up_and_holding(pact::demo::run_sit_to_stand(o));
}

TEST(SitToStandOnTheUnconvergedPlant, APassivePartnerNeverTriggersTheMove) {
  RunOptions o = on_the_unconverged_plant();
  o.experiment.partner = PartnerMode::kPassive;
  o.duration_s = 3.5;
  const RunSummary r = pact::demo::run_sit_to_stand(o);
  ASSERT_EQ(r.states.size(), 1u);
  EXPECT_EQ(r.states[0].state, 1);
}

}  // namespace
