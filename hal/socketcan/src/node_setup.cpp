#include "pact/socketcan/node_setup.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "pact/socketcan/canopen.hpp"
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/sdo_value.hpp"

namespace pact::socketcan {

namespace {

constexpr std::uint8_t kSdoUpload = 0x40, kSdoDownloaded = 0x60, kSdoAbort = 0x80;
// Expedited download of 4, 2 or 1 data bytes (CiA 301: the size is in the command byte).
std::uint8_t download_command(int bytes) {
  return bytes == 1 ? 0x2F : bytes == 2 ? 0x2B : 0x23;
}

// One expedited transfer to one device, and what it must read back (if a read).
struct Transfer {
  int device = 0;
  SdoPayload request;
  const char* what = "";     // the object's meaning, for messages
  bool check_value = false;  // a read whose value must equal `expected`
  std::uint32_t expected = 0;
  bool done = false;
  SdoPayload response;
};

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%0*X", digits, v);
  return b;
}

std::string object_name(const SdoPayload& r, const char* what) {
  return "object " + hex(r.index, 4) + ":" + std::to_string(r.subindex) + " (" + what + ")";
}

// The transfers of one step: at most one per device, all sent at once, retried as needed.
bool run_step(SocketCanBus* buses, const BusMap& map, const NodeSetup& setup,
              std::vector<Transfer>& step, std::string& error) {
  using Clock = std::chrono::steady_clock;
  for (int attempt = 0; attempt < setup.attempts; ++attempt) {
    for (const Transfer& t : step) {
      if (t.done) continue;
      Message m;
      m.kind = MessageKind::kSdoRequest;
      m.node = map.devices[t.device].node;
      m.sdo = t.request;
      CanFrame f;
      if (encode(m, f)) buses[map.devices[t.device].bus].send(f);
    }
    const auto until = Clock::now() + std::chrono::duration<double>(setup.timeout_s);
    int open_transfers = 0;
    do {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      for (int b = 0; b < map.bus_count; ++b) {
        buses[b].receive();
        CanFrame f;
        Message m;
        while (buses[b].pop(f)) {
          if (decode(f, m) != DecodeError::kNone || m.kind != MessageKind::kSdoResponse) continue;
          for (Transfer& t : step) {
            const DeviceSpec& d = map.devices[t.device];
            if (!t.done && d.bus == b && d.node == m.node && m.sdo.index == t.request.index &&
                m.sdo.subindex == t.request.subindex) {
              t.done = true;
              t.response = m.sdo;
            }
          }
        }
      }
      open_transfers = 0;
      for (const Transfer& t : step) open_transfers += t.done ? 0 : 1;
    } while (open_transfers > 0 && Clock::now() < until);
    if (open_transfers == 0) break;
  }
  for (const Transfer& t : step) {
    const std::string node = describe_node(map, map.devices[t.device]);
    const bool read = t.request.command == kSdoUpload;
    if (!t.done) {
      char b[64];
      std::snprintf(b, sizeof(b), " after %d tries of %.0f ms", setup.attempts,
                    setup.timeout_s * 1e3);
      error = node + ": no answer to the SDO " + (read ? "read of " : "write of ") +
              object_name(t.request, t.what) + b;
      return false;
    }
    if (t.response.command == kSdoAbort) {
      error = node + ": SDO " + (read ? "read of " : "write of ") + object_name(t.request, t.what) +
              " aborted with code " + hex(t.response.value, 8);
      return false;
    }
    if (!read && t.response.command != kSdoDownloaded) {
      error = node + ": SDO write of " + object_name(t.request, t.what) +
              " got the reply command " + hex(t.response.command, 2);
      return false;
    }
    if (t.check_value && t.response.value != t.expected) {
      error = node + ": " + object_name(t.request, t.what) + " reads " + hex(t.response.value, 8) +
              ", expected " + hex(t.expected, 8);
      return false;
    }
  }
  return true;
}

}  // namespace

