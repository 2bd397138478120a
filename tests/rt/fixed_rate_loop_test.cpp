// The fixed-rate loop with the controller on a scripted backend: operator requests act in the
// tick that takes them (e-stop safe at once), start is refused after a fault, reset re-enables
// from the measured state without a torque jump, a run of overruns is a fault, and thousands
// of ticks with operator traffic allocate nothing.
#include "runtime/fixed_rate_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "allocation_counter.hpp"
#include "control/sit_to_stand_controller.hpp"
#include "loop_test_backend.hpp"
#include "pact_icub_algorithms.hpp"
#include "seated_sensor_frame.hpp"

namespace pact::firmware {
namespace {

using Model = model::pact_icub::Model;
using Controller = SitToStandController<Model, Model>;
constexpr int kN = Model::kNumJoints;
using Backend = test::LoopTestBackend<kN>;
using Loop = FixedRateLoop<Controller, kN, kN>;

class FixedRateLoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    backend_->sensors() = test::seated_sensor_frame<Model>(0.0);
    LoopConfig c;
    c.max_consecutive_overruns = 3;
    loop_ = std::make_unique<Loop>(*backend_, *controller_, *mailbox_, c, log_.get(), stats_.get());
    loop_->start();
  }
  // Posts a request, runs one tick, returns the outcome.
  OperatorResult request(OperatorCommand c) {
    const std::uint32_t seq = mailbox_->post(c);
    loop_->step();
    return mailbox_->result(seq);
  }
  double torque(std::size_t tick) const { return backend_->command_at(tick).setpoint; }

  std::unique_ptr<Backend> backend_ = std::make_unique<Backend>();
  std::unique_ptr<Controller> controller_ = std::make_unique<Controller>(ControllerConfig{});
  std::unique_ptr<OperatorMailbox> mailbox_ = std::make_unique<OperatorMailbox>();
  std::unique_ptr<LogRing> log_ = std::make_unique<LogRing>();
  std::unique_ptr<StatsRing> stats_ = std::make_unique<StatsRing>();
  std::unique_ptr<Loop> loop_;
};

TEST_F(FixedRateLoopTest, SafeUntilStartedThenTorqueControlled) {
  loop_->run(5);
  EXPECT_TRUE(backend_->safe_at(4)) << "no control before the operator's start";
  EXPECT_EQ(request(OperatorCommand::kStart), OperatorResult::kDone);
  EXPECT_EQ(backend_->command_at(5).mode, hal::JointMode::kTorque) << "the start tick controls";
  loop_->run(5);
  EXPECT_EQ(backend_->writes(), 11u);
}

TEST_F(FixedRateLoopTest, EStopMakesTheVeryTickThatTakesItSafe) {
  request(OperatorCommand::kStart);
  loop_->run(20);
  const std::size_t k = backend_->writes();
  EXPECT_EQ(request(OperatorCommand::kEStop), OperatorResult::kDone);
  EXPECT_FALSE(backend_->safe_at(k - 1));
  EXPECT_TRUE(backend_->safe_at(k)) << "the e-stop tick itself wrote zero torque plus damping";
  EXPECT_NE(controller_->faults() & kFaultEStop, 0u);
}

TEST_F(FixedRateLoopTest, StartIsRefusedWhileAFaultIsLatchedAndResetReenables) {
  request(OperatorCommand::kStart);
  loop_->run(10);
  request(OperatorCommand::kEStop);
  EXPECT_EQ(request(OperatorCommand::kStart), OperatorResult::kRefusedFaultLatched);
  EXPECT_TRUE(backend_->safe_at(backend_->writes() - 1));
  EXPECT_EQ(request(OperatorCommand::kReset), OperatorResult::kDone);
  EXPECT_EQ(backend_->command_at(backend_->writes() - 1).mode, hal::JointMode::kTorque);
}

TEST_F(FixedRateLoopTest, StopIsUndoneByStart) {
  request(OperatorCommand::kStart);
  loop_->run(10);
  EXPECT_EQ(request(OperatorCommand::kStop), OperatorResult::kDone);
  EXPECT_TRUE(backend_->safe_at(backend_->writes() - 1));
  EXPECT_EQ(request(OperatorCommand::kStart), OperatorResult::kDone);
  EXPECT_FALSE(backend_->safe_at(backend_->writes() - 1));
}

