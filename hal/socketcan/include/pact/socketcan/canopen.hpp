// The CANopen subset pact speaks (docs/can-protocol.md): CiA 301 function codes, NMT commands
// and states, and the CiA 402 drive state machine's controlword and statusword.
#pragma once

#include <cstdint>

namespace pact::socketcan {

// COB-ID = function code + node id (predefined connection set).
enum FunctionCode : std::uint32_t {
  kCobNmt = 0x000,
  kCobSync = 0x080,
  kCobEmcy = 0x080,  // + node (1..127)
  kCobTpdo1 = 0x180,
  kCobRpdo1 = 0x200,
  kCobTpdo2 = 0x280,
  kCobTpdo3 = 0x380,
  kCobSdoTx = 0x580,  // server (node) to client (master)
  kCobSdoRx = 0x600,  // client to server
  kCobHeartbeat = 0x700,
};

// Node ids by device kind, the same on every bus.
inline constexpr std::uint8_t kFirstJointNode = 0x01, kLastJointNode = 0x3F;
inline constexpr std::uint8_t kFirstWrenchNode = 0x40, kLastWrenchNode = 0x5F;
inline constexpr std::uint8_t kFirstImuNode = 0x60, kLastImuNode = 0x6F;
inline constexpr std::uint8_t kMasterNode = 0x7F;  // the firmware's own heartbeat

enum class DeviceKind : std::uint8_t { kNone, kJoint, kWrench, kImu, kMaster };
inline DeviceKind device_kind(std::uint8_t node) {
  if (node >= kFirstJointNode && node <= kLastJointNode) return DeviceKind::kJoint;
  if (node >= kFirstWrenchNode && node <= kLastWrenchNode) return DeviceKind::kWrench;
  if (node >= kFirstImuNode && node <= kLastImuNode) return DeviceKind::kImu;
  if (node == kMasterNode) return DeviceKind::kMaster;
  return DeviceKind::kNone;
}

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

enum class NmtState : std::uint8_t {
  kBootUp = 0x00,
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

// CiA 402 controlword commands (bits: 0 switch on, 1 enable voltage, 2 quick stop (low
// active), 3 enable operation, 7 fault reset on its rising edge).
enum Controlword : std::uint16_t {
  kCwDisableVoltage = 0x0000,
  kCwQuickStop = 0x0002,
  kCwShutdown = 0x0006,
  kCwSwitchOn = 0x0007,
  kCwEnableOperation = 0x000F,
  kCwFaultReset = 0x0080,
};

// CiA 402 drive states, as decoded from the statusword.
enum class DriveState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};

inline DriveState decode_statusword(std::uint16_t sw) {
  if ((sw & 0x4F) == 0x00) return DriveState::kNotReadyToSwitchOn;
  if ((sw & 0x4F) == 0x40) return DriveState::kSwitchOnDisabled;
  if ((sw & 0x6F) == 0x21) return DriveState::kReadyToSwitchOn;
  if ((sw & 0x6F) == 0x23) return DriveState::kSwitchedOn;
  if ((sw & 0x6F) == 0x27) return DriveState::kOperationEnabled;
  if ((sw & 0x6F) == 0x07) return DriveState::kQuickStopActive;
  if ((sw & 0x4F) == 0x0F) return DriveState::kFaultReactionActive;
  if ((sw & 0x4F) == 0x08) return DriveState::kFault;
  return DriveState::kNotReadyToSwitchOn;
}

inline std::uint16_t encode_statusword(DriveState s) {
  switch (s) {
    case DriveState::kNotReadyToSwitchOn:
      return 0x0000;
    case DriveState::kSwitchOnDisabled:
      return 0x0040;
    case DriveState::kReadyToSwitchOn:
      return 0x0021;
    case DriveState::kSwitchedOn:
      return 0x0023;
    case DriveState::kOperationEnabled:
      return 0x0027;
    case DriveState::kQuickStopActive:
      return 0x0007;
    case DriveState::kFaultReactionActive:
      return 0x000F;
    case DriveState::kFault:
      return 0x0008;
  }
  return 0x0000;
}

// CiA 402 modes of operation (0x6060), plus pact's manufacturer-specific damping mode.
enum class OperationMode : std::int8_t {
  kDamping = -1,                   // manufacturer-specific: tau = -setpoint * velocity
  kCyclicSynchronousPosition = 8,  // the partner
  kCyclicSynchronousTorque = 10,   // the robot
};

// Object dictionary entries the protocol uses (SDO).
enum ObjectIndex : std::uint16_t {
  kObjDeviceType = 0x1000,
  kObjHeartbeatTime = 0x1017,      // producer heartbeat, ms (u16)
  kObjIdentity = 0x1018,           // sub 3: revision = pact protocol version
  kObjPositionKp = 0x2001,         // float32, N m/rad (position mode)
  kObjPositionKd = 0x2002,         // float32, N m s/rad
  kObjTorqueLimit = 0x2003,        // float32, N m
  kObjCalibrationOffset = 0x2004,  // int32, urad, added to the encoder
  kObjRpdoWatchdog = 0x2005,       // u8, SYNCs without an RPDO before quick stop
  kObjPdoLayout = 0x2100,          // u32, kPdoLayoutSignature: the PDO mapping check
  kObjControlword = 0x6040,
  kObjStatusword = 0x6041,
  kObjModeOfOperation = 0x6060,
  kObjPositionLimit = 0x607D,  // sub 1 min, sub 2 max: int32, urad (CiA 402 software limits)
};

inline constexpr std::uint32_t kProtocolVersion = 1;
inline constexpr std::uint32_t kPdoLayoutSignature = 0x50410001;  // "PA" layout 1

}  // namespace pact::socketcan
