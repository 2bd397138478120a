// The sit-to-stand state machine on synthetic sensor streams sampled at 1 kHz: thresholds,
// minimum times, order, the both-hands / each-foot rules, non-finite inputs, reset, parameters.
#include "statemachine/sit_to_stand.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using pact::firmware::kNumSitToStandStates;
using pact::firmware::RobotContacts;
using pact::firmware::SitToStand;
using pact::firmware::SitToStandConfig;
using pact::firmware::SitToStandInputs;
using pact::firmware::SitToStandState;
using pact::firmware::Transition;

constexpr double kTick_s = 1e-3;  // 1 kHz
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTimeSlack_s = 1e-9;  // floating-point slack on top of one tick

// Inputs satisfying every exit condition of the default configuration.
SitToStandInputs all_met(double time_s) {
  return {time_s, 100.0, 100.0, 400.0, 400.0};
}
SitToStandInputs none_met(double time_s) {
  return {time_s, 0.0, 0.0, 0.0, 0.0};
}

// Steps `sm` at 1 kHz from from_s (included) for duration_s with inputs make(t); stops after the
// first transition and returns its time, or NaN when there was none.
template <typename MakeInputs>
double run_until_transition(SitToStand& sm, double from_s, double duration_s, MakeInputs make) {
  const auto ticks = static_cast<std::int64_t>(std::llround(duration_s / kTick_s));
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double t_s = from_s + static_cast<double>(k) * kTick_s;
    if (sm.step(make(t_s))) return t_s;
  }
  return kNaN;
}

// Expects a transition time within one tick after `earliest_s` (at or after it when `strict` is
// false, strictly after it when true).
void expect_within_one_tick(double t_s, double earliest_s, bool strict) {
  ASSERT_FALSE(std::isnan(t_s)) << "no transition";
  if (strict) {
    EXPECT_GT(t_s, earliest_s);
  } else {
    EXPECT_GE(t_s, earliest_s);
  }
  EXPECT_LE(t_s, earliest_s + kTick_s + kTimeSlack_s);
}

class SitToStandTest : public ::testing::Test {
 protected:
  // Brings the machine to `target` with inputs that meet everything; returns the entry time.
  double advance_to(SitToStandState target) {
    double t_s = 0.0;
    while (sm_.state() != target) {
      t_s = run_until_transition(sm_, sm_.state_entry_time_s() + kTick_s, 10.0, all_met);
      EXPECT_FALSE(std::isnan(t_s));
      if (std::isnan(t_s)) break;
    }
    EXPECT_EQ(sm_.state_entry_time_s(), t_s);
    return t_s;
  }

  // Single samples, so that a step of the inputs acts on the tick it happens; the filter has
  // tests of its own (SitToStandFilter).
  static SitToStandConfig unfiltered() {
    SitToStandConfig c;
    c.force_filter_time_constant_s = 0.0;
    return c;
  }
  SitToStandConfig config_ = unfiltered();
  SitToStand sm_{config_};
};

TEST_F(SitToStandTest, StartsBalancingSeatedWithAnEmptyLog) {
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
  EXPECT_EQ(sm_.log().count(), 0u);
  EXPECT_EQ(sm_.state_entry_time_s(), 0.0);
  EXPECT_EQ(sm_.parameters().contacts, RobotContacts::kUpperLegs);
}

