#include "board_emulator.hpp"

#include <linux/can/error.h>
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "pact/hal/device_fault.hpp"
#include "pact/socketcan/canopen.hpp"
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/sdo_value.hpp"

namespace pact::emulator {

using namespace socketcan;

namespace {

constexpr double kQuickStopDamping_Nms = 1.0;  // what a drive does in quick stop

struct Board {
  DeviceSpec spec;
  NmtState nmt = NmtState::kPreOperational;
  DriveState drive = DriveState::kSwitchOnDisabled;
  std::uint16_t last_controlword = 0;
  OperationMode mode = OperationMode::kCyclicSynchronousTorque;
  double target = 0.0;
  int syncs_since_rpdo = 0;
  bool silenced = false;
  std::uint32_t faults = 0;
  bool status_changed = true;
  bool fault_cleared = false;
  BoardObjects objects;
  double calibration_needed_rad = 0.0;  // EmulatorSettings::encoder_calibration_needed

  // Reported angle minus true angle: zero once the master wrote the calibration needed.
  double encoder_shift_rad() const {
    return objects.calibration_offset_rad - calibration_needed_rad;
  }
};

// A reply held back (fault injection: a late board), sent once `release_sync` is served.
struct HeldFrame {
  std::uint64_t release_sync;
  int bus;
  Message message;
};

// CiA 402 transitions on a controlword (the drive side).
void on_controlword(Board& b, std::uint16_t cw) {
  const bool reset_edge = (cw & kCwFaultReset) && !(b.last_controlword & kCwFaultReset);
  b.last_controlword = cw;
  const DriveState before = b.drive;
  const bool disable_voltage = (cw & 0x02) == 0;
  const bool shutdown = (cw & 0x87) == 0x06;
  const bool switch_on = (cw & 0x8F) == 0x07;
  const bool enable = (cw & 0x8F) == 0x0F;
  const bool quick_stop = (cw & 0x86) == 0x02;
  switch (b.drive) {
    case DriveState::kFault:
      if (reset_edge) {
        b.drive = DriveState::kSwitchOnDisabled;
        b.faults = 0;
        b.fault_cleared = true;  // CiA 301: the node then sends EMCY 0x0000 (error reset)
      }
      break;
    case DriveState::kSwitchOnDisabled:
    case DriveState::kNotReadyToSwitchOn:
      if (shutdown) b.drive = DriveState::kReadyToSwitchOn;
      break;
    case DriveState::kReadyToSwitchOn:
      if (switch_on) b.drive = DriveState::kSwitchedOn;
      if (enable) b.drive = DriveState::kOperationEnabled;
      if (disable_voltage) b.drive = DriveState::kSwitchOnDisabled;
      break;
    case DriveState::kSwitchedOn:
      if (enable) b.drive = DriveState::kOperationEnabled;
      if (shutdown) b.drive = DriveState::kReadyToSwitchOn;
      if (disable_voltage) b.drive = DriveState::kSwitchOnDisabled;
      break;
    case DriveState::kOperationEnabled:
      if (switch_on) b.drive = DriveState::kSwitchedOn;
      if (shutdown) b.drive = DriveState::kReadyToSwitchOn;
      if (quick_stop) b.drive = DriveState::kQuickStopActive;
      if (disable_voltage && !quick_stop) b.drive = DriveState::kSwitchOnDisabled;
      break;
    case DriveState::kQuickStopActive:
      if (disable_voltage) b.drive = DriveState::kSwitchOnDisabled;
      break;
    case DriveState::kFaultReactionActive:
      b.drive = DriveState::kFault;
      break;
  }
  b.status_changed = b.status_changed || b.drive != before;
}

}  // namespace

struct BoardEmulator::Impl {
  BusMap map;
  sim::Plant& plant;
  EmulatorSettings settings;
  FaultInjection faults;
  std::array<SocketCanBus, kMaxBuses> buses;
  std::array<bool, kMaxBuses> sync_seen{};
  std::array<bool, kMaxBuses> has_devices{};
  std::array<bool, kMaxBuses> bus_off{};
  std::array<std::array<int, 128>, kMaxBuses> board_of{};
  std::vector<Board> boards;
  bool emcy_done = false, silence_done = false, bus_off_done = false, restart_done = false;
  std::uint64_t frame_index = 0;
  std::vector<HeldFrame> held;
  // Without SYNCs (no master yet, or a bring-up tool) the boards' heartbeat runs on their own
  // clock, as a real node's producer heartbeat (0x1017) does: every 100 ms of wall time.
  std::chrono::steady_clock::time_point last_sync_wall = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_idle_heartbeat = last_sync_wall;
  std::vector<hal::JointCommand> commands[2];
  std::vector<hal::JointSample> samples;

