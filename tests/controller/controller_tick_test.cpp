// The controller's one entry point: from a HAL sensor frame to torque commands and a status,
// without allocating; faults (NaN, impossible or invalid samples) latch the safe state.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"
#include "control/sit_to_stand_controller.hpp"
#include "onto_the_feet.hpp"
#include "pact_icub_algorithms.hpp"
#include "seated_sensor_frame.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using J = Model::Joint;
using Controller = pact::firmware::SitToStandController<Model, Model>;
using Sensors = Controller::Sensors;
using Commands = Controller::Commands;
using pact::firmware::TickStatus;
using pact::hal::JointMode;

Sensors seated_frame(double t_s) {
  return pact::test::seated_sensor_frame<Model>(t_s);
}

class ControllerTick : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<Controller>(pact::firmware::ControllerConfig{});
    ASSERT_TRUE(controller_->init(seated_frame(0.0)));
  }
  void expect_safe(const Commands& cmd) {
    for (const auto& j : cmd.joints) {
      EXPECT_EQ(j.mode, JointMode::kDamping);
      EXPECT_EQ(j.setpoint, 0.0);
      EXPECT_GT(j.damping_Nm_s_rad, 0.0);
    }
  }
  std::unique_ptr<Controller> controller_;
  Commands cmd_;
  TickStatus status_;
};

TEST_F(ControllerTick, CommandsFiniteTorquesWithinLimits) {
  for (int k = 1; k <= 100; ++k) controller_->tick(seated_frame(0.001 * k), cmd_, status_);
  EXPECT_EQ(status_.faults, 0u);
  EXPECT_FALSE(status_.safe_state);
  EXPECT_EQ(status_.tick, 100u);
  EXPECT_EQ(status_.state, pact::firmware::SitToStandState::kBalancingSeated);
  EXPECT_EQ(status_.contact_count, 8);  // partner's feet, two grasps, thighs and feet
  for (int j = 0; j < Model::kNumJoints; ++j) {
    EXPECT_EQ(cmd_.joints[j].mode, JointMode::kTorque);
    EXPECT_TRUE(std::isfinite(cmd_.joints[j].setpoint));
    EXPECT_LE(std::abs(cmd_.joints[j].setpoint), Model::kJointLimits[j].effort_Nm + 1e-12);
  }
  EXPECT_TRUE(std::isfinite(status_.alpha));
  EXPECT_TRUE(std::isfinite(status_.V));
}