TEST_F(SitToStandTest, DefaultConfigurationIsTheDesignNotes) {
  const SitToStandConfig c;
  EXPECT_EQ(c.seated_min_time_s, 3.0);
  EXPECT_EQ(c.hand_pull_threshold_N, 10.0);
  EXPECT_EQ(c.feet_loaded_threshold_N, 150.0);
  EXPECT_EQ(c.move_forward_min_time_s, 1.5);
  EXPECT_EQ(c.foot_loaded_threshold_N, 50.0);
  EXPECT_EQ(c.transfer_min_time_s, 0.5);
  EXPECT_EQ(c.force_filter_time_constant_s, 0.05);  // the firmware's, not the note's
  ASSERT_EQ(c.states.size(), 4u);
  EXPECT_EQ(c.states[0].com_delta_m, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(c.states[1].com_delta_m, Eigen::Vector3d(0.1167, 0.0, 0.0));
  EXPECT_EQ(c.states[2].com_delta_m, Eigen::Vector3d(0.005, 0.0, 0.0));
  EXPECT_EQ(c.states[3].com_delta_m, Eigen::Vector3d(0.03, -0.01, 0.22));
  EXPECT_EQ(c.states[1].com_duration_s, 1.5);
  EXPECT_EQ(c.states[2].com_duration_s, 0.5);
  EXPECT_EQ(c.states[3].com_duration_s, 2.0);
  EXPECT_EQ(c.states[0].contacts, RobotContacts::kUpperLegs);
  EXPECT_EQ(c.states[1].contacts, RobotContacts::kUpperLegs);
  EXPECT_EQ(c.states[2].contacts, RobotContacts::kFeet);
  EXPECT_EQ(c.states[3].contacts, RobotContacts::kFeet);
  // Postures: first, a middle and last value of each row; state 1 reuses state 2's.
  const auto& p1 = c.states[0].posture_rad;
  const auto& p2 = c.states[1].posture_rad;
  const auto& p3 = c.states[2].posture_rad;
  const auto& p4 = c.states[3].posture_rad;
  EXPECT_EQ(p2.hip_pitch, 1.5402);
  EXPECT_EQ(p2.hip_roll, 0.1594);
  EXPECT_EQ(p2.knee, -1.7365);
  EXPECT_EQ(p2.ankle_pitch, -0.2814);
  EXPECT_EQ(p2.shoulder_pitch, -1.6455);
  EXPECT_EQ(p2.shoulder_roll, 0.4363);
  EXPECT_EQ(p2.shoulder_yaw, 0.5862);
  EXPECT_EQ(p2.elbow, 0.2473);
  EXPECT_EQ(p2.torso_pitch, 0.4363);
  EXPECT_EQ(p1.hip_pitch, p2.hip_pitch);
  EXPECT_EQ(p1.knee, p2.knee);
  EXPECT_EQ(p1.elbow, p2.elbow);
  EXPECT_EQ(p1.torso_pitch, p2.torso_pitch);
  EXPECT_EQ(p3.hip_pitch, 1.1097);
  EXPECT_EQ(p3.knee, -0.8365);
  EXPECT_EQ(p3.shoulder_yaw, 0.1545);
  EXPECT_EQ(p3.torso_pitch, 0.0611);
  EXPECT_EQ(p4.hip_pitch, 0.2094);
  EXPECT_EQ(p4.shoulder_pitch, -0.38);
  EXPECT_EQ(p4.shoulder_roll, 0.37);
  EXPECT_EQ(p4.elbow, -0.0872);
  EXPECT_EQ(p4.torso_pitch, 0.0);
}

// parameters() follows the state and returns the configured (here: customized) values.
TEST(SitToStandParameters, AreTheConfiguredOnesOfTheCurrentState) {
  SitToStandConfig config;
  for (std::size_t i = 0; i < kNumSitToStandStates; ++i) {
    config.states[i].com_delta_m = Eigen::Vector3d(0.1 * i + 0.01, -0.2 * i, 0.3);
    config.states[i].com_duration_s = 0.25 + static_cast<double>(i);
    config.states[i].contacts = (i % 2 == 0) ? RobotContacts::kFeet : RobotContacts::kUpperLegs;
    config.states[i].posture_rad.knee = -0.1 * static_cast<double>(i);
  }
  SitToStand sm(config);
  for (std::size_t i = 0; i < kNumSitToStandStates; ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(static_cast<std::size_t>(sm.state()), i + 1);
    EXPECT_EQ(sm.parameters().com_delta_m, config.states[i].com_delta_m);
    EXPECT_EQ(sm.parameters().com_duration_s, config.states[i].com_duration_s);
    EXPECT_EQ(sm.parameters().contacts, config.states[i].contacts);
    EXPECT_EQ(sm.parameters().posture_rad.knee, config.states[i].posture_rad.knee);
    EXPECT_EQ(&sm.parameters(), &sm.parameters(sm.state()));
    run_until_transition(sm, sm.state_entry_time_s() + kTick_s, 10.0, all_met);
  }
}

// ---- 1 -> 2: run time > 3 s and each hand's x-force > 10 N. ----

TEST_F(SitToStandTest, HandsJustBelowThresholdNeverLeaveSeated) {
  const double f = std::nextafter(config_.hand_pull_threshold_N, 0.0);
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 0.0, 10.0, [&](double t) {
    return SitToStandInputs{t, f, f, 400.0, 400.0};
  })));
  // Exactly at the threshold is not above it either, for each hand.
  const double g = config_.hand_pull_threshold_N;
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 10.0, 1.0, [&](double t) {
    return SitToStandInputs{t, g, 100.0, 400.0, 400.0};
  })));
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 11.0, 1.0, [&](double t) {
    return SitToStandInputs{t, 100.0, g, 400.0, 400.0};
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
}

