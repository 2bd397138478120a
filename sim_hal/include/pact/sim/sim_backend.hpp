// The simulated plant behind the HAL interface: what the firmware and the partner's driver
// see is the same as with a real backend. The clock is the plant's: sleeping until the next
// tick steps the physics, so a run is deterministic and in lockstep with the loop.
#pragma once

#include <optional>

#include "pact/hal/backend.hpp"
#include "pact/sim/plant.hpp"

namespace pact::sim {

// Told when the simulated hardware's physics runs on the caller's thread. ODE allocates inside
// its step; a test that proves the firmware's thread allocation-free uses this to tell the
// hardware's work from the firmware's.
class PhysicsObserver {
 public:
  virtual ~PhysicsObserver() = default;
  virtual void physics_begin() noexcept {}
  virtual void physics_end() noexcept {}
};

class SimClock final : public hal::Clock {
 public:
  explicit SimClock(Plant& plant) : plant_(plant) {}
  std::int64_t now_ns() const noexcept override { return plant_.time_ns(); }
  hal::Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    if (observer_) observer_->physics_begin();
    while (plant_.time_ns() < t_ns) plant_.step();
    if (observer_) observer_->physics_end();
    return hal::Status::kOk;
  }
  void set_observer(PhysicsObserver* o) noexcept { observer_ = o; }

 private:
  Plant& plant_;
  PhysicsObserver* observer_ = nullptr;
};

// Wall-clock pacing for the firmware executable: the loop sleeps on a real clock, and the
// plant advances one tick when the robot's commands are written (the boards act on them during
// the period). A plant slower than real time makes the loop overrun, as a slow bus would.
class PacedPlantClock final : public hal::Clock {
 public:
  PacedPlantClock(Plant& plant, hal::Clock& wall) : plant_(plant), wall_(wall) {}
  std::int64_t now_ns() const noexcept override { return wall_.now_ns(); }
  hal::Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    return wall_.sleep_until_ns(t_ns);
  }
  // One tick of physics, from where the plant is.
  void advance(std::int64_t period_ns) noexcept {
    if (observer_) observer_->physics_begin();
    const std::int64_t target = plant_.time_ns() + period_ns;
    while (plant_.time_ns() < target) plant_.step();
    if (observer_) observer_->physics_end();
  }
  void set_observer(PhysicsObserver* o) noexcept { observer_ = o; }

 private:
  Plant& plant_;
  hal::Clock& wall_;
  PhysicsObserver* observer_ = nullptr;
};

template <int kPartnerJoints, int kRobotJoints>
class SimBackend final : public hal::Backend<kPartnerJoints, kRobotJoints> {
 public:
  using Base = hal::Backend<kPartnerJoints, kRobotJoints>;
  // Lockstep: the plant's clock; sleeping steps the physics.
  explicit SimBackend(Plant& plant) : plant_(plant), clock_(plant) {}
  // Paced: the loop sleeps on `wall`; each write_robot() steps the plant by `period_ns`.
  SimBackend(Plant& plant, hal::Clock& wall, std::int64_t period_ns)
      : plant_(plant), clock_(plant), paced_(PacedPlantClock(plant, wall)), period_ns_(period_ns) {}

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
    if (paced_) paced_->advance(period_ns_);
    return hal::Status::kOk;
  }
  hal::Status write_partner(const typename Base::PartnerCommands& c) noexcept override {
    plant_.set_commands(Agent::kPartner, c.joints.data(), kPartnerJoints);
    return hal::Status::kOk;
  }
  void set_physics_observer(PhysicsObserver* o) noexcept {
    clock_.set_observer(o);
    if (paced_) paced_->set_observer(o);
  }
  hal::Clock& clock() noexcept override {
    if (paced_) return *paced_;
    return clock_;
  }

 private:
  Plant& plant_;
  SimClock clock_;
  std::optional<PacedPlantClock> paced_;
  std::int64_t period_ns_ = 0;
};

}  // namespace pact::sim