  Impl(const BusMap& m, sim::Plant& p, const EmulatorSettings& s, const FaultInjection& f)
      : map(m), plant(p), settings(s), faults(f) {
    for (auto& b : board_of) b.fill(-1);
    for (int i = 0; i < map.device_count; ++i) {
      Board b;
      b.spec = map.devices[i];
      b.objects.rpdo_watchdog_syncs = s.rpdo_watchdog_syncs;
      if (b.spec.kind == DeviceKind::kJoint && b.spec.index >= 0 &&
          b.spec.index < kMaxAgentJoints) {
        b.calibration_needed_rad =
            s.encoder_calibration_needed.of(b.spec.agent, b.spec.index).offset_rad;
      }
      boards.push_back(b);
      board_of[b.spec.bus][b.spec.node] = i;
      has_devices[b.spec.bus] = true;
    }
  }
};

BoardEmulator::BoardEmulator(const BusMap& map, sim::Plant& plant, const EmulatorSettings& s,
                             const FaultInjection& f)
    : impl_(std::make_unique<Impl>(map, plant, s, f)) {}
BoardEmulator::~BoardEmulator() = default;

double BoardEmulator::plant_time_s() const noexcept {
  return impl_->plant.time_s();
}

BoardObjects BoardEmulator::objects(int index) const {
  return impl_->boards.at(static_cast<std::size_t>(index)).objects;
}

bool BoardEmulator::open(std::string& error) {
  for (int b = 0; b < impl_->map.bus_count; ++b) {
    if (!impl_->buses[b].open(impl_->map.buses[b].interface, error, impl_->settings.rcvbuf_bytes)) {
      return false;
    }
  }
  // Every node announces itself (boot-up) and waits in pre-operational for NMT start.
  for (const Board& b : impl_->boards) {
    Message hb;
    hb.kind = MessageKind::kHeartbeat;
    hb.node = b.spec.node;
    hb.nmt_state = NmtState::kBootUp;
    CanFrame f;
    encode(hb, f);
    impl_->buses[b.spec.bus].send(f);
  }
  return true;
}

void BoardEmulator::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    if (!poll()) wait_for_frames(1);
  }
}

void BoardEmulator::wait_for_frames(int timeout_ms) {
  std::array<pollfd, kMaxBuses> fds{};
  for (int b = 0; b < impl_->map.bus_count; ++b) fds[b] = {impl_->buses[b].fd(), POLLIN, 0};
  ::poll(fds.data(), static_cast<nfds_t>(impl_->map.bus_count), timeout_ms);
}

