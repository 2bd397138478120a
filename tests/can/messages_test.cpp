// Every pact CAN message survives encode then decode (to the wire's resolution), and malformed
// frames (wrong DLC, unknown COB-ID, values out of range) are refused with the reason.
#include "pact/socketcan/messages.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace pact::socketcan {
namespace {

Message make(MessageKind k, std::uint8_t node) {
  Message m;
  m.kind = k;
  m.node = node;
  return m;
}

std::vector<Message> one_of_each() {
  std::vector<Message> v;
  Message m = make(MessageKind::kNmt, 0);
  m.nmt_command = NmtCommand::kStart;
  v.push_back(m);
  m = make(MessageKind::kNmt, 12);
  m.nmt_command = NmtCommand::kResetNode;
  v.push_back(m);
  m = make(MessageKind::kSync, 0);
  m.sync_counter = 17;
  v.push_back(m);
  v.push_back(make(MessageKind::kSync, 0));  // no counter
  m = make(MessageKind::kEmcy, 5);
  m.emcy_code = 0x4310;  // temperature
  m.emcy_register = 0x09;
  m.emcy_fault_word = 1u << 2;
  v.push_back(m);
  m = make(MessageKind::kHeartbeat, 0x7F);
  m.nmt_state = NmtState::kOperational;
  v.push_back(m);
  m = make(MessageKind::kSdoRequest, 3);
  m.sdo = {0x23, kObjTorqueLimit, 0, 0x42480000};
  v.push_back(m);
  m = make(MessageKind::kSdoResponse, 3);
  m.sdo = {0x43, kObjPdoLayout, 0, kPdoLayoutSignature};
  v.push_back(m);
  m = make(MessageKind::kJointState, 7);
  m.value[0] = -1.234567;
  m.value[1] = 3.25;
  m.value[2] = -41.37;
  v.push_back(m);
  m = make(MessageKind::kJointStatus, 7);
  m.status = encode_statusword(DriveState::kOperationEnabled);
  m.emcy_fault_word = 0;
  m.age_us = 120;
  v.push_back(m);
  for (OperationMode mode : {OperationMode::kCyclicSynchronousTorque,
                             OperationMode::kCyclicSynchronousPosition, OperationMode::kDamping}) {
    m = make(MessageKind::kJointCommand, 63);
    m.mode = mode;
    m.value[0] = mode == OperationMode::kDamping ? 2.5 : -12.345;
    m.controlword = kCwEnableOperation;
    v.push_back(m);
  }
  m = make(MessageKind::kWrenchForce, 0x40);
  m.value[0] = 10.05;
  m.value[1] = -320.0;
  m.value[2] = 1500.0;
  m.value[3] = -4.5;
  v.push_back(m);
  m = make(MessageKind::kWrenchTorque, 0x5F);
  m.value[0] = 12.0;
  m.value[1] = -0.25;
  m.status = 1;
  m.age_us = 80;
  v.push_back(m);
  m = make(MessageKind::kImuOrientation, 0x60);
  m.value[0] = 0.9238795;
  m.value[3] = 0.3826834;
  v.push_back(m);
  m = make(MessageKind::kImuRate, 0x61);
  m.value[0] = 0.5;
  m.value[1] = -1.25;
  m.value[2] = 30.0;
  m.status = 3;
  v.push_back(m);
  m = make(MessageKind::kImuAcceleration, 0x6F);
  m.value[2] = 9.81;
  m.age_us = 250;
  v.push_back(m);
  return v;
}

double resolution(MessageKind k, int i, OperationMode mode) {
  switch (k) {
    case MessageKind::kJointState:
      return i == 0 ? kPositionScale_rad : i == 1 ? kVelocityScale_rad_s : kTorqueScale_Nm;
    case MessageKind::kJointCommand:
      return mode == OperationMode::kCyclicSynchronousPosition ? kPositionScale_rad
             : mode == OperationMode::kDamping                 ? kDampingScale_Nms
                                                               : kTargetTorqueScale_Nm;
    case MessageKind::kWrenchForce:
      return i < 3 ? kForceScale_N : kMomentScale_Nm;
    case MessageKind::kWrenchTorque:
      return kMomentScale_Nm;
    case MessageKind::kImuOrientation:
      return kQuaternionScale;
    case MessageKind::kImuRate:
      return kRateScale_rad_s;
    case MessageKind::kImuAcceleration:
      return kAccelerationScale_m_s2;
    default:
      return 0.0;
  }
}

TEST(CanMessages, EveryKindRoundTrips) {
  for (const Message& m : one_of_each()) {
    CanFrame f;
    ASSERT_TRUE(encode(m, f)) << to_string(m.kind);
    Message d;
    ASSERT_EQ(decode(f, d), DecodeError::kNone) << to_string(m.kind);
    EXPECT_EQ(d.kind, m.kind);
    EXPECT_EQ(d.node, m.node) << to_string(m.kind);
    EXPECT_EQ(d.nmt_command, m.nmt_command);
    EXPECT_EQ(d.sync_counter, m.sync_counter);
    EXPECT_EQ(d.emcy_code, m.emcy_code);
    EXPECT_EQ(d.emcy_register, m.emcy_register);
    EXPECT_EQ(d.emcy_fault_word, m.emcy_fault_word);
    EXPECT_EQ(d.nmt_state, m.nmt_state);
    EXPECT_EQ(d.sdo.command, m.sdo.command);
    EXPECT_EQ(d.sdo.index, m.sdo.index);
    EXPECT_EQ(d.sdo.value, m.sdo.value);
    EXPECT_EQ(d.status, m.status);
    EXPECT_EQ(d.age_us, m.age_us);
    EXPECT_EQ(d.controlword, m.controlword);
    if (m.kind == MessageKind::kJointCommand) {
      EXPECT_EQ(d.mode, m.mode);
    }
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(d.value[i], m.value[i], 0.5 * resolution(m.kind, i, m.mode) + 1e-12)
          << to_string(m.kind) << " value " << i;
    }
    CanFrame again;  // and the frame is a fixed point
    ASSERT_TRUE(encode(d, again));
    EXPECT_EQ(again.id, f.id);
    EXPECT_EQ(again.dlc, f.dlc);
    EXPECT_EQ(again.data, f.data) << to_string(m.kind);
  }
}