TEST_F(SitToStandTest, HandsJustAboveThresholdLeaveSeatedAtTheMinimumTime) {
  const double f = config_.hand_pull_threshold_N + 1e-9;
  const double t_s = run_until_transition(sm_, 0.0, 10.0, [&](double t) {
    return SitToStandInputs{t, f, f, 0.0, 0.0};
  });
  expect_within_one_tick(t_s, config_.seated_min_time_s, /*strict=*/true);
  EXPECT_EQ(sm_.state(), SitToStandState::kMoveComForward);
  EXPECT_EQ(sm_.state_entry_time_s(), t_s);
}

TEST_F(SitToStandTest, LatePullLeavesSeatedOnTheFirstPullingTick) {
  const double pull_from_s = 5.2;
  const double t_s = run_until_transition(sm_, 0.0, 10.0, [&](double t) {
    return t >= pull_from_s ? SitToStandInputs{t, 11.0, 11.0, 0.0, 0.0} : none_met(t);
  });
  expect_within_one_tick(t_s, pull_from_s, /*strict=*/false);
  EXPECT_LT(t_s, pull_from_s + 0.5 * kTick_s);  // the very first tick, not the next
}

TEST_F(SitToStandTest, OneHandIsNotEnough) {
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 0.0, 5.0, [](double t) {
    return SitToStandInputs{t, 500.0, 0.0, 400.0, 400.0};
  })));
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 5.0, 5.0, [](double t) {
    return SitToStandInputs{t, 9.0, 500.0, 400.0, 400.0};
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
  // Both: leaves at once (the minimum time has passed).
  EXPECT_EQ(run_until_transition(sm_, 10.0, 1.0, all_met), 10.0);
}

TEST_F(SitToStandTest, PushingHandsDoNotCount) {
  // The world-x component is signed: a push (negative x) is not a pull, however large.
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 0.0, 5.0, [](double t) {
    return SitToStandInputs{t, -500.0, -500.0, 400.0, 400.0};
  })));
}

TEST_F(SitToStandTest, SeatedMinimumTimeIsConfigurable) {
  SitToStandConfig config;
  config.seated_min_time_s = 0.75;
  config.hand_pull_threshold_N = 7.5;  // hardware value
  SitToStand sm(config);
  const double t_s = run_until_transition(sm, 0.0, 5.0, [](double t) {
    return SitToStandInputs{t, 7.6, 7.6, 0.0, 0.0};
  });
  expect_within_one_tick(t_s, 0.75, /*strict=*/true);
}

// ---- 2 -> 3: feet z-force sum > 150 N and >= 1.5 s in the state. ----

TEST_F(SitToStandTest, FeetSumJustBelowThresholdStaysMovingForward) {
  const double entry_s = advance_to(SitToStandState::kMoveComForward);
  const double half = 0.5 * config_.feet_loaded_threshold_N;
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + kTick_s, 10.0, [&](double t) {
    return SitToStandInputs{t, 100.0, 100.0, half, std::nextafter(half, 0.0)};
  })));
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + 10.0, 1.0, [&](double t) {
    return SitToStandInputs{t, 100.0, 100.0, half, half};  // equal is not above
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kMoveComForward);
}

TEST_F(SitToStandTest, FeetSumJustAboveThresholdTransfersAtTheMinimumTime) {
  const double entry_s = advance_to(SitToStandState::kMoveComForward);
  const double half = 0.5 * config_.feet_loaded_threshold_N;
  const double t_s = run_until_transition(sm_, entry_s + kTick_s, 10.0, [&](double t) {
    return SitToStandInputs{t, 0.0, 0.0, half, half + 1e-9};
  });
  expect_within_one_tick(t_s, entry_s + config_.move_forward_min_time_s, /*strict=*/false);
  EXPECT_GE(t_s - entry_s, config_.move_forward_min_time_s);
  EXPECT_EQ(sm_.state(), SitToStandState::kTransferToFeet);
}