namespace {

constexpr std::uint32_t kAbortNoObject = 0x06020000, kAbortReadOnly = 0x06010002,
                        kAbortNoSubindex = 0x06090011;

// The writable objects of a joint board (docs/can-protocol.md); false: abort with `code`.
bool write_object(Board& b, const SdoPayload& req, std::uint32_t& code) {
  BoardObjects& o = b.objects;
  const bool joint = b.spec.kind == DeviceKind::kJoint;
  code = kAbortNoObject;
  switch (req.index) {
    case kObjPositionKp:
      if (!joint) return false;
      o.position_kp_Nm_rad = sdo_to_f32(req.value);
      return true;
    case kObjPositionKd:
      if (!joint) return false;
      o.position_kd_Nms_rad = sdo_to_f32(req.value);
      return true;
    case kObjTorqueLimit:
      if (!joint) return false;
      o.torque_limit_Nm = sdo_to_f32(req.value);
      return true;
    case kObjCalibrationOffset:
      if (!joint) return false;
      o.calibration_offset_rad = sdo_to_rad(req.value);
      return true;
    case kObjRpdoWatchdog:
      if (!joint) return false;
      o.rpdo_watchdog_syncs = static_cast<int>(req.value & 0xFF);
      return true;
    case kObjPositionLimit:
      if (!joint) return false;
      code = kAbortNoSubindex;
      if (req.subindex == 1) o.position_min_rad = sdo_to_rad(req.value);
      if (req.subindex == 2) o.position_max_rad = sdo_to_rad(req.value);
      return req.subindex == 1 || req.subindex == 2;
    case kObjDeviceType:
    case kObjIdentity:
    case kObjPdoLayout:
    case kObjStatusword:
      code = kAbortReadOnly;
      return false;
    default:
      return false;
  }
}

void answer_sdo(Board& b, const SdoPayload& req, SdoPayload& resp, bool wrong_version,
                bool wrong_layout) {
  resp = {0x43, req.index, req.subindex, 0};
  const BoardObjects& o = b.objects;
  const bool joint = b.spec.kind == DeviceKind::kJoint;
  if (req.command == 0x40) {  // upload (read)
    switch (req.index) {
      case kObjPdoLayout:
        resp.value = kPdoLayoutSignature + (wrong_layout ? 1 : 0);
        return;
      case kObjIdentity:
        resp.value = req.subindex == 3 ? kProtocolVersion + (wrong_version ? 1 : 0) : 0x50414354;
        return;
      case kObjTorqueLimit:
        if (!joint) break;
        resp.value = sdo_from_f32(o.torque_limit_Nm);
        return;
      case kObjPositionKp:
        if (!joint) break;
        resp.value = sdo_from_f32(o.position_kp_Nm_rad);
        return;
      case kObjPositionKd:
        if (!joint) break;
        resp.value = sdo_from_f32(o.position_kd_Nms_rad);
        return;
      case kObjCalibrationOffset:
        if (!joint) break;
        resp.value = sdo_from_rad(o.calibration_offset_rad);
        return;
      case kObjPositionLimit:
        if (!joint || (req.subindex != 1 && req.subindex != 2)) break;
        resp.value = sdo_from_rad(req.subindex == 1 ? o.position_min_rad : o.position_max_rad);
        return;
      case kObjStatusword:
        resp.value = encode_statusword(b.drive);
        resp.command = 0x4B;
        return;
      case kObjDeviceType:
        resp.value = static_cast<std::uint32_t>(b.spec.kind);
        return;
      case kObjRpdoWatchdog:
        if (!joint) break;
        resp.value = static_cast<std::uint32_t>(o.rpdo_watchdog_syncs);
        resp.command = 0x4F;
        return;
      default:
        break;
    }
  } else if ((req.command & 0xE0) == 0x20) {  // expedited download (write)
    std::uint32_t code = 0;
    if (write_object(b, req, code)) {
      resp = {0x60, req.index, req.subindex, 0};
    } else {
      resp = {0x80, req.index, req.subindex, code};
    }
    return;
  }
  resp = {0x80, req.index, req.subindex, kAbortNoObject};  // abort: object does not exist
}

}  // namespace

