// The firmware's tick against the fake HAL backend: commands reach the backend every tick, a
// failed read or a device fault word latches the safe state until reset, and nothing is
// allocated.
#include "loop/control_tick.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "allocation_counter.hpp"
#include "control/sit_to_stand_controller.hpp"
#include "pact/hal/fake_backend.hpp"
#include "pact_icub_algorithms.hpp"
#include "seated_sensor_frame.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using Controller = pact::firmware::SitToStandController<Model, Model>;
constexpr int kN = Model::kNumJoints;
using Backend = pact::hal::FakeBackend<kN, kN>;

class ControlTick : public ::testing::Test {
 protected:
  void SetUp() override {
    backend_.sensors() = pact::test::seated_sensor_frame<Model>(0.0);
    ASSERT_EQ(backend_.start(), pact::hal::Status::kOk);
    backend_.read(*sensors_);
    ASSERT_TRUE(controller_->init(*sensors_));
  }
  pact::hal::Status tick() {
    const auto s =
        pact::firmware::control_tick(backend_, *controller_, *sensors_, commands_, status_);
    backend_.clock().sleep_until_ns(backend_.clock().now_ns() + 1000000);
    return s;
  }
  bool all_damping() const {
    for (const auto& c : backend_.robot_commands().joints) {
      if (c.mode != pact::hal::JointMode::kDamping || c.setpoint != 0.0) return false;
    }
    return true;
  }

  Backend backend_;
  std::unique_ptr<Controller> controller_ =
      std::make_unique<Controller>(pact::firmware::ControllerConfig{});
  std::unique_ptr<Controller::Sensors> sensors_ = std::make_unique<Controller::Sensors>();
  Controller::Commands commands_{};
  pact::firmware::TickStatus status_{};
};

TEST_F(ControlTick, WritesTorqueCommandsEveryTickOnTheBackendsClock) {
  for (int k = 0; k < 10; ++k) ASSERT_EQ(tick(), pact::hal::Status::kOk);
  EXPECT_EQ(backend_.robot_writes(), 10);
  EXPECT_NEAR(status_.time_s, 0.009, 1e-12);  // the tenth tick read at 9 ms
  for (const auto& c : backend_.robot_commands().joints)
    EXPECT_EQ(c.mode, pact::hal::JointMode::kTorque);
  EXPECT_FALSE(status_.safe_state);
}

TEST_F(ControlTick, AFailedReadLatchesTheSafeStateUntilReset) {
  tick();
  backend_.set_read_status(pact::hal::Status::kDeviceTimeout);
  EXPECT_EQ(tick(), pact::hal::Status::kDeviceTimeout);
  EXPECT_TRUE(all_damping());
  backend_.set_read_status(pact::hal::Status::kOk);
  for (int k = 0; k < 5; ++k) tick();
  EXPECT_TRUE(all_damping()) << "a fault clears only on reset";
  EXPECT_NE(status_.faults & pact::firmware::kFaultExternal, 0u);
  backend_.read(*sensors_);
  ASSERT_TRUE(controller_->reset(*sensors_));
  tick();
  EXPECT_FALSE(all_damping());
}

TEST_F(ControlTick, ADeviceFaultWordLatchesTheSafeState) {
  tick();
  backend_.sensors().robot.joints[5].fault_word = pact::hal::kDeviceOverTemperature;
  tick();
  EXPECT_TRUE(all_damping());
  EXPECT_NE(status_.faults & pact::firmware::kFaultDevice, 0u);
  backend_.sensors().robot.joints[5].fault_word = pact::hal::kDeviceOk;
  tick();
  EXPECT_TRUE(all_damping());
}

TEST_F(ControlTick, AllocatesNothingOver5000Ticks) {
  if (!pact::test::allocation_counting_available()) GTEST_SKIP() << "no counting under ASan";
  tick();
  std::size_t allocations = 0;
  {
    pact::test::AllocationCounter counter;
    for (int k = 0; k < 5000; ++k) tick();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