TEST_F(ControllerTick, AllocatesNothingOver10000Ticks) {
  if (!pact::test::allocation_counting_available()) GTEST_SKIP() << "no counting under ASan";
  Sensors s = seated_frame(0.0);
  std::size_t allocations = 0;
  {
    pact::test::AllocationCounter counter;
    for (int k = 1; k <= 10000; ++k) {
      s.time_s = 0.001 * k;
      s.robot.joints[static_cast<int>(J::l_knee)].position_rad = -1.74 + 0.01 * std::sin(0.01 * k);
      s.robot.joints[static_cast<int>(J::l_knee)].velocity_rad_s = 0.1 * std::cos(0.01 * k);
      controller_->tick(s, cmd_, status_);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(status_.faults, 0u);
}

// Every kind of sensor value, poisoned one at a time.
TEST_F(ControllerTick, NonFiniteSensorValuesLatchTheSafeState) {
  const double poisons[] = {std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity()};
  int cases = 0;
  for (double poison : poisons) {
    for (int field = 0; field < 3 * Model::kNumJoints * 2 + 2 * 6 * 6 + 1; ++field) {
      ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
      Sensors s = seated_frame(0.001);
      int f = field;
      if (f == 0) {
        s.time_s = poison;
      } else if ((f -= 1) < 3 * Model::kNumJoints * 2) {
        auto& agent = f < 3 * Model::kNumJoints ? s.robot : s.partner;
        const int g = f % (3 * Model::kNumJoints);
        auto& joint = agent.joints[g / 3];
        (g % 3 == 0   ? joint.position_rad
         : g % 3 == 1 ? joint.velocity_rad_s
                      : joint.torque_Nm) = poison;
      } else {
        f -= 3 * Model::kNumJoints * 2;  // the robot's six sites, then the partner's
        auto& agent = f < 36 ? s.robot : s.partner;
        agent.wrenches[(f % 36) / 6].wrench[f % 6] = poison;
      }
      controller_->tick(s, cmd_, status_);
      EXPECT_NE(status_.faults & pact::firmware::kFaultSensorNonFinite, 0u) << "field " << field;
      EXPECT_TRUE(status_.safe_state);
      expect_safe(cmd_);
      // Latched: good data afterwards does not re-enable.
      controller_->tick(seated_frame(0.002), cmd_, status_);
      EXPECT_TRUE(status_.safe_state);
      expect_safe(cmd_);
      ++cases;
    }
  }
  EXPECT_EQ(cases, 2 * (1 + 6 * Model::kNumJoints + 72));
  // An explicit reset re-enables.
  ASSERT_TRUE(controller_->reset(seated_frame(0.003)));
  controller_->tick(seated_frame(0.004), cmd_, status_);
  EXPECT_EQ(status_.faults, 0u);
  EXPECT_EQ(cmd_.joints[0].mode, JointMode::kTorque);
}

TEST_F(ControllerTick, ImpossibleOrInvalidSamplesFault) {
  Sensors s = seated_frame(0.001);
  s.robot.joints[static_cast<int>(J::l_knee)].position_rad = 3.0;  // knee limit is 0.07 rad
  controller_->tick(s, cmd_, status_);
  EXPECT_NE(status_.faults & pact::firmware::kFaultSensorOutOfRange, 0u);
  expect_safe(cmd_);

  ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
  s = seated_frame(0.001);
  s.partner.joints[3].valid = false;
  controller_->tick(s, cmd_, status_);
  EXPECT_NE(status_.faults & pact::firmware::kFaultSensorInvalid, 0u);
  expect_safe(cmd_);

  // A partner's wrench sample flagged valid is checked (its hands give the bar's share); one
  // flagged invalid is left unused.
  ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
  s = seated_frame(0.001);
  s.partner.wrenches[static_cast<int>(pact::hal::WrenchSite::kLeftHand)].wrench[0] = 1e5;
  controller_->tick(s, cmd_, status_);
  EXPECT_NE(status_.faults & pact::firmware::kFaultSensorOutOfRange, 0u);
  expect_safe(cmd_);
  ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
  s.partner.wrenches[static_cast<int>(pact::hal::WrenchSite::kLeftHand)].valid = false;
  controller_->tick(s, cmd_, status_);
  EXPECT_EQ(status_.faults, 0u);

  ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
  controller_->raise_fault(pact::firmware::kFaultExternal);  // e-stop
  controller_->tick(seated_frame(0.001), cmd_, status_);
  EXPECT_TRUE(status_.safe_state);
  expect_safe(cmd_);
}

// The robot's IMU that reported at init gives the base's rate on the feet: its NaN, its fault
// word or its sample going missing latch the safe state, seated too, as a joint's would; so
// does either agent's gyro past its range. A robot whose IMU did not report at init runs on
// kinematics alone.
TEST_F(ControllerTick, ABadOrMissingGyroFaultsOnceTheImuHasReported) {
  using pact::firmware::kFaultDevice;
  using pact::firmware::kFaultSensorInvalid;
  using pact::firmware::kFaultSensorNonFinite;
  using pact::firmware::kFaultSensorOutOfRange;
  const struct {
    const char* what;
    void (*spoil)(Sensors&);
    std::uint32_t fault;
  } cases[] = {
      {"NaN", [](Sensors& s) { s.robot.imu.angular_velocity_rad_s[1] = std::nan(""); },
       kFaultSensorNonFinite},
      {"out of range", [](Sensors& s) { s.partner.imu.angular_velocity_rad_s[2] = 40.0; },
       kFaultSensorOutOfRange},
      {"fault word", [](Sensors& s) { s.robot.imu.fault_word = 1u; }, kFaultDevice},
      {"missing", [](Sensors& s) { s.robot.imu.valid = false; }, kFaultSensorInvalid},
  };
  for (const auto& c : cases) {
    ASSERT_TRUE(controller_->reset(seated_frame(0.0)));
    Sensors s = seated_frame(0.001);
    c.spoil(s);
    controller_->tick(s, cmd_, status_);
    EXPECT_NE(status_.faults & c.fault, 0u) << c.what;
    expect_safe(cmd_);
  }
  // Without an IMU from the start: no fault.
  Sensors none = seated_frame(0.0);
  none.robot.imu.valid = none.partner.imu.valid = false;
  ASSERT_TRUE(controller_->reset(none));
  none.time_s = 0.001;
  controller_->tick(none, cmd_, status_);
  EXPECT_EQ(status_.faults, 0u);
}

TEST_F(ControllerTick, AHandPullStartsTheCoMMove) {
  Sensors s = seated_frame(0.0);
  for (int k = 1; k <= 4500; ++k) {
    s.time_s = 0.001 * k;
    if (k > 100) {
      // 20 N along world +x at both hands, given in each hand's contact frame.
      for (auto [site, frame] :
           {std::pair{pact::hal::WrenchSite::kLeftHand, Model::FrameId::l_hand_contact},
            std::pair{pact::hal::WrenchSite::kRightHand, Model::FrameId::r_hand_contact}}) {
        const Eigen::Vector3d local =
            controller_->robot_data().frame_rotation[static_cast<int>(frame)].transpose() *
            Eigen::Vector3d(20.0, 0.0, 0.0);
        auto& w = s.robot.wrenches[static_cast<int>(site)].wrench;
        w = {local.x(), local.y(), local.z(), 0.0, 0.0, 0.0};
      }
    }
    controller_->tick(s, cmd_, status_);
  }
  EXPECT_EQ(status_.state, pact::firmware::SitToStandState::kMoveComForward);
  EXPECT_EQ(status_.transitions, 1u);
  EXPECT_NEAR(controller_->state_machine().state_entry_time_s(), 3.001, 1e-9);
  // The CoM reference has moved forward: 1.499 s into a 1.5 s move of +0.1167 m.
  EXPECT_GT(status_.com_desired_m[0] - status_.com_m[0], 0.05);
}

// On the feet the ankles may not ask more of a sole than its normal force can react inside the
// CoP box (|tau| <= Fz * distance to the nearest edge); seated, they are not so limited.
// run_onto_the_feet (onto_the_feet.hpp) drives the tick from seated onto the feet with synthetic
// hand pulls and foot loads, calling check() on every tick on the feet.
template <typename Check>
int run_onto_the_feet(Controller& controller, Commands& cmd, TickStatus& status, Check check,
                      double on_feet_N = 10.0, int ticks = 5000) {
  return pact::test::run_onto_the_feet<Model>(controller, cmd, status, check, on_feet_N, ticks);
}

// Expects each modelled sole's wrench of this tick inside its friction and CoP limits; counts
// the soles checked and those with the CoP at a front or back edge.
void expect_soles_within_limits_now(const Controller& controller, const TickStatus& status,
                                    const pact::firmware::ControllerConfig& config, int& soles,
                                    int& at_an_edge) {
  using pact::firmware::ContactKind;
  const pact::firmware::CopBox& box = config.cop_box_m;
  const double mu = config.qp.friction_coefficient, tol = 1e-6;
  for (int i = 0; i < status.contact_count; ++i) {
    if (status.contact_kinds[i] != ContactKind::kRobotEnvironment) continue;
    const int frame = controller.contacts()[i].robot_frame;
    const Eigen::Matrix3d& R = controller.robot_data().frame_rotation[frame];
    Eigen::Vector3d f, m;
    for (int k = 0; k < 3; ++k) {
      f(k) = status.contact_wrenches[6 * i + k];
      m(k) = status.contact_wrenches[6 * i + 3 + k];
    }
    const Eigen::Vector3d fl = R.transpose() * f, ml = R.transpose() * m;
    ++soles;
    EXPECT_GE(fl.z(), config.qp.min_normal_force_N - tol);
    EXPECT_LE(std::abs(fl.x()), mu * fl.z() + tol);
    EXPECT_LE(std::abs(fl.y()), mu * fl.z() + tol);
    const double x_cop = -ml.y() / fl.z(), y_cop = ml.x() / fl.z();
    EXPECT_GE(x_cop, box.x_min - tol);
    EXPECT_LE(x_cop, box.x_max + tol);
    EXPECT_GE(y_cop, box.y_min - tol);
    EXPECT_LE(y_cop, box.y_max + tol);
    at_an_edge += std::abs(x_cop - box.x_min) < 1e-4 || std::abs(x_cop - box.x_max) < 1e-4;
  }
}

// Checks every sole limit of the QP on the feet, on a controller built from `config`.
void expect_soles_within_limits(const pact::firmware::ControllerConfig& config) {
  const auto owned = std::make_unique<Controller>(config);  // 231 kB: not on the stack
  Controller& controller = *owned;
  ASSERT_TRUE(controller.init(seated_frame(0.0)));
  Commands cmd;
  TickStatus status;
  int soles = 0, at_an_edge = 0;
  const int checked = run_onto_the_feet(controller, cmd, status, [&] {
    expect_soles_within_limits_now(controller, status, config, soles, at_an_edge);
    for (int j = 0; j < Model::kNumJoints; ++j) {
      EXPECT_LE(std::abs(cmd.joints[j].setpoint), Model::kJointLimits[j].effort_Nm + 1e-9);
    }
  });
  EXPECT_GT(checked, 100) << "the state machine reached the feet";
  EXPECT_EQ(soles, 2 * checked);
  EXPECT_GT(at_an_edge, 0) << "a CoP limit bound, not merely unneeded";
  EXPECT_EQ(controller.qp_failures(), 0u);
}

TEST(ControllerTickQp, OnTheFeetTheQpKeepsEachSoleInsideItsFrictionAndCopLimits) {
  expect_soles_within_limits(pact::firmware::ControllerConfig{});
}

// Seated the grips are compliant (their force mostly the hands' readings); on the feet they are
// rigid rows (ContactModel::design_note_on_feet: the readings' loop through the law rang there).
TEST(ControllerTickQp, SeatedTheGripsAreCompliantAndReadOnTheFeetRigidAndUnread) {
  using pact::firmware::ContactKind;
  for (bool rigid_on_feet : {true, false}) {
    pact::firmware::ControllerConfig config;
    config.contact_model.design_note_on_feet = rigid_on_feet;
    const auto owned = std::make_unique<Controller>(config);
    Controller& controller = *owned;
    ASSERT_TRUE(controller.init(seated_frame(0.0)));
    auto grips = [&](bool& all_rigid, bool& all_compliant) {
      int n = 0;
      all_rigid = all_compliant = true;
      for (int i = 0; i < controller.contacts().count(); ++i) {
        const auto& c = controller.contacts()[i];
        if (c.kind != ContactKind::kMutual) continue;
        ++n;
        all_rigid = all_rigid && c.compliance.rigid();
        for (bool r : c.compliance.rigid_axis) all_compliant = all_compliant && !r;
      }
      return n;
    };
    Commands cmd;
    TickStatus status;
    controller.tick(seated_frame(0.001), cmd, status);  // contacts() is the model's, this tick's
    ASSERT_EQ(status.faults, 0u);
    bool rigid = false, compliant = false;
    ASSERT_EQ(grips(rigid, compliant), 2);
    EXPECT_TRUE(compliant);
    EXPECT_TRUE(controller.contact_model_now(config.contact_model).from_sensors);
    int on_feet = 0;
    run_onto_the_feet(controller, cmd, status, [&] {
      ASSERT_EQ(grips(rigid, compliant), 2);
      EXPECT_EQ(rigid, rigid_on_feet);
      EXPECT_EQ(compliant, !rigid_on_feet);
      // and no contact starts from its reading
      EXPECT_EQ(controller.contact_model_now(config.contact_model).from_sensors, !rigid_on_feet);
      ++on_feet;
    });
    EXPECT_GT(on_feet, 100);
  }
}

// The bar's loop between R's hands (ContactModel::rigid_bar_loop) is a contact of the model
// only where the grips are rigid (on the feet): with compliant grips the hands' readings carry
// the bar's squeeze. It is rigid and reads no sensor; off (the default) it is never a contact.
TEST(ControllerTickQp, TheBarsLoopIsAContactOnlyWithRigidGrips) {
  using pact::firmware::ContactKind;
  for (bool loop : {true, false}) {
    pact::firmware::ControllerConfig config;
    config.contact_model.rigid_bar_loop = loop;
    const auto owned = std::make_unique<Controller>(config);
    Controller& controller = *owned;
    ASSERT_TRUE(controller.init(seated_frame(0.0)));
    auto loops = [&] {
      int n = 0;
      for (int i = 0; i < controller.contacts().count(); ++i) {
        const auto& c = controller.contacts()[i];
        if (c.kind != ContactKind::kRobotLoop) continue;
        ++n;
        EXPECT_TRUE(c.compliance.rigid());
        EXPECT_EQ(c.robot_wrench_site, -1);
        EXPECT_NE(c.robot_frame, c.loop_frame);
      }
      return n;
    };
    Commands cmd;
    TickStatus status;
    controller.tick(seated_frame(0.001), cmd, status);
    ASSERT_EQ(status.faults, 0u);
    EXPECT_EQ(loops(), 0) << "seated, compliant grips";
    int on_feet = 0;
    run_onto_the_feet(controller, cmd, status, [&] {
      EXPECT_EQ(loops(), loop ? 1 : 0) << "on the feet, rigid grips";
      ++on_feet;
    });
    EXPECT_GT(on_feet, 100);
  }
}

// Robot-only, the coupled model holds R's own contacts and not the bar's, so its rows are not
// those of the controller's full contact set: the sole limits and the status must follow the
// model's (they once read the partner's rows for the soles').
TEST(ControllerTickQp, RobotOnlyOnTheFeetTheQpKeepsEachSoleInsideItsLimits) {
  pact::firmware::ControllerConfig config;
  config.mode = pact::firmware::ControlMode::kRobotOnly;
  ASSERT_TRUE(config.bar_held);
  expect_soles_within_limits(config);
}

TEST_F(ControllerTick, OnTheFeetTheQpAllocatesNothing) {
  if (!pact::test::allocation_counting_available()) GTEST_SKIP() << "no counting under ASan";
  std::size_t allocations = 0;
  int ticks = 0;
  {
    pact::test::AllocationCounter counter;
    ticks = run_onto_the_feet(*controller_, cmd_, status_, [] {});
    allocations = counter.count();
  }
  EXPECT_GT(ticks, 100);
  EXPECT_EQ(allocations, 0u);
}

// A clock that moves 1 us each time it is read: a solve timed on it takes exactly 1 us.
class SteppingClock final : public pact::hal::Clock {
 public:
  std::int64_t now_ns() const noexcept override { return now_ns_ += 1000; }
  pact::hal::Status sleep_until_ns(std::int64_t) noexcept override {
    return pact::hal::Status::kOk;
  }

 private:
  mutable std::int64_t now_ns_ = 0;
};

// The status carries what the tick did: b_H, the partner's share of the momentum rate, as the
// coupled model gives it for the partner's measured torques, and the QP's solve time on the
// clock it was given, on the feet only (seated there is no QP), with its iterations and the
// constraints its warm start began from.
TEST(ControllerTickQp, TheStatusCarriesThePartnersShareAndTheQpsSolve) {
  auto controller = std::make_unique<Controller>(pact::firmware::ControllerConfig{});
  SteppingClock clock;
  controller->time_solves_on(&clock);
  const Sensors seated = seated_frame(0.0);
  ASSERT_TRUE(controller->init(seated));
  Commands cmd;
  TickStatus status;
  Sensors next = seated_frame(0.001);
  for (int j = 0; j < Model::kNumJoints; ++j)
    next.partner.joints[j].torque_Nm = 0.5 * static_cast<double>(j % 3 - 1);  // the partner acts
  controller->tick(next, cmd, status);
  ASSERT_EQ(status.faults, 0u);
  EXPECT_EQ(status.qp_solve_time_s, 0.0) << "seated: no QP";
  auto expect_partner_share = [&](const Sensors& s) {
    Eigen::Matrix<double, Model::kNumJoints, 1> tau_H;
    for (int j = 0; j < Model::kNumJoints; ++j) tau_H(j) = s.partner.joints[j].torque_Nm;
    Eigen::Matrix<double, 6, Model::kNumJoints> A;
    Eigen::Matrix<double, 6, 1> b_H, c;
    controller->coupled().robot_momentum_task(tau_H, A, b_H, c);
    EXPECT_GT(b_H.norm(), 1e-3) << "the partner's torques move the robot";
    // Near, not equal: two call sites of the same arithmetic may fuse multiply-adds
    // differently (aarch64).
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(status.partner_momentum_rate[k], b_H(k), 1e-9 * (1.0 + std::abs(b_H(k)))) << k;
  };
  expect_partner_share(next);
  int on_feet = 0;
  int iterated = 0, warm = 0;
  run_onto_the_feet(*controller, cmd, status, [&] {
    EXPECT_DOUBLE_EQ(status.qp_solve_time_s, 1e-6);
    iterated += status.qp_iterations > 0;
    warm += status.qp_warm_constraints > 0;
    ++on_feet;
  });
  EXPECT_GT(on_feet, 100);
  EXPECT_GT(iterated, 0) << "constraints entered the active set";
  EXPECT_GT(warm, on_feet / 2) << "most solves started from the last active set";
}

// An unfinished QP's last iterate can lie far outside every bound; the controller holds the
// last optimal torque instead. With the iteration cap at one, a warm-started solve finishes
// when at most one constraint has to enter; every 25 ticks the partner's torques switch sign,
// which moves several at once, and that tick's solve is cut. Each tick whose solve failed
// repeats the tick before's command exactly.
TEST(ControllerTickQp, AFailedSolveHoldsTheLastOptimalTorque) {
  pact::firmware::ControllerConfig config;
  config.qp.max_iterations = 1;
  auto controller = std::make_unique<Controller>(config);
  ASSERT_TRUE(controller->init(seated_frame(0.0)));
  Commands cmd;
  TickStatus status;
  std::array<double, Model::kNumJoints> previous{};
  std::uint64_t failures = 0;
  int held = 0, solved = 0;
  bool have_previous = false;
  for (int k = 1; k <= 5000; ++k) {
    const bool on_feet = status.state >= pact::firmware::SitToStandState::kTransferToFeet;
    Sensors s = pact::test::onto_the_feet_frame<Model>(*controller, status, k, 10.0);
    const double sign = (k / 25) % 2 == 0 ? 1.0 : -1.0;
    for (int j = 0; j < Model::kNumJoints; ++j)
      s.partner.joints[j].torque_Nm = sign * 4.0 * static_cast<double>(j % 3 - 1);
    controller->tick(s, cmd, status);
    ASSERT_EQ(status.faults, 0u) << "tick " << k;
    if (!on_feet || status.state < pact::firmware::SitToStandState::kTransferToFeet) continue;
    const bool failed = controller->qp_failures() > failures;
    failures = controller->qp_failures();
    if (failed && have_previous) {
      ++held;
      for (int j = 0; j < Model::kNumJoints; ++j)
        EXPECT_EQ(cmd.joints[j].setpoint, previous[j]) << Model::kJointNames[j];
    }
    if (!failed) ++solved;
    have_previous = !failed || have_previous;
    for (int j = 0; j < Model::kNumJoints; ++j) previous[j] = cmd.joints[j].setpoint;
  }
  EXPECT_GT(held, 0) << "no solve failed: the cap is not low enough to test the hold";
  EXPECT_GT(solved, 0) << "no solve finished";
}

// The commands of every tick on the feet of a run onto the feet (80 N on each sole) by a
// controller built from config, and the state it ends in: the reference that a second run is
// compared with, tick by tick.
std::vector<std::array<double, Model::kNumJoints>> commands_on_the_feet(
    const pact::firmware::ControllerConfig& config, int ticks,
    pact::firmware::SitToStandState& end_state) {
  auto controller = std::make_unique<Controller>(config);
  EXPECT_TRUE(controller->init(seated_frame(0.0)));
  Commands cmd;
  TickStatus status;
  std::vector<std::array<double, Model::kNumJoints>> commands;
  commands.reserve(static_cast<std::size_t>(ticks) + 1000);  // reserved: no growth
  run_onto_the_feet(
      *controller, cmd, status,
      [&] {
        std::array<double, Model::kNumJoints> t{};
        for (int j = 0; j < Model::kNumJoints; ++j) t[j] = cmd.joints[j].setpoint;
        commands.push_back(t);
      },
      80.0, ticks);
  end_state = status.state;
  return commands;
}

// Standing (state 4 once its CoM move has ended) the momentum observer, the base-orientation
// task and the standing posture task act, and nothing else changes: until then the commands are
// those of a controller without them, bit for bit. The synthetic frame never moves, so the
// sensors' momentum rate (160 N on the feet and 40 N forward on the hands against the robot's
// weight) is far from what the model predicts: the observer's estimate must grow from zero.
TEST(ControllerTickStanding, TheStandingTasksActOnlyStandingAndAllocateNothing) {
  using pact::firmware::SitToStandState;
  pact::firmware::ControllerConfig without;
  without.momentum_observer.enabled = false;
  without.base_orientation.enabled = false;
  without.standing_posture.enabled = false;
  const int ticks = 9000;
  SitToStandState end_b{};
  const auto before = commands_on_the_feet(without, ticks, end_b);
  ASSERT_EQ(end_b, SitToStandState::kLift);
  auto a = std::make_unique<Controller>(pact::firmware::ControllerConfig{});
  ASSERT_TRUE(a->init(seated_frame(0.0)));

  Commands cmd;
  TickStatus status;
  std::size_t allocations = 0;
  int k = 0, same_before = 0, standing_ticks = 0, differ_standing = 0, biased = 0;
  {
    pact::test::AllocationCounter counter;
    run_onto_the_feet(
        *a, cmd, status,
        [&] {
          const auto& sm = a->state_machine();
          const bool up = sm.state() == SitToStandState::kLift &&
                          status.time_s >= sm.state_entry_time_s() + sm.parameters().com_duration_s;
          double d = 0.0;
          for (int j = 0; j < Model::kNumJoints; ++j) {
            d = std::max(d, std::abs(cmd.joints[j].setpoint - before[k][j]));
          }
          ++k;
          double bias = 0.0;
          for (double x : status.momentum_rate_bias) bias = std::max(bias, std::abs(x));
          if (!up) {
            same_before += d == 0.0 && bias == 0.0;
          } else {
            ++standing_ticks;
            differ_standing += d > 1e-6;
            biased += bias > 1.0;
          }
        },
        80.0, ticks);
    allocations = counter.count();
  }
  if (pact::test::allocation_counting_available()) {  // not under ASan
    EXPECT_EQ(allocations, 0u);
  }
  ASSERT_EQ(k, static_cast<int>(before.size()));
  EXPECT_GT(standing_ticks, 1000) << "the run reached standing";
  EXPECT_EQ(same_before, k - standing_ticks) << "before standing, the same commands";
  EXPECT_GT(differ_standing, standing_ticks - 5) << "standing, other commands";
  EXPECT_GT(biased, standing_ticks / 2) << "the observer saw the model's error";
}

// Standing, the base and posture tasks are terms of the QP, so its limits bind what it sends:
// on every standing tick each sole's wrench is inside its friction and CoP limits and no
// torque is over its limit.
TEST(ControllerTickStanding, WithTheStandingTasksEverySoleStaysInsideItsLimits) {
  using pact::firmware::SitToStandState;
  const pact::firmware::ControllerConfig config;
  auto a = std::make_unique<Controller>(config);
  ASSERT_TRUE(a->init(seated_frame(0.0)));
  Commands cmd;
  TickStatus status;
  int standing_ticks = 0, soles = 0, at_an_edge = 0;
  run_onto_the_feet(
      *a, cmd, status,
      [&] {
        const auto& sm = a->state_machine();
        const bool up = sm.state() == SitToStandState::kLift &&
                        status.time_s >= sm.state_entry_time_s() + sm.parameters().com_duration_s;
        if (!up) return;
        ++standing_ticks;
        expect_soles_within_limits_now(*a, status, config, soles, at_an_edge);
        for (int j = 0; j < Model::kNumJoints; ++j) {
          EXPECT_LE(std::abs(cmd.joints[j].setpoint), Model::kJointLimits[j].effort_Nm + 1e-9);
        }
      },
      80.0, 9000);
  EXPECT_GT(standing_ticks, 1000) << "the run reached standing";
  EXPECT_EQ(soles, 2 * standing_ticks);
}

}  // namespace