TEST_F(SitToStandTest, FeetSumCountsHoweverItIsSplit) {
  const double entry_s = advance_to(SitToStandState::kMoveComForward);
  const double t_s = run_until_transition(sm_, entry_s + kTick_s, 10.0, [](double t) {
    return SitToStandInputs{t, 0.0, 0.0, 150.5, 0.0};
  });
  expect_within_one_tick(t_s, entry_s + config_.move_forward_min_time_s, /*strict=*/false);
}

TEST_F(SitToStandTest, LateFeetLoadTransfersOnTheFirstLoadedTick) {
  const double entry_s = advance_to(SitToStandState::kMoveComForward);
  const double load_from_s = entry_s + 3.0;
  const double t_s = run_until_transition(sm_, entry_s + kTick_s, 10.0, [&](double t) {
    return t >= load_from_s ? all_met(t) : none_met(t);
  });
  expect_within_one_tick(t_s, load_from_s, /*strict=*/false);
  EXPECT_LT(t_s, load_from_s + 0.5 * kTick_s);
}

// ---- 3 -> 4: each foot's z-force > 50 N and >= 0.5 s in the state. ----

TEST_F(SitToStandTest, EachFootMustBeLoaded) {
  const double entry_s = advance_to(SitToStandState::kTransferToFeet);
  const double f = config_.foot_loaded_threshold_N;
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + kTick_s, 5.0, [&](double t) {
    return SitToStandInputs{t, 100.0, 100.0, std::nextafter(f, 0.0), 900.0};
  })));
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + 5.0, 5.0, [&](double t) {
    return SitToStandInputs{t, 100.0, 100.0, 900.0, f};
  })));
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + 10.0, 5.0, [&](double t) {
    return SitToStandInputs{t, 100.0, 100.0, f, 900.0};  // exactly at it is not above it
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kTransferToFeet);
}

TEST_F(SitToStandTest, BothFeetJustAboveThresholdLiftAtTheMinimumTime) {
  const double entry_s = advance_to(SitToStandState::kTransferToFeet);
  const double f = config_.foot_loaded_threshold_N + 1e-9;
  const double t_s = run_until_transition(sm_, entry_s + kTick_s, 10.0, [&](double t) {
    return SitToStandInputs{t, 0.0, 0.0, f, f};
  });
  expect_within_one_tick(t_s, entry_s + config_.transfer_min_time_s, /*strict=*/false);
  EXPECT_GE(t_s - entry_s, config_.transfer_min_time_s);
  EXPECT_EQ(sm_.state(), SitToStandState::kLift);
}

TEST_F(SitToStandTest, HardwareFootThresholdIsHonoured) {
  SitToStandConfig config;
  config.foot_loaded_threshold_N = 120.0;
  SitToStand sm(config);
  double t_s = 0.0;
  for (int i = 0; i < 2; ++i) t_s = run_until_transition(sm, t_s + kTick_s, 10.0, all_met);
  ASSERT_EQ(sm.state(), SitToStandState::kTransferToFeet);
  EXPECT_TRUE(std::isnan(run_until_transition(sm, t_s + kTick_s, 5.0, [](double t) {
    return SitToStandInputs{t, 0.0, 0.0, 119.0, 119.0};  // above the default 50 N
  })));
  EXPECT_FALSE(std::isnan(run_until_transition(sm, t_s + 5.0, 1.0, [](double t) {
    return SitToStandInputs{t, 0.0, 0.0, 121.0, 121.0};
  })));
}

// ---- Order and no skipping. ----