// While the robot sat in the safe state its joints moved (it slumped). Reset seeds every
// reference from where it is now, so the first torque after reset is the one a controller
// freshly started there commands, and the torque does not jump in the ticks after it.
TEST_F(FixedRateLoopTest, ResetAfterAFaultReenablesWithoutATorqueJump) {
  request(OperatorCommand::kStart);
  loop_->run(200);
  request(OperatorCommand::kEStop);
  loop_->run(50);
  using J = Model::Joint;
  auto& joints = backend_->sensors().robot.joints;
  joints[static_cast<int>(J::torso_pitch)].position_rad += 0.15;
  joints[static_cast<int>(J::l_hip_pitch)].position_rad -= 0.08;
  joints[static_cast<int>(J::l_shoulder_pitch)].position_rad += 0.2;
  loop_->run(5);
  ASSERT_EQ(request(OperatorCommand::kReset), OperatorResult::kDone);
  const std::size_t k = backend_->writes() - 1;
  const auto after_reset = backend_->last_commands();
  const std::int64_t reset_ns = backend_->clock().now_ns();
  loop_->run(20);

  // The same controller, started fresh on the slumped robot at the same time.
  auto fresh_backend = std::make_unique<Backend>();
  fresh_backend->sensors() = backend_->sensors();
  fresh_backend->clock().sleep_until_ns(reset_ns);
  Controller fresh(ControllerConfig{});
  auto s = std::make_unique<Controller::Sensors>();
  fresh_backend->read(*s);
  ASSERT_TRUE(fresh.init(*s));
  Controller::Commands fresh_cmd{};
  TickStatus st;
  fresh.tick(*s, fresh_cmd, st);
  double worst_vs_fresh = 0.0;
  for (int j = 0; j < kN; ++j) {
    worst_vs_fresh = std::max(
        worst_vs_fresh, std::abs(after_reset.joints[j].setpoint - fresh_cmd.joints[j].setpoint));
  }
  EXPECT_LT(worst_vs_fresh, 1e-6) << "reset must seed the references from the measured state";
  double worst_step = 0.0;
  for (std::size_t t = k; t < k + 20; ++t) {
    worst_step = std::max(worst_step, std::abs(torque(t + 1) - torque(t)));
  }
  EXPECT_LT(worst_step, 0.5) << "N m per tick on joint " << Backend::kRecordedJoint;
}

TEST_F(FixedRateLoopTest, ARunOfOverrunsIsAFaultThatOnlyResetClears) {
  request(OperatorCommand::kStart);
  backend_->set_work_ns_per_tick(1'500'000);  // each tick's work outlasts the 1 ms period
  loop_->run(3);
  EXPECT_EQ(controller_->faults() & kFaultOverrun, 0u) << "3 overruns: the fault is raised next";
  loop_->run(1);
  EXPECT_NE(controller_->faults() & kFaultOverrun, 0u);
  EXPECT_TRUE(backend_->safe_at(backend_->writes() - 1));
  EXPECT_EQ(loop_->timer().overruns(), 4u);
  EXPECT_GE(loop_->timer().missed_periods(), 4u);
  backend_->set_work_ns_per_tick(100'000);
  loop_->run(5);
  EXPECT_TRUE(backend_->safe_at(backend_->writes() - 1)) << "latched";
  EXPECT_EQ(request(OperatorCommand::kReset), OperatorResult::kDone);
  EXPECT_FALSE(backend_->safe_at(backend_->writes() - 1));
}

TEST_F(FixedRateLoopTest, LogsEveryTickInOrderAndPublishesStatistics) {
  request(OperatorCommand::kStart);
  loop_->run(99);
  LogRecord r;
  std::uint64_t n = 0;
  while (log_->pop(r)) {
    EXPECT_EQ(r.tick, n);
    ++n;
  }
  EXPECT_EQ(n, 100u);
  LoopStats s;
  int published = 0;
  while (stats_->pop(s)) ++published;
  EXPECT_EQ(published, 2);  // every 50 ticks
  EXPECT_EQ(s.tick, 100u);
  EXPECT_EQ(s.safe_state, 0u);
}

TEST_F(FixedRateLoopTest, ThousandsOfTicksWithOperatorTrafficAllocateNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "the sanitizer owns malloc";
  request(OperatorCommand::kStart);
  loop_->run(10);
  test::AllocationCounter count;
  LogRecord r;
  for (int round = 0; round < 10; ++round) {
    loop_->run(400);
    request(OperatorCommand::kEStop);
    loop_->run(50);
    request(OperatorCommand::kReset);
  }
  EXPECT_EQ(count.count(), 0u);
  EXPECT_GT(log_->dropped(), 0u) << "the undrained ring overflowed: records dropped, none grown";
  while (log_->pop(r)) {
  }
}

}  // namespace
}  // namespace pact::firmware
