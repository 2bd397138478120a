#include "candump_line.hpp"

#include <cstdio>
#include <cstdlib>

#include "pact/socketcan/canopen.hpp"

namespace pact::cantool {

using namespace socketcan;

namespace {

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const char* state_name(DriveState s) {
  switch (s) {
    case DriveState::kNotReadyToSwitchOn:
      return "not ready";
    case DriveState::kSwitchOnDisabled:
      return "switch on disabled";
    case DriveState::kReadyToSwitchOn:
      return "ready to switch on";
    case DriveState::kSwitchedOn:
      return "switched on";
    case DriveState::kOperationEnabled:
      return "operation enabled";
    case DriveState::kQuickStopActive:
      return "quick stop";
    case DriveState::kFaultReactionActive:
      return "fault reaction";
    case DriveState::kFault:
      return "fault";
  }
  return "?";
}

}  // namespace

bool parse_candump_line(std::string_view line, CandumpLine& out, std::string& error) {
  out = CandumpLine{};
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) {
    line.remove_suffix(1);
  }
  if (line.size() < 4 || line[0] != '(') return error = "no '(time)' at the start", false;
  const std::size_t close = line.find(')');
  if (close == std::string_view::npos) return error = "no ')' after the time", false;
  const std::string t(line.substr(1, close - 1));
  char* end = nullptr;
  out.time_s = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return error = "the time is not a number", false;
  std::string_view rest = line.substr(close + 1);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos) return error = "no interface and frame", false;
  out.interface = std::string(rest.substr(0, space));
  std::string_view f = rest.substr(space + 1);
  const std::size_t hash = f.find('#');
  if (hash == std::string_view::npos || hash == 0) return error = "no 'id#data'", false;
  if (f.size() > hash + 1 && f[hash + 1] == '#') return error = "a CAN FD frame (not used)", false;
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < hash; ++i) {
    const int h = hex(f[i]);
    if (h < 0) return error = "the id is not hexadecimal", false;
    id = id * 16 + static_cast<std::uint32_t>(h);
  }
  out.extended = hash > 3;
  out.frame.id = id;
  std::string_view data = f.substr(hash + 1);
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    out.remote = true;
    return true;
  }
  if (data.size() % 2 != 0 || data.size() > 16)
    return error = "the data is not 0-8 hex bytes", false;
  out.frame.dlc = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t i = 0; i < data.size(); i += 2) {
    const int hi = hex(data[i]), lo = hex(data[i + 1]);
    if (hi < 0 || lo < 0) return error = "the data is not hexadecimal", false;
    out.frame.data[i / 2] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return true;
}

std::string describe(const Message& m) {
  char b[200];
  switch (m.kind) {
    case MessageKind::kNmt:
      std::snprintf(b, sizeof(b), "NMT command 0x%02x to %s%d", static_cast<int>(m.nmt_command),
                    m.node ? "node " : "all nodes", m.node ? m.node : 0);
      break;
    case MessageKind::kSync:
      std::snprintf(b, sizeof(b), "SYNC %d", m.sync_counter);
      break;
    case MessageKind::kEmcy:
      std::snprintf(b, sizeof(b), "node %d EMCY code 0x%04x register 0x%02x fault word 0x%x",
                    m.node, m.emcy_code, m.emcy_register, m.emcy_fault_word);
      break;
    case MessageKind::kHeartbeat:
      std::snprintf(b, sizeof(b), "node %d heartbeat, NMT state 0x%02x", m.node,
                    static_cast<int>(m.nmt_state));
      break;
    case MessageKind::kSdoRequest:
    case MessageKind::kSdoResponse:
      std::snprintf(b, sizeof(b), "node %d SDO %s cs 0x%02x %04x:%02x value 0x%08x", m.node,
                    m.kind == MessageKind::kSdoRequest ? "request" : "response", m.sdo.command,
                    m.sdo.index, m.sdo.subindex, m.sdo.value);
      break;
    case MessageKind::kJointState:
      std::snprintf(b, sizeof(b), "node %d joint state: q %+.6f rad, dq %+.3f rad/s, tau %+.2f N m",
                    m.node, m.value[0], m.value[1], m.value[2]);
      break;
    case MessageKind::kJointStatus:
      std::snprintf(b, sizeof(b), "node %d joint status: %s (0x%04x), faults 0x%x, age %d us",
                    m.node, state_name(decode_statusword(m.status)), m.status, m.emcy_fault_word,
                    m.age_us);
      break;
    case MessageKind::kJointCommand:
      std::snprintf(b, sizeof(b), "node %d joint command: mode %d target %+.4f, controlword 0x%04x",
                    m.node, static_cast<int>(m.mode), m.value[0], m.controlword);
      break;
    case MessageKind::kWrenchForce:
      std::snprintf(b, sizeof(b), "node %d force %+.2f %+.2f %+.2f N, moment x %+.3f N m", m.node,
                    m.value[0], m.value[1], m.value[2], m.value[3]);
      break;
    case MessageKind::kWrenchTorque:
      std::snprintf(b, sizeof(b), "node %d moment y z %+.3f %+.3f N m, status 0x%x, age %d us",
                    m.node, m.value[0], m.value[1], m.status, m.age_us);
      break;
    case MessageKind::kImuOrientation:
      std::snprintf(b, sizeof(b), "node %d IMU quaternion %+.4f %+.4f %+.4f %+.4f", m.node,
                    m.value[0], m.value[1], m.value[2], m.value[3]);
      break;
    case MessageKind::kImuRate:
      std::snprintf(b, sizeof(b), "node %d IMU rate %+.3f %+.3f %+.3f rad/s", m.node, m.value[0],
                    m.value[1], m.value[2]);
      break;
    case MessageKind::kImuAcceleration:
      std::snprintf(b, sizeof(b), "node %d IMU acceleration %+.3f %+.3f %+.3f m/s^2", m.node,
                    m.value[0], m.value[1], m.value[2]);
      break;
  }
  return b;
}

}  // namespace pact::cantool