std::string describe_node(const BusMap& map, const DeviceSpec& d) {
  const BusSpec& b = map.buses[d.bus];
  const char* agent = d.agent == AgentId::kRobot ? "robot" : "partner";
  std::string what;
  switch (d.kind) {
    case DeviceKind::kJoint:
      what = "joint " + std::to_string(d.index) + " of the " + agent;
      break;
    case DeviceKind::kWrench:
      what = "wrench sensor " + std::to_string(d.index) + " of the " + agent;
      break;
    case DeviceKind::kImu:
      what = std::string("IMU of the ") + agent;
      break;
    default:
      what = "device";
      break;
  }
  return "bus '" + b.name + "' (" + b.interface + ") node " + hex(d.node, 2) + " (" + what + ")";
}

bool setup_nodes(SocketCanBus* buses, const BusMap& map, const NodeSetup& setup,
                 std::string& error) {
  if (!setup.enabled) return true;
  // Per device, its transfers in order; step k sends every device's k-th transfer.
  std::vector<std::vector<Transfer>> per_device(static_cast<std::size_t>(map.device_count));
  for (int i = 0; i < map.device_count; ++i) {
    const DeviceSpec& d = map.devices[i];
    auto& list = per_device[static_cast<std::size_t>(i)];
    auto read = [&](std::uint16_t index, std::uint8_t sub, const char* what,
                    std::uint32_t expected) {
      Transfer t;
      t.device = i;
      t.request = {kSdoUpload, index, sub, 0};
      t.what = what;
      t.check_value = true;
      t.expected = expected;
      list.push_back(t);
    };
    auto write = [&](std::uint16_t index, std::uint8_t sub, const char* what, std::uint32_t v,
                     int bytes) {
      Transfer t;
      t.device = i;
      t.request = {download_command(bytes), index, sub, v};
      t.what = what;
      list.push_back(t);
    };
    read(kObjIdentity, 3, "protocol version", kProtocolVersion);
    read(kObjPdoLayout, 0, "PDO layout", kPdoLayoutSignature);
    if (d.kind != DeviceKind::kJoint || d.index < 0 || d.index >= kMaxAgentJoints) continue;
    const JointBoardLimits& l =
        d.agent == AgentId::kRobot ? setup.robot_joints[d.index] : setup.partner_joints[d.index];
    if (l.torque_limit_Nm > 0.0) {
      write(kObjTorqueLimit, 0, "torque limit", sdo_from_f32(l.torque_limit_Nm), 4);
    }
    if (l.position_min_rad < l.position_max_rad) {
      write(kObjPositionLimit, 1, "position limit, min", sdo_from_rad(l.position_min_rad), 4);
      write(kObjPositionLimit, 2, "position limit, max", sdo_from_rad(l.position_max_rad), 4);
    }
    if (l.position_kp_Nm_rad > 0.0) {
      write(kObjPositionKp, 0, "position gain", sdo_from_f32(l.position_kp_Nm_rad), 4);
    }
    if (l.position_kd_Nm_s_rad > 0.0) {
      write(kObjPositionKd, 0, "position damping", sdo_from_f32(l.position_kd_Nm_s_rad), 4);
    }
    if (l.write_calibration) {
      write(kObjCalibrationOffset, 0, "calibration offset", sdo_from_rad(l.calibration_offset_rad),
            4);
    }
    if (setup.rpdo_watchdog_syncs > 0) {
      write(kObjRpdoWatchdog, 0, "RPDO watchdog",
            static_cast<std::uint32_t>(setup.rpdo_watchdog_syncs), 1);
    }
  }
  for (std::size_t k = 0;; ++k) {
    std::vector<Transfer> step;
    for (const auto& list : per_device) {
      if (k < list.size()) step.push_back(list[k]);
    }
    if (step.empty()) return true;
    if (!run_step(buses, map, setup, step, error)) return false;
  }
}

}  // namespace pact::socketcan