bool BoardEmulator::poll() {
  Impl& m = *impl_;
  for (int bi = 0; bi < m.map.bus_count; ++bi) {
    SocketCanBus& bus = m.buses[bi];
    bus.receive();
    CanFrame f;
    Message msg;
    while (bus.pop(f)) {
      if (decode(f, msg) != DecodeError::kNone) {
        ++counters_.malformed_received;
        continue;
      }
      switch (msg.kind) {
        case MessageKind::kSync:
          m.sync_seen[bi] = true;
          break;
        case MessageKind::kNmt:
          for (Board& b : m.boards) {
            if (b.spec.bus != bi || (msg.node != 0 && msg.node != b.spec.node)) continue;
            switch (msg.nmt_command) {
              case NmtCommand::kStart:
                b.nmt = NmtState::kOperational;
                break;
              case NmtCommand::kStop:
                b.nmt = NmtState::kStopped;
                break;
              case NmtCommand::kEnterPreOperational:
                b.nmt = NmtState::kPreOperational;
                break;
              case NmtCommand::kResetNode:
              case NmtCommand::kResetCommunication:
                b.nmt = NmtState::kPreOperational;
                b.drive = DriveState::kSwitchOnDisabled;
                break;
            }
          }
          break;
        case MessageKind::kJointCommand: {
          const int i = m.board_of[bi][msg.node];
          if (i < 0 || m.boards[i].silenced) break;
          Board& b = m.boards[i];
          b.mode = msg.mode;
          b.target = msg.value[0];
          b.syncs_since_rpdo = 0;
          on_controlword(b, msg.controlword);
          break;
        }
        case MessageKind::kSdoRequest: {
          const int i = m.board_of[bi][msg.node];
          if (i < 0 || m.boards[i].silenced || i == m.faults.sdo_silent_device) break;
          Message r;
          r.kind = MessageKind::kSdoResponse;
          r.node = msg.node;
          ++counters_.sdo_requests;
          answer_sdo(m.boards[i], msg.sdo, r.sdo, i == m.faults.wrong_version_device,
                     i == m.faults.wrong_layout_device);
          CanFrame out;
          if (encode(r, out)) bus.send(out);
          break;
        }
        default:
          break;
      }
    }
  }
  for (int bi = 0; bi < m.map.bus_count; ++bi) {
    if (m.has_devices[bi] && !m.sync_seen[bi] && !m.bus_off[bi]) {
      idle_heartbeats();
      return false;
    }
  }
  m.sync_seen.fill(false);
  m.last_sync_wall = std::chrono::steady_clock::now();
  ++counters_.syncs;

  // Fault injection due now (plant time).
  const double t = m.plant.time_s();
  auto due = [&](double at, bool& done) {
    if (at < 0.0 || done || t < at) return false;
    done = true;
    return true;
  };
  if (due(m.faults.silence_at_s, m.silence_done) && m.faults.silence_device >= 0 &&
      m.faults.silence_device < static_cast<int>(m.boards.size())) {
    m.boards[m.faults.silence_device].silenced = true;
  }
  if (due(m.faults.emcy_at_s, m.emcy_done) && m.faults.emcy_device >= 0 &&
      m.faults.emcy_device < static_cast<int>(m.boards.size())) {
    Board& b = m.boards[m.faults.emcy_device];
    b.drive = DriveState::kFault;
    b.status_changed = true;
    Message e;
    e.kind = MessageKind::kEmcy;
    e.node = b.spec.node;
    e.emcy_code = m.faults.emcy_code;
    e.emcy_register = 0x01;
    CanFrame f;
    if (encode(e, f)) m.buses[b.spec.bus].send(f);
  }
  if (due(m.faults.bus_off_at_s, m.bus_off_done) && m.faults.bus_off_bus >= 0) {
    m.bus_off[m.faults.bus_off_bus] = true;
    m.buses[m.faults.bus_off_bus].inject_error_frame(CAN_ERR_BUSOFF);
  }
  if (m.bus_off_done && !m.restart_done && t >= m.faults.bus_off_at_s + m.faults.bus_off_for_s) {
    m.restart_done = true;
    m.bus_off[m.faults.bus_off_bus] = false;
    m.buses[m.faults.bus_off_bus].inject_error_frame(CAN_ERR_RESTARTED);
  }

  // The boards act: watchdog, then each joint's command to the plant.
  const int np = m.plant.num_joints(sim::Agent::kPartner);
  const int nr = m.plant.num_joints(sim::Agent::kRobot);
  std::vector<hal::JointCommand>& cp = m.commands[0];
  std::vector<hal::JointCommand>& cr = m.commands[1];
  cp.assign(static_cast<std::size_t>(np), {});
  cr.assign(static_cast<std::size_t>(nr), {});
  for (Board& b : m.boards) {
    if (b.spec.kind != DeviceKind::kJoint) continue;
    if (b.drive == DriveState::kOperationEnabled &&
        ++b.syncs_since_rpdo > b.objects.rpdo_watchdog_syncs) {
      b.drive = DriveState::kQuickStopActive;
      b.status_changed = true;
      ++counters_.watchdog_quick_stops;
    }
    hal::JointCommand c;
    const BoardObjects& o = b.objects;
    if (b.drive == DriveState::kOperationEnabled) {
      switch (b.mode) {
        case OperationMode::kCyclicSynchronousTorque: {
          // The limits the master wrote at start, as a drive applies them.
          const double limit = o.torque_limit_Nm > 0.0 ? o.torque_limit_Nm : 1e9;
          c = {hal::JointMode::kTorque, std::clamp(b.target, -limit, limit), 0.0};
          break;
        }
        case OperationMode::kCyclicSynchronousPosition: {
          // Clamped in the joint angles the board reports, then moved to the true angle.
          const bool limited = o.position_min_rad < o.position_max_rad;
          const double q =
              limited ? std::clamp(b.target, o.position_min_rad, o.position_max_rad) : b.target;
          c = {hal::JointMode::kPosition, q - b.encoder_shift_rad(), 0.0};
          break;
        }
        case OperationMode::kDamping:
          c = {hal::JointMode::kDamping, 0.0, b.target};
          break;
      }
    } else if (b.drive == DriveState::kQuickStopActive) {
      c = {hal::JointMode::kDamping, 0.0, kQuickStopDamping_Nms};
    }
    auto& cmds = b.spec.agent == AgentId::kRobot ? cr : cp;
    if (b.spec.index < static_cast<int>(cmds.size())) cmds[b.spec.index] = c;
  }
  m.plant.set_commands(sim::Agent::kPartner, cp.data(), np);
  m.plant.set_commands(sim::Agent::kRobot, cr.data(), nr);
  const int steps =
      std::max(1, static_cast<int>(std::lround(m.settings.period_s / m.settings.plant_step_s)));
  for (int k = 0; k < steps; ++k) m.plant.step();

  if (m.faults.delay_from_s >= 0.0 && t >= m.faults.delay_from_s && m.faults.delay_us > 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(m.faults.delay_us));
  }
  // Held replies of a late board whose time has come go out first, as the bus would carry them.
  for (std::size_t k = 0; k < m.held.size();) {
    if (m.held[k].release_sync <= counters_.syncs) {
      send(m.held[k].bus, m.held[k].message);
      m.held.erase(m.held.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      ++k;
    }
  }
  for (Board& b : m.boards) {
    if (!b.fault_cleared) continue;
    b.fault_cleared = false;
    Message e;
    e.kind = MessageKind::kEmcy;
    e.node = b.spec.node;
    e.emcy_code = 0x0000;  // error reset: the fault is gone
    CanFrame f;
    if (encode(e, f)) m.buses[b.spec.bus].send(f);
  }
  answer(sim::Agent::kPartner, np);
  answer(sim::Agent::kRobot, nr);
  return true;
}

