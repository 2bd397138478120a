// What the firmware reads once per tick, at joint-board level: plain data, sized at compile
// time. A backend (simulated plant, CAN buses) fills it; the firmware never sees how.
#pragma once

#include <array>
#include <cstdint>

#include "pact/hal/device_fault.hpp"

namespace pact::hal {

struct JointSample {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double torque_Nm = 0.0;        // measured joint torque
  std::uint32_t age_us = 0;      // since the board sampled it
  bool valid = false;            // the board answered and flagged the sample good
  std::uint32_t fault_word = 0;  // the drive's DeviceFault bits
};

// A 6-axis force/torque measurement: the wrench the environment or the partner applies on the
// robot, [force (N); torque about the site's contact-frame origin (N m)], expressed in the
// contact frame of its site (the backend moves it there from the sensor's own frame).
struct WrenchSample {
  std::array<double, 6> wrench{};
  std::uint32_t age_us = 0;
  bool valid = false;
  std::uint32_t fault_word = 0;  // the sensor's DeviceFault bits
};

struct ImuSample {
  std::array<double, 4> orientation_wxyz{1.0, 0.0, 0.0, 0.0};  // world_R_imu as a quaternion
  std::array<double, 3> angular_velocity_rad_s{};              // in the IMU frame
  std::array<double, 3> linear_acceleration_m_s2{};            // proper acceleration, IMU frame
  std::uint32_t age_us = 0;
  bool valid = false;
  std::uint32_t fault_word = 0;  // the IMU's DeviceFault bits
};

// The contact sites that carry a force/torque sensor on each agent.
enum class WrenchSite : std::uint8_t {
  kLeftHand = 0,
  kRightHand = 1,
  kLeftFoot = 2,
  kRightFoot = 3,
  kLeftUpperLeg = 4,
  kRightUpperLeg = 5,
};
inline constexpr int kNumWrenchSites = 6;

template <int kJoints>
struct AgentSensors {
  std::array<JointSample, kJoints> joints{};
  std::array<WrenchSample, kNumWrenchSites> wrenches{};
  ImuSample imu{};

  const WrenchSample& wrench(WrenchSite s) const { return wrenches[static_cast<int>(s)]; }
};

// One tick's input: both agents (the partner's joints are measured too), and the time the
// HAL clock gave the sample.
template <int kPartnerJoints, int kRobotJoints>
struct SensorFrame {
  double time_s = 0.0;
  AgentSensors<kPartnerJoints> partner{};
  AgentSensors<kRobotJoints> robot{};
};

}  // namespace pact::hal
