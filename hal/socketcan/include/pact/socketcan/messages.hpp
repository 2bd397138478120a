// pact's CAN messages as typed, SI-unit values, and the pure functions between them and frames
// (docs/can-protocol.md has every layout and scale). decode() checks the COB-ID, the DLC and
// every value's range; a frame it refuses is counted by the caller and never acted on.
// encode() is its inverse: decode(encode(m)) == m up to the wire's resolution.
#pragma once

#include <cstdint>

#include "pact/socketcan/can_frame.hpp"
#include "pact/socketcan/canopen.hpp"

namespace pact::socketcan {

enum class MessageKind : std::uint8_t {
  kNmt,              // master -> node(s)
  kSync,             // master -> all
  kEmcy,             // node -> master
  kHeartbeat,        // node or master
  kSdoRequest,       // master -> node (expedited)
  kSdoResponse,      // node -> master
  kJointState,       // TPDO1 of a joint, every SYNC: position, velocity, torque
  kJointStatus,      // TPDO2 of a joint, every 10th SYNC: statusword, fault word, sample age
  kJointCommand,     // RPDO1 of a joint: setpoint, controlword, mode
  kWrenchForce,      // TPDO1 of an F/T sensor: fx fy fz tx
  kWrenchTorque,     // TPDO2 of an F/T sensor: ty tz, status, age
  kImuOrientation,   // TPDO1 of an IMU: quaternion wxyz
  kImuRate,          // TPDO2: angular velocity, status
  kImuAcceleration,  // TPDO3: proper acceleration, age
};

// Scales on the wire (value = raw * scale).
inline constexpr double kPositionScale_rad = 1e-6;     // int32: +-2147 rad
inline constexpr double kVelocityScale_rad_s = 1e-3;   // int16: +-32.7 rad/s
inline constexpr double kTorqueScale_Nm = 0.01;        // int16: +-327 N m (measured)
inline constexpr double kTargetTorqueScale_Nm = 1e-3;  // int32 (commanded)
inline constexpr double kDampingScale_Nms = 1e-3;      // int32 (commanded, damping mode)
inline constexpr double kForceScale_N = 0.05;          // int16: +-1638 N
inline constexpr double kMomentScale_Nm = 0.002;       // int16: +-65 N m
inline constexpr double kQuaternionScale = 1.0 / 16384.0;
inline constexpr double kRateScale_rad_s = 1e-3;          // int16: +-32 rad/s
inline constexpr double kAccelerationScale_m_s2 = 0.002;  // int16: +-65 m/s^2

// Plausible ranges: a value outside is a malformed frame (not a sensor fault).
inline constexpr double kMaxPosition_rad = 100.0;
inline constexpr double kMaxTorque_Nm = 1000.0;  // commanded
inline constexpr double kMaxQuaternionNormError = 0.05;

struct SdoPayload {
  std::uint8_t command = 0;  // CiA 301 command specifier byte
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint32_t value = 0;  // data bytes 4..7, little-endian
};

struct Message {
  MessageKind kind = MessageKind::kSync;
  std::uint8_t node = 0;  // the node the frame is from or for (0: NMT broadcast or SYNC)
  // kNmt
  NmtCommand nmt_command = NmtCommand::kStart;
  // kSync
  std::uint8_t sync_counter = 0;  // 0: no counter (DLC 0)
  // kEmcy
  std::uint16_t emcy_code = 0;
  std::uint8_t emcy_register = 0;
  std::uint32_t emcy_fault_word = 0;  // hal::DeviceFault bits (also in kJointStatus)
  // kHeartbeat
  NmtState nmt_state = NmtState::kBootUp;
  // kSdoRequest, kSdoResponse
  SdoPayload sdo;
  // Cyclic data: up to four values, their meaning by kind (see docs/can-protocol.md).
  double value[4] = {0.0, 0.0, 0.0, 0.0};
  std::uint16_t status = 0;  // statusword (joints), status bits (sensors)
  std::uint16_t age_us = 0;  // sample age
  std::uint16_t controlword = 0;
  OperationMode mode = OperationMode::kCyclicSynchronousTorque;
};

enum class DecodeError : std::uint8_t {
  kNone,
  kUnknownCobId,  // no pact message has this identifier (or the node's kind has no such PDO)
  kWrongDlc,
  kOutOfRange,  // a field beyond what the protocol allows
};

DecodeError decode(const CanFrame& frame, Message& out);
// False if the message cannot be put on the wire (a value beyond its field, a bad node).
bool encode(const Message& message, CanFrame& out);

const char* to_string(DecodeError e);
const char* to_string(MessageKind k);

}  // namespace pact::socketcan