TEST_F(SitToStandTest, AllConditionsTrueAdvanceOneStateAtATimeWithTheMinimumTimes) {
  int transitions = 0;
  for (int k = 0; k <= 10000; ++k) {
    if (sm_.step(all_met(k * kTick_s))) ++transitions;
  }
  EXPECT_EQ(transitions, 3);
  EXPECT_EQ(sm_.state(), SitToStandState::kLift);
  ASSERT_EQ(sm_.log().count(), 3u);
  const Transition t12 = sm_.log().at(0);
  const Transition t23 = sm_.log().at(1);
  const Transition t34 = sm_.log().at(2);
  EXPECT_EQ(t12.from, SitToStandState::kBalancingSeated);
  EXPECT_EQ(t12.to, SitToStandState::kMoveComForward);
  EXPECT_EQ(t23.from, SitToStandState::kMoveComForward);
  EXPECT_EQ(t23.to, SitToStandState::kTransferToFeet);
  EXPECT_EQ(t34.from, SitToStandState::kTransferToFeet);
  EXPECT_EQ(t34.to, SitToStandState::kLift);
  expect_within_one_tick(t12.time_s, 3.0, /*strict=*/true);
  expect_within_one_tick(t23.time_s, t12.time_s + 1.5, /*strict=*/false);
  expect_within_one_tick(t34.time_s, t23.time_s + 0.5, /*strict=*/false);
  EXPECT_EQ(sm_.state_entry_time_s(), t34.time_s);
}

// With no minimum times every condition holds on every call: still one state per call.
TEST(SitToStandOrder, OneTransitionPerCallEvenWhenAllHold) {
  SitToStandConfig config;
  config.seated_min_time_s = -1.0;
  config.move_forward_min_time_s = 0.0;
  config.transfer_min_time_s = 0.0;
  SitToStand sm(config);
  const SitToStandInputs in = all_met(0.0);
  EXPECT_TRUE(sm.step(in));
  EXPECT_EQ(sm.state(), SitToStandState::kMoveComForward);
  EXPECT_TRUE(sm.step(in));
  EXPECT_EQ(sm.state(), SitToStandState::kTransferToFeet);
  EXPECT_TRUE(sm.step(in));
  EXPECT_EQ(sm.state(), SitToStandState::kLift);
  EXPECT_FALSE(sm.step(in));
  EXPECT_EQ(sm.state(), SitToStandState::kLift);
  ASSERT_EQ(sm.log().count(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(static_cast<int>(sm.log().at(i).from), static_cast<int>(i) + 1);
    EXPECT_EQ(static_cast<int>(sm.log().at(i).to), static_cast<int>(i) + 2);
    EXPECT_EQ(sm.log().at(i).time_s, 0.0);
  }
}

// The foot conditions alone (state 3's) do not move the machine out of state 1.
TEST_F(SitToStandTest, LaterStatesConditionsDoNotApplyEarly) {
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 0.0, 10.0, [](double t) {
    return SitToStandInputs{t, 0.0, 0.0, 900.0, 900.0};
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
  const double entry_s = advance_to(SitToStandState::kMoveComForward);
  // The hands' condition alone does not move it out of state 2.
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + kTick_s, 10.0, [](double t) {
    return SitToStandInputs{t, 900.0, 900.0, 0.0, 0.0};
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kMoveComForward);
}

TEST_F(SitToStandTest, LiftIsFinal) {
  const double entry_s = advance_to(SitToStandState::kLift);
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, entry_s + kTick_s, 10.0, all_met)));
  EXPECT_EQ(sm_.state(), SitToStandState::kLift);
  EXPECT_EQ(sm_.log().count(), 3u);
}

// ---- Non-finite inputs never transition. ----

// Replaces one field of a condition-meeting input with `bad`.
SitToStandInputs poisoned(double t_s, int field, double bad) {
  SitToStandInputs in = all_met(t_s);
  switch (field) {
    case 0:
      in.time_s = bad;
      break;
    case 1:
      in.left_hand_force_x_N = bad;
      break;
    case 2:
      in.right_hand_force_x_N = bad;
      break;
    case 3:
      in.left_foot_force_z_N = bad;
      break;
    case 4:
      in.right_foot_force_z_N = bad;
      break;
  }
  return in;
}

