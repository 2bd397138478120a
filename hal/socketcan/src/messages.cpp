#include "pact/socketcan/messages.hpp"

#include <cmath>
#include <limits>

namespace pact::socketcan {

namespace {

template <typename Int>
bool to_raw(double value, double scale, Int& raw) {
  const double r = std::round(value / scale);
  if (!std::isfinite(r) || r < static_cast<double>(std::numeric_limits<Int>::min()) ||
      r > static_cast<double>(std::numeric_limits<Int>::max())) {
    return false;
  }
  raw = static_cast<Int>(r);
  return true;
}

bool valid_nmt_command(std::uint8_t c) {
  return c == 0x01 || c == 0x02 || c == 0x80 || c == 0x81 || c == 0x82;
}
bool valid_nmt_state(std::uint8_t s) {
  return s == 0x00 || s == 0x04 || s == 0x05 || s == 0x7F;
}
bool valid_mode(std::int8_t m) {
  return m == -1 || m == 8 || m == 10;
}
double target_scale(OperationMode m) {
  switch (m) {
    case OperationMode::kCyclicSynchronousPosition:
      return kPositionScale_rad;
    case OperationMode::kDamping:
      return kDampingScale_Nms;
    case OperationMode::kCyclicSynchronousTorque:
      break;
  }
  return kTargetTorqueScale_Nm;
}

DecodeError decode_pdo(std::uint32_t function, std::uint8_t node, const CanFrame& f, Message& m) {
  const DeviceKind kind = device_kind(node);
  if (f.dlc != 8) return DecodeError::kWrongDlc;
  m.node = node;
  if (kind == DeviceKind::kJoint) {
    if (function == kCobTpdo1) {
      m.kind = MessageKind::kJointState;
      m.value[0] = get_i32(f, 0) * kPositionScale_rad;
      m.value[1] = get_i16(f, 4) * kVelocityScale_rad_s;
      m.value[2] = get_i16(f, 6) * kTorqueScale_Nm;
      return std::abs(m.value[0]) > kMaxPosition_rad ? DecodeError::kOutOfRange
                                                     : DecodeError::kNone;
    }
    if (function == kCobTpdo2) {
      m.kind = MessageKind::kJointStatus;
      m.status = get_u16(f, 0);
      m.emcy_fault_word = get_u32(f, 2);
      m.age_us = get_u16(f, 6);
      return DecodeError::kNone;
    }
    if (function == kCobRpdo1) {
      m.kind = MessageKind::kJointCommand;
      if (!valid_mode(static_cast<std::int8_t>(f.data[6])) || f.data[7] != 0) {
        return DecodeError::kOutOfRange;
      }
      m.mode = static_cast<OperationMode>(static_cast<std::int8_t>(f.data[6]));
      m.value[0] = get_i32(f, 0) * target_scale(m.mode);
      m.controlword = get_u16(f, 4);
      const double limit =
          m.mode == OperationMode::kCyclicSynchronousPosition ? kMaxPosition_rad : kMaxTorque_Nm;
      return std::abs(m.value[0]) > limit ? DecodeError::kOutOfRange : DecodeError::kNone;
    }
    return DecodeError::kUnknownCobId;
  }
  if (kind == DeviceKind::kWrench) {
    if (function == kCobTpdo1) {
      m.kind = MessageKind::kWrenchForce;
      for (int i = 0; i < 3; ++i) m.value[i] = get_i16(f, 2 * i) * kForceScale_N;
      m.value[3] = get_i16(f, 6) * kMomentScale_Nm;
      return DecodeError::kNone;  // every int16 is a plausible force or moment
    }
    if (function == kCobTpdo2) {
      m.kind = MessageKind::kWrenchTorque;
      m.value[0] = get_i16(f, 0) * kMomentScale_Nm;
      m.value[1] = get_i16(f, 2) * kMomentScale_Nm;
      m.status = get_u16(f, 4);
      m.age_us = get_u16(f, 6);
      return DecodeError::kNone;
    }
    return DecodeError::kUnknownCobId;
  }
  if (kind == DeviceKind::kImu) {
    if (function == kCobTpdo1) {
      m.kind = MessageKind::kImuOrientation;
      double n2 = 0.0;
      for (int i = 0; i < 4; ++i) {
        m.value[i] = get_i16(f, 2 * i) * kQuaternionScale;
        n2 += m.value[i] * m.value[i];
      }
      return std::abs(std::sqrt(n2) - 1.0) > kMaxQuaternionNormError ? DecodeError::kOutOfRange
                                                                     : DecodeError::kNone;
    }
    if (function == kCobTpdo2 || function == kCobTpdo3) {
      const bool rate = function == kCobTpdo2;
      m.kind = rate ? MessageKind::kImuRate : MessageKind::kImuAcceleration;
      for (int i = 0; i < 3; ++i) {
        m.value[i] = get_i16(f, 2 * i) * (rate ? kRateScale_rad_s : kAccelerationScale_m_s2);
      }
      (rate ? m.status : m.age_us) = get_u16(f, 6);
      return DecodeError::kNone;
    }
    return DecodeError::kUnknownCobId;
  }
  return DecodeError::kUnknownCobId;
}

}  // namespace

DecodeError decode(const CanFrame& f, Message& m) {
  m = Message{};
  if (f.id > 0x7FF || f.dlc > 8)
    return f.dlc > 8 ? DecodeError::kWrongDlc : DecodeError::kUnknownCobId;
  if (f.id == kCobNmt) {
    if (f.dlc != 2) return DecodeError::kWrongDlc;
    m.kind = MessageKind::kNmt;
    m.node = f.data[1];
    if (!valid_nmt_command(f.data[0]) || m.node > 127) return DecodeError::kOutOfRange;
    m.nmt_command = static_cast<NmtCommand>(f.data[0]);
    return DecodeError::kNone;
  }
  if (f.id == kCobSync) {
    if (f.dlc > 1) return DecodeError::kWrongDlc;
    m.kind = MessageKind::kSync;
    m.sync_counter = f.dlc == 1 ? f.data[0] : 0;
    return f.dlc == 1 && (m.sync_counter < 1 || m.sync_counter > 240) ? DecodeError::kOutOfRange
                                                                      : DecodeError::kNone;
  }
  const std::uint32_t function = f.id & 0x780;
  const auto node = static_cast<std::uint8_t>(f.id & 0x7F);
  if (node == 0) return DecodeError::kUnknownCobId;
  m.node = node;
  switch (function) {
    case kCobEmcy:
      if (f.dlc != 8) return DecodeError::kWrongDlc;
      m.kind = MessageKind::kEmcy;
      m.emcy_code = get_u16(f, 0);
      m.emcy_register = f.data[2];
      m.emcy_fault_word = get_u32(f, 3);
      return DecodeError::kNone;
    case kCobHeartbeat:
      if (f.dlc != 1) return DecodeError::kWrongDlc;
      m.kind = MessageKind::kHeartbeat;
      if (!valid_nmt_state(f.data[0])) return DecodeError::kOutOfRange;
      m.nmt_state = static_cast<NmtState>(f.data[0]);
      return DecodeError::kNone;
    case kCobSdoRx:
    case kCobSdoTx:
      if (f.dlc != 8) return DecodeError::kWrongDlc;
      m.kind = function == kCobSdoRx ? MessageKind::kSdoRequest : MessageKind::kSdoResponse;
      m.sdo = {f.data[0], get_u16(f, 1), f.data[3], get_u32(f, 4)};
      return DecodeError::kNone;
    case kCobTpdo1:
    case kCobTpdo2:
    case kCobTpdo3:
    case kCobRpdo1:
      return decode_pdo(function, node, f, m);
    default:
      return DecodeError::kUnknownCobId;
  }
}

bool encode(const Message& m, CanFrame& f) {
  f = CanFrame{};
  const bool node_ok = m.node >= 1 && m.node <= 127;
  switch (m.kind) {
    case MessageKind::kNmt:
      if (m.node > 127) return false;
      f.id = kCobNmt;
      f.dlc = 2;
      f.data[0] = static_cast<std::uint8_t>(m.nmt_command);
      f.data[1] = m.node;
      return true;
    case MessageKind::kSync:
      f.id = kCobSync;
      f.dlc = m.sync_counter ? 1 : 0;
      f.data[0] = m.sync_counter;
      return m.sync_counter <= 240;
    case MessageKind::kEmcy:
      f.id = kCobEmcy + m.node;
      f.dlc = 8;
      put_u16(f, 0, m.emcy_code);
      f.data[2] = m.emcy_register;
      put_u32(f, 3, m.emcy_fault_word);
      return node_ok;
    case MessageKind::kHeartbeat:
      f.id = kCobHeartbeat + m.node;
      f.dlc = 1;
      f.data[0] = static_cast<std::uint8_t>(m.nmt_state);
      return node_ok;
    case MessageKind::kSdoRequest:
    case MessageKind::kSdoResponse:
      f.id = (m.kind == MessageKind::kSdoRequest ? kCobSdoRx : kCobSdoTx) + m.node;
      f.dlc = 8;
      f.data[0] = m.sdo.command;
      put_u16(f, 1, m.sdo.index);
      f.data[3] = m.sdo.subindex;
      put_u32(f, 4, m.sdo.value);
      return node_ok;
    default:
      break;
  }
  // Cyclic data: the node's kind must have this PDO.
  const DeviceKind kind = device_kind(m.node);
  f.dlc = 8;
  std::int32_t a = 0;
  std::int16_t s[4] = {0, 0, 0, 0};
  switch (m.kind) {
    case MessageKind::kJointState: {
      f.id = kCobTpdo1 + m.node;
      std::int16_t v = 0, t = 0;
      if (kind != DeviceKind::kJoint || std::abs(m.value[0]) > kMaxPosition_rad ||
          !to_raw(m.value[0], kPositionScale_rad, a) ||
          !to_raw(m.value[1], kVelocityScale_rad_s, v) || !to_raw(m.value[2], kTorqueScale_Nm, t)) {
        return false;
      }
      put_i32(f, 0, a);
      put_i16(f, 4, v);
      put_i16(f, 6, t);
      return true;
    }
    case MessageKind::kJointStatus:
      f.id = kCobTpdo2 + m.node;
      put_u16(f, 0, m.status);
      put_u32(f, 2, m.emcy_fault_word);
      put_u16(f, 6, m.age_us);
      return kind == DeviceKind::kJoint;
    case MessageKind::kJointCommand: {
      f.id = kCobRpdo1 + m.node;
      const double limit =
          m.mode == OperationMode::kCyclicSynchronousPosition ? kMaxPosition_rad : kMaxTorque_Nm;
      if (kind != DeviceKind::kJoint || !valid_mode(static_cast<std::int8_t>(m.mode)) ||
          std::abs(m.value[0]) > limit || !to_raw(m.value[0], target_scale(m.mode), a)) {
        return false;
      }
      put_i32(f, 0, a);
      put_u16(f, 4, m.controlword);
      f.data[6] = static_cast<std::uint8_t>(static_cast<std::int8_t>(m.mode));
      return true;
    }
    case MessageKind::kWrenchForce:
      f.id = kCobTpdo1 + m.node;
      for (int i = 0; i < 4; ++i) {
        if (!to_raw(m.value[i], i < 3 ? kForceScale_N : kMomentScale_Nm, s[i])) return false;
        put_i16(f, 2 * i, s[i]);
      }
      return kind == DeviceKind::kWrench;
    case MessageKind::kWrenchTorque:
      f.id = kCobTpdo2 + m.node;
      for (int i = 0; i < 2; ++i) {
        if (!to_raw(m.value[i], kMomentScale_Nm, s[i])) return false;
        put_i16(f, 2 * i, s[i]);
      }
      put_u16(f, 4, m.status);
      put_u16(f, 6, m.age_us);
      return kind == DeviceKind::kWrench;
    case MessageKind::kImuOrientation:
      f.id = kCobTpdo1 + m.node;
      for (int i = 0; i < 4; ++i) {
        if (!to_raw(m.value[i], kQuaternionScale, s[i])) return false;
        put_i16(f, 2 * i, s[i]);
      }
      return kind == DeviceKind::kImu;
    case MessageKind::kImuRate:
    case MessageKind::kImuAcceleration: {
      const bool rate = m.kind == MessageKind::kImuRate;
      f.id = (rate ? kCobTpdo2 : kCobTpdo3) + m.node;
      for (int i = 0; i < 3; ++i) {
        if (!to_raw(m.value[i], rate ? kRateScale_rad_s : kAccelerationScale_m_s2, s[i])) {
          return false;
        }
        put_i16(f, 2 * i, s[i]);
      }
      put_u16(f, 6, rate ? m.status : m.age_us);
      return kind == DeviceKind::kImu;
    }
    default:
      return false;
  }
}

const char* to_string(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "ok";
    case DecodeError::kUnknownCobId:
      return "unknown COB-ID";
    case DecodeError::kWrongDlc:
      return "wrong DLC";
    case DecodeError::kOutOfRange:
      return "value out of range";
  }
  return "?";
}

const char* to_string(MessageKind k) {
  switch (k) {
    case MessageKind::kNmt:
      return "NMT";
    case MessageKind::kSync:
      return "SYNC";
    case MessageKind::kEmcy:
      return "EMCY";
    case MessageKind::kHeartbeat:
      return "heartbeat";
    case MessageKind::kSdoRequest:
      return "SDO request";
    case MessageKind::kSdoResponse:
      return "SDO response";
    case MessageKind::kJointState:
      return "joint state";
    case MessageKind::kJointStatus:
      return "joint status";
    case MessageKind::kJointCommand:
      return "joint command";
    case MessageKind::kWrenchForce:
      return "wrench force";
    case MessageKind::kWrenchTorque:
      return "wrench torque";
    case MessageKind::kImuOrientation:
      return "IMU orientation";
    case MessageKind::kImuRate:
      return "IMU rate";
    case MessageKind::kImuAcceleration:
      return "IMU acceleration";
  }
  return "?";
}

}  // namespace pact::socketcan