void BoardEmulator::idle_heartbeats() {
  Impl& m = *impl_;
  const auto now = std::chrono::steady_clock::now();
  const auto period = std::chrono::milliseconds(100);
  if (now - m.last_sync_wall < period || now - m.last_idle_heartbeat < period) return;
  m.last_idle_heartbeat = now;
  for (const Board& b : m.boards) {
    if (b.silenced || m.bus_off[b.spec.bus]) continue;
    Message hb;
    hb.kind = MessageKind::kHeartbeat;
    hb.node = b.spec.node;
    hb.nmt_state = b.nmt;
    send(b.spec.bus, hb);
  }
}

void BoardEmulator::send(int bus, const Message& msg) {
  Impl& m = *impl_;
  CanFrame f;
  if (!encode(msg, f)) return;
  const bool counted = m.faults.corrupt_bus < 0 || m.faults.corrupt_bus == bus;
  if (counted) ++m.frame_index;
  if (counted && m.faults.corrupt_from_s >= 0.0 && m.plant.time_s() >= m.faults.corrupt_from_s &&
      m.faults.corrupt_every > 0 && m.frame_index % m.faults.corrupt_every == 0) {
    f.dlc = 5;  // a PDO with a wrong DLC: the receiver must count it and ignore it
    ++counters_.frames_corrupted;
  }
  if (m.buses[bus].send(f)) ++counters_.frames_sent;
}