TEST(CanMessages, MalformedFramesAreRefusedWithTheReason) {
  Message m;
  CanFrame joint;
  Message js = make(MessageKind::kJointState, 7);
  ASSERT_TRUE(encode(js, joint));

  CanFrame short_pdo = joint;
  short_pdo.dlc = 6;
  EXPECT_EQ(decode(short_pdo, m), DecodeError::kWrongDlc);

  CanFrame nine = joint;
  nine.dlc = 9;
  EXPECT_EQ(decode(nine, m), DecodeError::kWrongDlc);

  CanFrame unknown{0x480 + 7, 8, {}};  // TPDO4: not in the protocol
  EXPECT_EQ(decode(unknown, m), DecodeError::kUnknownCobId);
  CanFrame imu_has_no_rpdo{kCobRpdo1 + 0x60, 8, {}};
  EXPECT_EQ(decode(imu_has_no_rpdo, m), DecodeError::kUnknownCobId);
  CanFrame node_zero{kCobTpdo1, 8, {}};
  EXPECT_EQ(decode(node_zero, m), DecodeError::kUnknownCobId);
  CanFrame extended{0x1ABCDE, 8, {}};
  EXPECT_EQ(decode(extended, m), DecodeError::kUnknownCobId);

  CanFrame far = joint;  // position 2000 rad
  put_i32(far, 0, 2'000'000'000);
  EXPECT_EQ(decode(far, m), DecodeError::kOutOfRange);
  CanFrame bad_state{kCobHeartbeat + 3, 1, {0x42}};
  EXPECT_EQ(decode(bad_state, m), DecodeError::kOutOfRange);
  CanFrame bad_nmt{kCobNmt, 2, {0x07, 1}};
  EXPECT_EQ(decode(bad_nmt, m), DecodeError::kOutOfRange);
  CanFrame bad_sync{kCobSync, 1, {241}};
  EXPECT_EQ(decode(bad_sync, m), DecodeError::kOutOfRange);
  CanFrame bad_mode{kCobRpdo1 + 4, 8, {0, 0, 0, 0, 0x0F, 0, 3, 0}};  // mode 3: not ours
  EXPECT_EQ(decode(bad_mode, m), DecodeError::kOutOfRange);
  CanFrame not_unit{kCobTpdo1 + 0x60, 8, {}};  // quaternion of norm 0
  EXPECT_EQ(decode(not_unit, m), DecodeError::kOutOfRange);
  CanFrame huge_torque{kCobRpdo1 + 4, 8, {}};
  put_i32(huge_torque, 0, 2'000'000);  // 2000 N m commanded
  put_u16(huge_torque, 4, kCwEnableOperation);
  huge_torque.data[6] = 10;
  EXPECT_EQ(decode(huge_torque, m), DecodeError::kOutOfRange);
}

TEST(CanMessages, EncodeRefusesWhatTheWireCannotCarry) {
  CanFrame f;
  Message m = make(MessageKind::kJointState, 7);
  m.value[1] = 40.0;  // beyond +-32.7 rad/s
  EXPECT_FALSE(encode(m, f));
  m = make(MessageKind::kJointState, 0x40);  // a wrench node has no joint state
  EXPECT_FALSE(encode(m, f));
  m = make(MessageKind::kWrenchForce, 0x41);
  m.value[2] = 2000.0;  // beyond +-1638 N
  EXPECT_FALSE(encode(m, f));
  m = make(MessageKind::kHeartbeat, 0);
  EXPECT_FALSE(encode(m, f));
}

TEST(CanMessages, StatuswordStatesRoundTrip) {
  for (DriveState s :
       {DriveState::kNotReadyToSwitchOn, DriveState::kSwitchOnDisabled,
        DriveState::kReadyToSwitchOn, DriveState::kSwitchedOn, DriveState::kOperationEnabled,
        DriveState::kQuickStopActive, DriveState::kFaultReactionActive, DriveState::kFault}) {
    EXPECT_EQ(decode_statusword(encode_statusword(s)), s);
    // Manufacturer bits (8..15) and warning (7) do not change the state.
    EXPECT_EQ(decode_statusword(static_cast<std::uint16_t>(encode_statusword(s) | 0xFF80)), s);
  }
}

}  // namespace
}  // namespace pact::socketcan
