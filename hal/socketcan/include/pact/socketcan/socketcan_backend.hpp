// The HAL over CAN: joint boards, force/torque sensors and IMUs of both agents spread over
// several SocketCAN buses as a bus map says (docs/can-protocol.md). Per tick:
//   read():  drain every bus, decode each frame (malformed ones are counted and ignored),
//            update each device's latest sample; a device silent for `lost_after_ticks` reads
//            is lost (valid = false, kDeviceLost); a bus-off marks all of its nodes lost.
//   write_partner(), write_robot(): queue each joint's RPDO (mode, setpoint, controlword for
//            the CiA 402 enable sequence), then SYNC on every bus, and flush: the boards act on
//            the commands and answer at that SYNC, which the next read() takes.
// start() first configures every node by SDO (node_setup.hpp: protocol version and PDO layout
// checked, joint limits written) and refuses to start, naming the node and the object, if one
// does not answer or does not match. A drive in fault is sent a fault-reset edge only after
// an operator's reset (reset_devices()). Nothing allocates after start(); the only system
// calls are the buses' reads and writes and the clock.
#pragma once

#include <poll.h>

#include <array>
#include <cstdint>
#include <string>

#include "pact/hal/backend.hpp"
#include "pact/hal/device_fault.hpp"
#include "pact/hal/posix/monotonic_clock.hpp"
#include "pact/socketcan/bus_map.hpp"
#include "pact/socketcan/emcy_class.hpp"
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/node_setup.hpp"
#include "pact/socketcan/socketcan_bus.hpp"

namespace pact::socketcan {

struct CanBackendSettings {
  double period_s = 0.001;
  // Lockstep: the boards own time, as the simulated plant does. The clock reads tick x period,
  // and sleeping until the next tick waits (up to lockstep_timeout_s of wall time) for every
  // device that is not lost to answer the last SYNC. For a board emulator slower than real
  // time (a VM without KVM); a robot runs on the wall clock (false).
  bool lockstep = false;
  double lockstep_timeout_s = 0.5;
  int lost_after_ticks = 2;         // reads without a device's cyclic frame before it is lost
  int heartbeat_every_ticks = 100;  // the master's heartbeat
  int rcvbuf_bytes = 1 << 20;       // per socket: a tick's burst must not overflow it
  NodeSetup nodes;                  // the SDO configuration at start
};

// What the backend knows of one device between ticks (plain data).
struct DeviceStatus {
  DeviceSpec spec;
  int missed_ticks = 1000;  // reads since its cyclic frame was last heard (starts lost)
  bool heard_this_tick = false;
  std::uint16_t statusword = 0;
  std::uint32_t device_faults = 0;  // from EMCY and the joint status PDO
  NmtState nmt = NmtState::kBootUp;
  std::uint16_t age_us = 0;
  double value[10] = {};  // joint: q, dq, tau; wrench: 6; IMU: quat 4, rate 3, accel 3
  std::uint16_t last_controlword = 0;
  bool fault_reset_requested = false;  // the operator's reset: send the fault-reset edge
  std::uint32_t faults_seen = 0;       // every fault word this device had since start
};

// The lockstep clock of a SocketCanBackend (see CanBackendSettings::lockstep).
class BoardsClock final : public hal::Clock {
 public:
  using AllAnswered = bool (*)(void* context) noexcept;
  // Blocks until a frame may have arrived, at most timeout_ms.
  using WaitForFrames = void (*)(void* context, int timeout_ms) noexcept;
  BoardsClock(void* context, AllAnswered all_answered, WaitForFrames wait, double timeout_s)
      : context_(context),
        all_answered_(all_answered),
        wait_(wait),
        timeout_ns_(static_cast<std::int64_t>(timeout_s * 1e9)) {}
  std::int64_t now_ns() const noexcept override { return now_ns_; }
  hal::Status sleep_until_ns(std::int64_t t_ns) noexcept override {
    // Waiting in poll() rather than spinning leaves the CPU to the boards' emulator.
    const std::int64_t give_up = wall_.now_ns() + timeout_ns_;
    while (!all_answered_(context_) && wall_.now_ns() < give_up) wait_(context_, 1);
    if (t_ns > now_ns_) now_ns_ = t_ns;
    return hal::Status::kOk;
  }

