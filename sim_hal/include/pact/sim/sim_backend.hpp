// The simulated plant behind the HAL interface: what the firmware and the partner's driver
// see is the same as with a real backend. The clock is the plant's: sleeping until the next
// tick steps the physics, so a run is deterministic and in lockstep with the loop.
#pragma once

#include "pact/hal/backend.hpp"
#include "pact/sim/plant.hpp"

namespace pact::sim {

class SimClock final : public hal::Clock {
 public:
  explicit SimClock(Plant& plant) : plant_(plant) {}
  std::int64_t now_ns() const noexcept override { return plant_.time_ns(); }
  hal::Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    while (plant_.time_ns() < t_ns) plant_.step();
    return hal::Status::kOk;
  }

 private:
  Plant& plant_;
};

template <int kPartnerJoints, int kRobotJoints>
class SimBackend final : public hal::Backend<kPartnerJoints, kRobotJoints> {
 public:
  using Base = hal::Backend<kPartnerJoints, kRobotJoints>;
  explicit SimBackend(Plant& plant) : plant_(plant), clock_(plant) {}

  hal::Status start() noexcept override {
    if (plant_.num_joints(Agent::kPartner) != kPartnerJoints ||
        plant_.num_joints(Agent::kRobot) != kRobotJoints) {
      return hal::Status::kNotInitialized;  // the plant was built for other models
    }
    return hal::Status::kOk;
  }
  void stop() noexcept override {
    typename Base::RobotCommands idle{};
    plant_.set_commands(Agent::kRobot, idle.joints.data(), kRobotJoints);
  }
  hal::Status read(typename Base::Sensors& s) noexcept override {
    s.time_s = static_cast<double>(clock_.now_ns()) * 1e-9;
    plant_.read(Agent::kPartner, s.partner.joints.data(), kPartnerJoints, s.partner.wrenches.data(),
                s.partner.imu);
    plant_.read(Agent::kRobot, s.robot.joints.data(), kRobotJoints, s.robot.wrenches.data(),
                s.robot.imu);
    return hal::Status::kOk;
  }
  hal::Status write_robot(const typename Base::RobotCommands& c) noexcept override {
    plant_.set_commands(Agent::kRobot, c.joints.data(), kRobotJoints);
    return hal::Status::kOk;
  }
  hal::Status write_partner(const typename Base::PartnerCommands& c) noexcept override {
    plant_.set_commands(Agent::kPartner, c.joints.data(), kPartnerJoints);
    return hal::Status::kOk;
  }
  hal::Clock& clock() noexcept override { return clock_; }

 private:
  Plant& plant_;
  SimClock clock_;
};

}  // namespace pact::sim