TEST_F(SitToStandTest, NonFiniteInputsNeverTransition) {
  // Per state, the fields its condition reads (the time always).
  const int fields[3][3] = {{0, 1, 2}, {0, 3, 4}, {0, 3, 4}};
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE(s + 1);
    const double entry_s = sm_.state_entry_time_s();
    const double probe_s = entry_s + 5.0;  // every minimum time has passed
    for (const int field : fields[s]) {
      for (const double bad : {kNaN, kInf, -kInf}) {
        EXPECT_FALSE(sm_.step(poisoned(probe_s, field, bad))) << "field " << field << " " << bad;
      }
    }
    if (s > 0) {
      // inf on one foot and -inf on the other: the sum is NaN.
      SitToStandInputs mixed = all_met(probe_s);
      mixed.left_foot_force_z_N = kInf;
      mixed.right_foot_force_z_N = -kInf;
      EXPECT_FALSE(sm_.step(mixed));
    }
    EXPECT_EQ(static_cast<int>(sm_.state()), s + 1);
    EXPECT_EQ(sm_.log().count(), static_cast<std::size_t>(s));
    // Not stuck: finite inputs then advance it.
    EXPECT_TRUE(sm_.step(all_met(probe_s)));
  }
  EXPECT_EQ(sm_.state(), SitToStandState::kLift);
}

// Per condition: a failed sensor the current condition does not read does not hold the state.
TEST_F(SitToStandTest, NonFiniteInputsOutsideTheConditionAreIgnored) {
  SitToStandInputs in = all_met(5.0);
  in.left_foot_force_z_N = kNaN;
  in.right_foot_force_z_N = kInf;
  EXPECT_TRUE(sm_.step(in));
  EXPECT_EQ(sm_.state(), SitToStandState::kMoveComForward);
}

TEST_F(SitToStandTest, InfiniteForcesOnA1kHzStreamNeverTransition) {
  EXPECT_TRUE(std::isnan(run_until_transition(sm_, 0.0, 10.0, [](double t) {
    return SitToStandInputs{t, kInf, kInf, kInf, kInf};
  })));
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
}

TEST(SitToStandReset, NonFiniteResetTimeNeverTransitions) {
  SitToStand sm{SitToStandConfig{}};
  sm.reset(kNaN);
  EXPECT_TRUE(std::isnan(run_until_transition(sm, 0.0, 10.0, all_met)));
  EXPECT_EQ(sm.state(), SitToStandState::kBalancingSeated);
}

// ---- The forces' filter (SitToStandConfig::force_filter_time_constant_s). ----

// Seated past the minimum time with no pull, one tick of 100 N on both hands, then none again:
// the tick at which the machine left state 1, or NaN.
double after_one_spike(const SitToStandConfig& c) {
  SitToStand sm{c};
  const auto spike = [](double t) {
    return std::abs(t - 3.5) < 0.5 * kTick_s ? all_met(t) : none_met(t);
  };
  return run_until_transition(sm, 0.0, 5.0, spike);
}

TEST(SitToStandFilter, OneNoisySampleDoesNotEndStateOne) {
  EXPECT_TRUE(std::isnan(after_one_spike(SitToStandConfig{})));  // 100 N * 2 % = 2 N
  SitToStandConfig single;
  single.force_filter_time_constant_s = 0.0;
  EXPECT_NEAR(after_one_spike(single), 3.5, kTimeSlack_s) << "single samples take the spike";
}

// tau ln(F / (F - T)): when a step of F passes a threshold T through the filter (within a tick:
// each sample is taken as held over the step before it).
double filter_delay_s(double tau_s, double F, double T) {
  return tau_s * std::log(F / (F - T));
}

TEST(SitToStandFilter, ASustainedPullEndsStateOneAfterTheFiltersDelay) {
  for (const double tau_s : {0.02, 0.05, 0.2}) {
    SitToStandConfig c;
    c.force_filter_time_constant_s = tau_s;
    SitToStand sm{c};
    const double t_s = run_until_transition(
        sm, 0.0, 5.0, [](double t) { return t >= 3.5 - 0.5 * kTick_s ? all_met(t) : none_met(t); });
    EXPECT_NEAR(t_s, 3.5 + filter_delay_s(tau_s, 100.0, c.hand_pull_threshold_N),
                kTick_s + kTimeSlack_s)
        << tau_s;
  }
}