void BoardEmulator::answer(sim::Agent agent, int n) {
  Impl& m = *impl_;
  m.samples.assign(static_cast<std::size_t>(n), {});
  std::array<hal::WrenchSample, 6> wrenches{};
  hal::ImuSample imu;
  m.plant.read(agent, m.samples.data(), n, wrenches.data(), imu);
  const AgentId id = agent == sim::Agent::kRobot ? AgentId::kRobot : AgentId::kPartner;
  const bool heartbeat =
      m.settings.heartbeat_every_syncs > 0 &&
      counters_.syncs % static_cast<std::uint64_t>(m.settings.heartbeat_every_syncs) == 0;
  auto clamp = [](double v, double limit) { return std::clamp(v, -limit, limit); };
  const double t = m.plant.time_s();
  for (Board& b : m.boards) {
    if (b.spec.agent != id || b.silenced || m.bus_off[b.spec.bus]) continue;
    // A late board's replies wait late_by_syncs SYNCs (the emulator's time is the SYNCs).
    const bool late = m.faults.late_from_s >= 0.0 && t >= m.faults.late_from_s &&
                      m.faults.late_by_syncs > 0 &&
                      static_cast<int>(&b - m.boards.data()) == m.faults.late_device;
    auto reply = [&](const Message& x) {
      if (late) {
        m.held.push_back(
            {counters_.syncs + static_cast<std::uint64_t>(m.faults.late_by_syncs), b.spec.bus, x});
      } else {
        send(b.spec.bus, x);
      }
    };
    Message msg;
    msg.node = b.spec.node;
    if (heartbeat) {
      msg.kind = MessageKind::kHeartbeat;
      msg.nmt_state = b.nmt;
      reply(msg);
    }
    if (b.nmt != NmtState::kOperational) continue;  // PDOs only when operational
    switch (b.spec.kind) {
      case DeviceKind::kJoint: {
        if (b.spec.index >= n) break;
        const hal::JointSample& j = m.samples[b.spec.index];
        msg.kind = MessageKind::kJointState;
        msg.value[0] = j.position_rad + b.encoder_shift_rad();
        msg.value[1] = clamp(j.velocity_rad_s, 32.7);
        msg.value[2] = clamp(j.torque_Nm, 327.0);
        reply(msg);
        if (counters_.syncs % 10 == 0 || b.status_changed) {
          Message st;
          st.kind = MessageKind::kJointStatus;
          st.node = b.spec.node;
          st.status = encode_statusword(b.drive);
          st.emcy_fault_word = b.faults;
          st.age_us = static_cast<std::uint16_t>(std::min<std::uint32_t>(j.age_us, 65535));
          reply(st);
          b.status_changed = false;
        }
        break;
      }
      case DeviceKind::kWrench: {
        const hal::WrenchSample& w = wrenches[b.spec.index];
        msg.kind = MessageKind::kWrenchForce;
        for (int k = 0; k < 3; ++k) msg.value[k] = clamp(w.wrench[k], 1638.0);
        msg.value[3] = clamp(w.wrench[3], 65.0);
        reply(msg);
        msg.kind = MessageKind::kWrenchTorque;
        msg.value[0] = clamp(w.wrench[4], 65.0);
        msg.value[1] = clamp(w.wrench[5], 65.0);
        msg.value[2] = msg.value[3] = 0.0;
        msg.age_us = static_cast<std::uint16_t>(std::min<std::uint32_t>(w.age_us, 65535));
        reply(msg);
        break;
      }
      case DeviceKind::kImu: {
        msg.kind = MessageKind::kImuOrientation;
        for (int k = 0; k < 4; ++k) msg.value[k] = imu.orientation_wxyz[k];
        reply(msg);
        msg.kind = MessageKind::kImuRate;
        for (int k = 0; k < 3; ++k) msg.value[k] = clamp(imu.angular_velocity_rad_s[k], 32.7);
        msg.value[3] = 0.0;
        reply(msg);
        msg.kind = MessageKind::kImuAcceleration;
        for (int k = 0; k < 3; ++k) msg.value[k] = clamp(imu.linear_acceleration_m_s2[k], 65.0);
        reply(msg);
        break;
      }
      default:
        break;
    }
  }
}

}  // namespace pact::emulator
