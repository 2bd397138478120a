// Sensor plausibility: NaN, infinity, invalid flags and impossible values become fault bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "control/controller_config.hpp"
#include "control/tick_status.hpp"
#include "pact/hal/sensor_frame.hpp"

namespace pact::firmware {

// Which of an agent's wrench samples the tick uses: none; those flagged valid (each is then
// checked, an invalid one is left unused); or every one (an invalid one is a fault).
enum class WrenchUse : std::uint8_t { kNone, kValidOnes, kAll };

// Fault bits for one agent's samples; the model gives the joints' position limits.
template <typename Model, int kJoints>
std::uint32_t check_sensors(const hal::AgentSensors<kJoints>& s, const SensorLimits& lim,
                            WrenchUse wrenches) noexcept {
  static_assert(kJoints == Model::kNumJoints, "sensor frame and model disagree on joints");
  std::uint32_t faults = 0;
  for (int j = 0; j < kJoints; ++j) {
    const hal::JointSample& x = s.joints[j];
    if (!x.valid) faults |= kFaultSensorInvalid;
    if (x.fault_word != hal::kDeviceOk) faults |= kFaultDevice;
    if (!std::isfinite(x.position_rad) || !std::isfinite(x.velocity_rad_s) ||
        !std::isfinite(x.torque_Nm)) {
      faults |= kFaultSensorNonFinite;
      continue;
    }
    const auto& limits = Model::kJointLimits[j];
    if (x.position_rad < limits.lower_rad - lim.position_margin_rad ||
        x.position_rad > limits.upper_rad + lim.position_margin_rad ||
        std::abs(x.velocity_rad_s) > lim.joint_velocity_rad_s ||
        std::abs(x.torque_Nm) > lim.joint_torque_Nm) {
      faults |= kFaultSensorOutOfRange;
    }
  }
  if (wrenches != WrenchUse::kNone) {
    for (const hal::WrenchSample& w : s.wrenches) {
      if (!w.valid && wrenches == WrenchUse::kValidOnes) continue;  // unused
      if (!w.valid) faults |= kFaultSensorInvalid;
      if (w.fault_word != hal::kDeviceOk) faults |= kFaultDevice;
      for (int k = 0; k < 6; ++k) {
        if (!std::isfinite(w.wrench[k])) {
          faults |= kFaultSensorNonFinite;
        } else if (std::abs(w.wrench[k]) > (k < 3 ? lim.force_N : lim.moment_Nm)) {
          faults |= kFaultSensorOutOfRange;
        }
      }
    }
  }
  // The IMU when it reports (the controller takes the base's rate from its gyro; one that
  // stops reporting is its fault, SitToStandController::estimate).
  const hal::ImuSample& imu = s.imu;
  if (imu.valid) {
    if (imu.fault_word != hal::kDeviceOk) faults |= kFaultDevice;
    for (int k = 0; k < 3; ++k) {
      const double w = imu.angular_velocity_rad_s[k];
      if (!std::isfinite(w)) {
        faults |= kFaultSensorNonFinite;
      } else if (std::abs(w) > lim.gyro_rad_s) {
        faults |= kFaultSensorOutOfRange;
      }
    }
  }
  return faults;
}

}  // namespace pact::firmware