 private:
  void* context_;
  AllAnswered all_answered_;
  WaitForFrames wait_;
  std::int64_t timeout_ns_;
  std::int64_t now_ns_ = 0;
  hal::posix::MonotonicClock wall_;
};

template <int kPartnerJoints, int kRobotJoints>
class SocketCanBackend final : public hal::Backend<kPartnerJoints, kRobotJoints> {
 public:
  using Base = hal::Backend<kPartnerJoints, kRobotJoints>;

  SocketCanBackend(const BusMap& map, const CanBackendSettings& settings)
      : map_(map),
        settings_(settings),
        boards_clock_(this, &SocketCanBackend::all_answered, &SocketCanBackend::wait_for_frames,
                      settings.lockstep_timeout_s) {
    for (auto& bus_nodes : device_of_) bus_nodes.fill(-1);
    for (int i = 0; i < map_.device_count; ++i) {
      devices_[i].spec = map_.devices[i];
      device_of_[map_.devices[i].bus][map_.devices[i].node] = i;
    }
  }

  // Opens every bus and starts the nodes (NMT start). Allocates; not in the tick.
  hal::Status start() noexcept override {
    for (int b = 0; b < map_.bus_count; ++b) {
      if (!buses_[b].open(map_.buses[b].interface, last_error_, settings_.rcvbuf_bytes)) {
        return hal::Status::kOsError;
      }
    }
    // In pre-operational, before any PDO: check what each node speaks, write its limits.
    if (!setup_nodes(buses_.data(), map_, settings_.nodes, last_error_)) {
      for (int b = 0; b < map_.bus_count; ++b) buses_[b].close();
      return hal::Status::kDeviceFault;
    }
    Message nmt;
    nmt.kind = MessageKind::kNmt;
    nmt.nmt_command = NmtCommand::kStart;
    nmt.node = 0;
    broadcast(nmt);
    // One SYNC, and wait for every device's answer, so that the first tick reads a whole
    // frame. Devices that do not answer start lost (the firmware refuses to enable).
    for (auto& d : devices_) d.missed_ticks = 0;
    Message sync;
    sync.kind = MessageKind::kSync;
    sync_counter_ = 1;
    sync.sync_counter = sync_counter_;
    broadcast(sync);
    awaiting_answers_ = true;
    const std::int64_t give_up = clock_.now_ns() + 1'000'000'000;
    while (!all_answered(this) && clock_.now_ns() < give_up) {
      clock_.sleep_until_ns(clock_.now_ns() + 100'000);
    }
    for (auto& d : devices_) d.missed_ticks = settings_.lost_after_ticks;
    typename Base::Sensors scratch;
    read(scratch);
    return hal::Status::kOk;
  }

  void stop() noexcept override {
    // Every drive to disabled voltage (no torque), then the nodes to pre-operational.
    for (int i = 0; i < map_.device_count; ++i) {
      if (devices_[i].spec.kind != DeviceKind::kJoint) continue;
      Message m;
      m.kind = MessageKind::kJointCommand;
      m.node = devices_[i].spec.node;
      m.controlword = kCwDisableVoltage;
      m.mode = OperationMode::kCyclicSynchronousTorque;
      send(devices_[i].spec.bus, m);
    }
    Message nmt;
    nmt.kind = MessageKind::kNmt;
    nmt.nmt_command = NmtCommand::kEnterPreOperational;
    broadcast(nmt);
    for (int b = 0; b < map_.bus_count; ++b) buses_[b].close();
  }

  hal::Status read(typename Base::Sensors& s) noexcept override {
    ++tick_;
    // Only a read that follows a SYNC can find a device silent.
    const bool expecting = awaiting_answers_;
    awaiting_answers_ = false;
    for (int i = 0; i < map_.device_count; ++i) devices_[i].heard_this_tick = false;
    for (int b = 0; b < map_.bus_count; ++b) {
      SocketCanBus& bus = buses_[b];
      bus.receive();
      CanFrame f;
      Message m;
      while (bus.pop(f)) {
        if (decode(f, m) != DecodeError::kNone) {
          ++bus.counters().malformed;
          continue;
        }
        apply(b, m);
      }
      // Until the kernel restarts the bus (restart-ms; CAN_ERR_RESTARTED), its nodes are lost.
      bus_off_[b] = bus.health() == BusHealth::kBusOff;
    }
    s.time_s = static_cast<double>(clock().now_ns()) * 1e-9;
    for (int i = 0; i < map_.device_count; ++i) {
      DeviceStatus& d = devices_[i];
      d.missed_ticks = d.heard_this_tick ? 0 : d.missed_ticks + (expecting ? 1 : 0);
      d.faults_seen |= fault_word(d);
      fill(d, s);
    }
    return hal::Status::kOk;
  }

  hal::Status write_partner(const typename Base::PartnerCommands& c) noexcept override {
    queue_joints(AgentId::kPartner, c.joints.data(), kPartnerJoints);
    return hal::Status::kOk;
  }

  hal::Status write_robot(const typename Base::RobotCommands& c) noexcept override {
    queue_joints(AgentId::kRobot, c.joints.data(), kRobotJoints);
    const std::int64_t now = clock().now_ns();
    const std::int64_t deadline = now + static_cast<std::int64_t>(settings_.period_s * 1e9);
    sync_counter_ = static_cast<std::uint8_t>(sync_counter_ % 240 + 1);
    Message sync;
    sync.kind = MessageKind::kSync;
    sync.sync_counter = sync_counter_;
    const bool heartbeat = settings_.heartbeat_every_ticks > 0 &&
                           tick_ % static_cast<std::uint64_t>(settings_.heartbeat_every_ticks) == 0;
    for (int b = 0; b < map_.bus_count; ++b) {
      CanFrame f;
      encode(sync, f);
      buses_[b].queue(f, deadline);
      if (heartbeat) {
        Message hb;
        hb.kind = MessageKind::kHeartbeat;
        hb.node = kMasterNode;
        hb.nmt_state = NmtState::kOperational;
        encode(hb, f);
        buses_[b].queue(f, deadline);
      }
      buses_[b].flush(now);
    }
    awaiting_answers_ = true;
    return hal::Status::kOk;
  }

  // The operator's reset: every drive in fault gets the fault-reset edge from the next command
  // on, even while the firmware commands the safe state. Its fault word clears when the drive
  // says so (EMCY 0x0000, statusword out of fault).
  void reset_devices() noexcept override {
    for (int i = 0; i < map_.device_count; ++i) devices_[i].fault_reset_requested = true;
  }

  hal::Clock& clock() noexcept override {
    if (settings_.lockstep) return boards_clock_;
    return clock_;
  }

  // After a bus-off the kernel restarts the bus (restart-ms) and its nodes come back as they
  // answer; the firmware stays in the safe state it latched until an operator's reset.
  const std::string& last_error() const noexcept { return last_error_; }
  const BusMap& map() const noexcept { return map_; }
  const SocketCanBus& bus(int b) const noexcept { return buses_[b]; }
  const DeviceStatus& device(int i) const noexcept { return devices_[i]; }
  std::uint64_t ticks() const noexcept { return tick_; }

 private:
  // Lockstep: has every device not yet lost sent its cyclic frame for the last SYNC? Drains the
  // sockets into the rings (read() decodes them later) and looks for each device's TPDO1.
  static bool all_answered(void* self) noexcept {
    auto& b = *static_cast<SocketCanBackend*>(self);
    if (!b.awaiting_answers_) return true;  // no SYNC since the last read: nothing to wait for
    for (int i = 0; i < b.map_.bus_count; ++i) b.buses_[i].receive();
    for (int i = 0; i < b.map_.device_count; ++i) {
      const DeviceStatus& d = b.devices_[i];
      if (d.missed_ticks >= b.settings_.lost_after_ticks || b.bus_off_[d.spec.bus]) continue;
      const SocketCanBus& bus = b.buses_[d.spec.bus];
      bool found = false;
      for (int k = 0; k < bus.rx_count() && !found; ++k) {
        found = bus.rx_at(k).id == kCobTpdo1 + d.spec.node;
      }
      if (!found) return false;
    }
    return true;
  }

  // Lockstep only: poll() on every bus's socket (all_answered has drained them).
  static void wait_for_frames(void* self, int timeout_ms) noexcept {
    auto& b = *static_cast<SocketCanBackend*>(self);
    std::array<pollfd, kMaxBuses> fds{};
    for (int i = 0; i < b.map_.bus_count; ++i) fds[i] = {b.buses_[i].fd(), POLLIN, 0};
    ::poll(fds.data(), static_cast<nfds_t>(b.map_.bus_count), timeout_ms);
  }

  void apply(int bus, const Message& m) noexcept {
    if (m.kind == MessageKind::kSync || m.kind == MessageKind::kNmt ||
        m.kind == MessageKind::kJointCommand || m.kind == MessageKind::kSdoRequest) {
      return;  // the master's own traffic (or another master's): nothing to learn
    }
    const int i = device_of_[bus][m.node];
    if (i < 0) {
      if (m.kind != MessageKind::kHeartbeat) ++buses_[bus].counters().malformed;  // not ours
      return;
    }
    DeviceStatus& d = devices_[i];
    switch (m.kind) {
      case MessageKind::kHeartbeat:
        d.nmt = m.nmt_state;
        if (m.nmt_state == NmtState::kBootUp) d.device_faults = 0;  // a rebooted node
        return;
      case MessageKind::kEmcy:
        d.device_faults = emcy_fault_bits(m.emcy_code, m.emcy_fault_word);
        return;
      case MessageKind::kJointState:
      case MessageKind::kWrenchForce:
      case MessageKind::kImuOrientation:
        d.heard_this_tick = true;
        break;
      default:
        break;
    }
    switch (m.kind) {
      case MessageKind::kJointState:
        for (int k = 0; k < 3; ++k) d.value[k] = m.value[k];
        break;
      case MessageKind::kJointStatus:
        d.statusword = m.status;
        if (decode_statusword(m.status) != DriveState::kFault) d.fault_reset_requested = false;
        d.age_us = m.age_us;
        if (m.emcy_fault_word != 0) d.device_faults |= m.emcy_fault_word;
        break;
      case MessageKind::kWrenchForce:
        for (int k = 0; k < 4; ++k) d.value[k] = m.value[k];
        break;
      case MessageKind::kWrenchTorque:
        d.value[4] = m.value[0];
        d.value[5] = m.value[1];
        d.age_us = m.age_us;
        break;
      case MessageKind::kImuOrientation:
        for (int k = 0; k < 4; ++k) d.value[k] = m.value[k];
        break;
      case MessageKind::kImuRate:
        for (int k = 0; k < 3; ++k) d.value[4 + k] = m.value[k];
        break;
      case MessageKind::kImuAcceleration:
        for (int k = 0; k < 3; ++k) d.value[7 + k] = m.value[k];
        d.age_us = m.age_us;
        break;
      default:
        break;
    }
  }

  std::uint32_t fault_word(const DeviceStatus& d) const noexcept {
    std::uint32_t w = d.device_faults;
    if (d.missed_ticks >= settings_.lost_after_ticks) w |= hal::kDeviceLost;
    if (bus_off_[d.spec.bus]) w |= hal::kDeviceLost | hal::kDeviceCommunication;
    if (d.spec.kind == DeviceKind::kJoint &&
        decode_statusword(d.statusword) == DriveState::kFault) {
      w |= d.device_faults ? 0u : hal::kDeviceGeneric;
    }
    return w;
  }

  template <int kJoints>
  void fill_agent(const DeviceStatus& d, hal::AgentSensors<kJoints>& a) const noexcept {
    const std::uint32_t w = fault_word(d);
    const bool valid = (w & hal::kDeviceLost) == 0;
    const auto age = static_cast<std::uint32_t>(
        d.age_us + d.missed_ticks * static_cast<int>(settings_.period_s * 1e6));
    switch (d.spec.kind) {
      case DeviceKind::kJoint:
        if (d.spec.index < 0 || d.spec.index >= kJoints) return;
        a.joints[d.spec.index] = {d.value[0], d.value[1], d.value[2], age, valid, w};
        return;
      case DeviceKind::kWrench: {
        hal::WrenchSample& ws = a.wrenches[d.spec.index];
        for (int k = 0; k < 6; ++k) ws.wrench[k] = d.value[k];
        ws.age_us = age;
        ws.valid = valid;
        ws.fault_word = w;
        return;
      }
      case DeviceKind::kImu:
        for (int k = 0; k < 4; ++k) a.imu.orientation_wxyz[k] = d.value[k];
        for (int k = 0; k < 3; ++k) a.imu.angular_velocity_rad_s[k] = d.value[4 + k];
        for (int k = 0; k < 3; ++k) a.imu.linear_acceleration_m_s2[k] = d.value[7 + k];
        a.imu.age_us = age;
        a.imu.valid = valid;
        a.imu.fault_word = w;
        return;
      default:
        return;
    }
  }

  void fill(const DeviceStatus& d, typename Base::Sensors& s) const noexcept {
    if (d.spec.agent == AgentId::kRobot) {
      fill_agent(d, s.robot);
    } else {
      fill_agent(d, s.partner);
    }
  }

  // The CiA 402 controlword that moves the drive toward what the command needs.
  static std::uint16_t controlword_for(DeviceStatus& d, bool active) noexcept {
    const DriveState st = decode_statusword(d.statusword);
    std::uint16_t cw = kCwEnableOperation;
    if (!active) {
      cw = kCwShutdown;  // idle: ready to switch on, no torque
    } else if (st == DriveState::kFault) {
      // A rising edge of bit 7: 0 first if the last word had it set.
      cw = (d.last_controlword & kCwFaultReset) ? kCwDisableVoltage : kCwFaultReset;
    } else if (st == DriveState::kSwitchOnDisabled || st == DriveState::kNotReadyToSwitchOn ||
               st == DriveState::kQuickStopActive) {
      cw = st == DriveState::kQuickStopActive ? kCwDisableVoltage : kCwShutdown;
    } else if (st == DriveState::kReadyToSwitchOn) {
      cw = kCwSwitchOn;
    }
    d.last_controlword = cw;
    return cw;
  }

  void queue_joints(AgentId agent, const hal::JointCommand* c, int n) noexcept {
    const std::int64_t deadline =
        clock().now_ns() + static_cast<std::int64_t>(settings_.period_s * 1e9);
    for (int i = 0; i < map_.device_count; ++i) {
      DeviceStatus& d = devices_[i];
      if (d.spec.kind != DeviceKind::kJoint || d.spec.agent != agent || d.spec.index >= n) continue;
      const hal::JointCommand& j = c[d.spec.index];
      Message m;
      m.kind = MessageKind::kJointCommand;
      m.node = d.spec.node;
      switch (j.mode) {
        case hal::JointMode::kTorque:
          m.mode = OperationMode::kCyclicSynchronousTorque;
          m.value[0] = j.setpoint;
          break;
        case hal::JointMode::kPosition:
          m.mode = OperationMode::kCyclicSynchronousPosition;
          m.value[0] = j.setpoint;
          break;
        case hal::JointMode::kDamping:
          m.mode = OperationMode::kDamping;
          m.value[0] = j.damping_Nm_s_rad;
          break;
        case hal::JointMode::kIdle:
          m.mode = OperationMode::kCyclicSynchronousTorque;
          break;
      }
      // Damping keeps a healthy drive enabled (the safe state); a faulted one stays in fault.
      // After the operator's reset a faulted drive is walked out of fault even while damped.
      const bool safe = j.mode == hal::JointMode::kDamping;
      const bool in_fault = decode_statusword(d.statusword) == DriveState::kFault;
      const bool active =
          j.mode != hal::JointMode::kIdle && (!(safe && in_fault) || d.fault_reset_requested);
      m.controlword = controlword_for(d, active);
      CanFrame f;
      if (encode(m, f)) buses_[d.spec.bus].queue(f, deadline);
    }
  }

  void send(int bus, const Message& m) noexcept {
    CanFrame f;
    if (encode(m, f)) buses_[bus].send(f);
  }
  void broadcast(const Message& m) noexcept {
    for (int b = 0; b < map_.bus_count; ++b) send(b, m);
  }

  BusMap map_;
  CanBackendSettings settings_;
  std::array<SocketCanBus, kMaxBuses> buses_;
  std::array<bool, kMaxBuses> bus_off_{};
  std::array<std::array<int, 128>, kMaxBuses> device_of_{};
  std::array<DeviceStatus, kMaxDevices> devices_{};
  hal::posix::MonotonicClock clock_;
  BoardsClock boards_clock_;
  std::uint64_t tick_ = 0;
  std::uint8_t sync_counter_ = 0;
  bool awaiting_answers_ = false;  // a SYNC went out and read() has not taken its answers yet
  std::string last_error_;
};

}  // namespace pact::socketcan