// A non-finite sample fails its condition and is left out of the average, which goes on from
// the finite ones: a NaN burst during the pull delays the transition, it does not stop it.
TEST(SitToStandFilter, ANaNBurstIsLeftOutOfTheAverage) {
  SitToStand sm{SitToStandConfig{}};
  const double t_s = run_until_transition(sm, 0.0, 5.0, [](double t) {
    SitToStandInputs in = t >= 3.5 - 0.5 * kTick_s ? all_met(t) : none_met(t);
    if (t > 3.5 && t < 3.6) in.left_hand_force_x_N = kNaN;
    return in;
  });
  // The burst's 0.1 s is lost to the left hand's average (2 N from its one sample at 3.5 s),
  // which then rises again as if the pull began at 3.6 s.
  EXPECT_GT(t_s, 3.6);
  EXPECT_LE(t_s, 3.6 + filter_delay_s(0.05, 100.0, 10.0) + kTick_s + kTimeSlack_s);
  EXPECT_TRUE(std::isfinite(sm.filtered_inputs().left_hand_force_x_N));
}

// At 0 the conditions see each sample itself, bit for bit, as before the filter existed.
TEST(SitToStandFilter, AtZeroTheConditionsSeeTheSampleItself) {
  SitToStandConfig c;
  c.force_filter_time_constant_s = 0.0;
  SitToStand sm{c};
  const double samples[] = {0.1, 0.3, 1e-300, 123.456, -7.0 / 3.0};
  for (int k = 0; k < 5; ++k) {
    sm.step({k * kTick_s, samples[k], samples[4 - k], samples[k], samples[4 - k]});
    EXPECT_EQ(sm.filtered_inputs().left_hand_force_x_N, samples[k]);
    EXPECT_EQ(sm.filtered_inputs().right_hand_force_x_N, samples[4 - k]);
  }
}

TEST(SitToStandFilter, ResetForgetsTheAverage) {
  SitToStand sm{SitToStandConfig{}};
  for (int k = 0; k < 1000; ++k) sm.step(all_met(k * kTick_s));
  EXPECT_NEAR(sm.filtered_inputs().left_hand_force_x_N, 100.0, 1e-6);
  sm.reset(1.0);
  sm.step(none_met(1.0));
  EXPECT_EQ(sm.filtered_inputs().left_hand_force_x_N, 0.0);  // the first sample, not an average
  EXPECT_EQ(sm.filtered_inputs().time_s, 1.0);
}

// ---- Reset and the log. ----

TEST_F(SitToStandTest, ResetClearsTheLogAndRestartsTheClock) {
  advance_to(SitToStandState::kTransferToFeet);
  ASSERT_EQ(sm_.log().count(), 2u);
  const double reset_s = 20.0;
  sm_.reset(reset_s);
  EXPECT_EQ(sm_.state(), SitToStandState::kBalancingSeated);
  EXPECT_EQ(sm_.log().count(), 0u);
  EXPECT_EQ(sm_.state_entry_time_s(), reset_s);
  EXPECT_EQ(sm_.start_time_s(), reset_s);
  // The seated minimum time counts from the reset, not from the first start.
  const double t_s = run_until_transition(sm_, reset_s, 10.0, all_met);
  expect_within_one_tick(t_s, reset_s + config_.seated_min_time_s, /*strict=*/true);
  ASSERT_EQ(sm_.log().count(), 1u);
  EXPECT_EQ(sm_.log().at(0).time_s, t_s);
  EXPECT_EQ(sm_.log().at(0).from, SitToStandState::kBalancingSeated);
}

TEST_F(SitToStandTest, LogOutOfRangeIsAnObviousNonEntry) {
  const Transition t = sm_.log().at(0);
  EXPECT_EQ(t.from, t.to);
  EXPECT_TRUE(std::isnan(t.time_s));
  advance_to(SitToStandState::kLift);
  EXPECT_TRUE(std::isnan(sm_.log().at(3).time_s));
  EXPECT_TRUE(std::isnan(sm_.log().at(1000).time_s));
  EXPECT_GE(pact::firmware::TransitionLog::kCapacity, kNumSitToStandStates - 1);
}

TEST_F(SitToStandTest, StepReturnsTrueOnlyOnTheTransitionCall) {
  int true_calls = 0;
  for (int k = 0; k <= 3500; ++k) {
    const bool changed = sm_.step(all_met(k * kTick_s));
    if (changed) {
      ++true_calls;
      EXPECT_EQ(sm_.state(), SitToStandState::kMoveComForward);
      EXPECT_EQ(sm_.state_entry_time_s(), k * kTick_s);
    }
  }
  EXPECT_EQ(true_calls, 1);
}

}  // namespace
