// pact_can_tool: bring-up of joint boards and sensors on a bus.
//   pact_can_tool decode FILE                   a candump -L recording as pact messages
//   pact_can_tool scan IFACE                    who answers: kind, NMT state, protocol version
//   pact_can_tool sdo-read IFACE NODE INDEX SUB
//   pact_can_tool sdo-write IFACE NODE INDEX SUB VALUE    (a 32-bit expedited download)
//   pact_can_tool load IFACE [SECONDS]          live frames/s, bus load, error counters
//   pact_can_tool enable IFACE NODE (--torque NM | --position RAD) [--seconds S]
//       one joint: NMT start, the CiA 402 enable sequence, a step held for S s (at most 2,
//       |torque| at most 5 N m, position within 0.3 rad of where the joint is), then disabled.
//       It stops by itself early on a drive fault or a position 0.5 rad from its start.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "candump_line.hpp"
#include "pact/socketcan/bus_map.hpp"
#include "pact/socketcan/canopen.hpp"
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/socketcan_bus.hpp"

namespace {

using namespace pact::socketcan;
using Clock = std::chrono::steady_clock;

int usage() {
  std::fprintf(stderr,
               "usage: pact_can_tool decode FILE | scan IFACE | sdo-read IFACE NODE INDEX SUB |\n"
               "       sdo-write IFACE NODE INDEX SUB VALUE | load IFACE [SECONDS] |\n"
               "       enable IFACE NODE (--torque NM | --position RAD) [--seconds S]\n");
  return 2;
}

long number(const char* s) {
  return std::strtol(s, nullptr, 0);
}

bool open_bus(SocketCanBus& bus, const char* iface) {
  std::string error;
  if (!bus.open(iface, error, 1 << 20)) {
    std::fprintf(stderr, "pact_can_tool: %s\n", error.c_str());
    return false;
  }
  return true;
}

void send(SocketCanBus& bus, const Message& m) {
  CanFrame f;
  if (encode(m, f)) bus.send(f);
}

// Waits up to `timeout_s` for a frame that `want` accepts (decoded), returning it.
template <typename Want>
bool wait_for(SocketCanBus& bus, double timeout_s, Want want, Message& out) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < until) {
    bus.receive();
    CanFrame f;
    while (bus.pop(f)) {
      if (decode(f, out) == DecodeError::kNone && want(out)) return true;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return false;
}

bool sdo(SocketCanBus& bus, int node, const SdoPayload& req, SdoPayload& resp) {
  Message m;
  m.kind = MessageKind::kSdoRequest;
  m.node = static_cast<std::uint8_t>(node);
  m.sdo = req;
  send(bus, m);
  Message r;
  const bool ok = wait_for(
      bus, 0.5,
      [&](const Message& x) { return x.kind == MessageKind::kSdoResponse && x.node == node; }, r);
  resp = r.sdo;
  return ok;
}

int decode_file(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "pact_can_tool: cannot open %s\n", path);
    return 1;
  }
  std::string line;
  int n = 0, bad = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    pact::cantool::CandumpLine c;
    std::string error;
    if (!pact::cantool::parse_candump_line(line, c, error)) {
      std::printf("%s:%d: not a candump -L line: %s\n", path, n, error.c_str());
      ++bad;
      continue;
    }
    Message m;
    const DecodeError e = c.extended || c.remote ? DecodeError::kUnknownCobId : decode(c.frame, m);
    if (e != DecodeError::kNone) {
      std::printf("%.6f %s %03X malformed: %s\n", c.time_s, c.interface.c_str(), c.frame.id,
                  to_string(e));
      ++bad;
      continue;
    }
    std::printf("%.6f %s %s\n", c.time_s, c.interface.c_str(), pact::cantool::describe(m).c_str());
  }
  std::fprintf(stderr, "pact_can_tool: %d lines, %d not pact messages\n", n, bad);
  return 0;
}

int scan(const char* iface) {
  SocketCanBus bus;
  if (!open_bus(bus, iface)) return 1;
  // Heartbeats come every 100 ms; 1.2 s hears every node at least ten times.
  std::array<int, 128> state;
  state.fill(-1);
  const auto until = Clock::now() + std::chrono::milliseconds(1200);
  while (Clock::now() < until) {
    bus.receive();
    CanFrame f;
    Message m;
    while (bus.pop(f)) {
      if (decode(f, m) == DecodeError::kNone && m.kind == MessageKind::kHeartbeat) {
        state[m.node] = static_cast<int>(m.nmt_state);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  int found = 0;
  for (int node = 1; node < 128; ++node) {
    if (state[node] < 0 || node == kMasterNode) continue;
    ++found;
    SdoPayload resp;
    const bool v = sdo(bus, node, {0x40, kObjIdentity, 3, 0}, resp) && resp.command != 0x80;
    SdoPayload layout;
    const bool l = sdo(bus, node, {0x40, kObjPdoLayout, 0, 0}, layout) && layout.command != 0x80;
    const char* kinds[] = {"?", "joint", "F/T sensor", "IMU", "master"};
    std::printf("node %3d  %-10s  NMT 0x%02x  protocol %s  PDO layout %s\n", node,
                kinds[static_cast<int>(device_kind(static_cast<std::uint8_t>(node)))], state[node],
                v ? std::to_string(resp.value).c_str() : "no answer",
                !l                                    ? "no answer"
                : layout.value == kPdoLayoutSignature ? "ok"
                                                      : "MISMATCH");
  }
  std::printf("%d nodes on %s\n", found, iface);
  return 0;
}

int load(const char* iface, double seconds) {
  SocketCanBus bus;
  if (!open_bus(bus, iface)) return 1;
  const auto start = Clock::now();
  auto last = start;
  std::uint64_t frames = 0, bits = 0;
  while (Clock::now() - start < std::chrono::duration<double>(seconds)) {
    bus.receive();
    CanFrame f;
    while (bus.pop(f)) {
      ++frames;
      bits += static_cast<std::uint64_t>(pact::socketcan::frame_bits(f.dlc));
    }
    if (Clock::now() - last >= std::chrono::seconds(1)) {
      const auto& c = bus.counters();
      std::printf(
          "%s: %llu frames/s, load %.1f %% of 1 Mbit/s; errors %llu (bus-off %llu, "
          "passive %llu), dropped %llu\n",
          iface, static_cast<unsigned long long>(frames), bits / 1e4,
          static_cast<unsigned long long>(c.error_frames),
          static_cast<unsigned long long>(c.bus_off),
          static_cast<unsigned long long>(c.error_passive),
          static_cast<unsigned long long>(c.dropped));
      std::fflush(stdout);
      frames = bits = 0;
      last = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return 0;
}

int enable(const char* iface, int node, bool torque, double target, double seconds) {
  if (device_kind(static_cast<std::uint8_t>(node)) != DeviceKind::kJoint) {
    std::fprintf(stderr, "pact_can_tool: node %d is not a joint (1..63)\n", node);
    return 2;
  }
  seconds = std::min(seconds, 2.0);
  if (torque && std::abs(target) > 5.0) {
    std::fprintf(stderr, "pact_can_tool: a bring-up torque step is at most 5 N m\n");
    return 2;
  }
  SocketCanBus bus;
  if (!open_bus(bus, iface)) return 1;
  Message nmt;
  nmt.kind = MessageKind::kNmt;
  nmt.node = static_cast<std::uint8_t>(node);
  nmt.nmt_command = NmtCommand::kStart;
  send(bus, nmt);
  Message sync;
  sync.kind = MessageKind::kSync;
  Message state, status;
  double q0 = NAN, q = NAN;
  std::uint16_t statusword = 0;
  std::uint8_t counter = 0;
  const auto start = Clock::now();
  const char* why = "done";
  for (int tick = 0;; ++tick) {
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    bus.receive();
    CanFrame f;
    Message m;
    while (bus.pop(f)) {
      if (decode(f, m) != DecodeError::kNone || m.node != node) continue;
      if (m.kind == MessageKind::kJointState) q = m.value[0];
      if (m.kind == MessageKind::kJointStatus) statusword = m.status;
    }
    if (std::isnan(q0) && !std::isnan(q)) q0 = q;
    const DriveState ds = decode_statusword(statusword);
    if (ds == DriveState::kFault) {
      why = "the drive reported a fault";
      break;
    }
    if (!std::isnan(q0) && std::abs(q - q0) > 0.5) {
      why = "moved 0.5 rad from its start";
      break;
    }
    if (t > seconds + 0.1) break;
    if (t > 0.5 && std::isnan(q0)) {
      why = "no joint state from the node";
      break;
    }
    Message cmd;
    cmd.kind = MessageKind::kJointCommand;
    cmd.node = static_cast<std::uint8_t>(node);
    cmd.controlword = ds == DriveState::kReadyToSwitchOn ? kCwSwitchOn
                      : ds == DriveState::kSwitchedOn || ds == DriveState::kOperationEnabled
                          ? kCwEnableOperation
                          : kCwShutdown;
    if (torque) {
      cmd.mode = OperationMode::kCyclicSynchronousTorque;
      cmd.value[0] = t > 0.1 ? target : 0.0;
    } else {
      cmd.mode = OperationMode::kCyclicSynchronousPosition;
      cmd.value[0] = std::isnan(q0) ? 0.0 : q0 + std::clamp(target, -0.3, 0.3);
    }
    if (!std::isnan(q0)) send(bus, cmd);
    counter = static_cast<std::uint8_t>(counter % 240 + 1);
    sync.sync_counter = counter;
    send(bus, sync);
    if (tick % 100 == 0) std::printf("t %.2f s  state %04x  q %+.4f rad\n", t, statusword, q);
    std::this_thread::sleep_until(start + std::chrono::milliseconds(tick + 1));
  }
  Message off;
  off.kind = MessageKind::kJointCommand;
  off.node = static_cast<std::uint8_t>(node);
  off.controlword = kCwDisableVoltage;
  send(bus, off);
  send(bus, sync);
  std::printf("stopped (%s); drive disabled. start %+.4f rad, last %+.4f rad\n", why, q0, q);
  return std::string(why) == "done" ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  if (cmd == "decode") return decode_file(argv[2]);
  if (cmd == "scan") return scan(argv[2]);
  if (cmd == "load") return load(argv[2], argc > 3 ? std::atof(argv[3]) : 1e9);
  if (cmd == "sdo-read" && argc == 6) {
    SocketCanBus bus;
    if (!open_bus(bus, argv[2])) return 1;
    SdoPayload r;
    if (!sdo(bus, static_cast<int>(number(argv[3])),
             {0x40, static_cast<std::uint16_t>(number(argv[4])),
              static_cast<std::uint8_t>(number(argv[5])), 0},
             r)) {
      std::fprintf(stderr, "pact_can_tool: no SDO answer\n");
      return 1;
    }
    if (r.command == 0x80) {
      std::printf("abort 0x%08x\n", r.value);
      return 1;
    }
    std::printf("0x%08x (%u)\n", r.value, r.value);
    return 0;
  }
  if (cmd == "sdo-write" && argc == 7) {
    SocketCanBus bus;
    if (!open_bus(bus, argv[2])) return 1;
    SdoPayload r;
    if (!sdo(bus, static_cast<int>(number(argv[3])),
             {0x23, static_cast<std::uint16_t>(number(argv[4])),
              static_cast<std::uint8_t>(number(argv[5])),
              static_cast<std::uint32_t>(number(argv[6]))},
             r) ||
        r.command != 0x60) {
      std::fprintf(stderr, "pact_can_tool: the write was not acknowledged (0x%02x 0x%08x)\n",
                   r.command, r.value);
      return 1;
    }
    std::printf("written\n");
    return 0;
  }
  if (cmd == "enable" && argc >= 5) {
    bool torque = false, have = false;
    double target = 0.0, seconds = 1.0;
    for (int i = 4; i + 1 < argc; i += 2) {
      const std::string a = argv[i];
      if (a == "--torque" || a == "--position") {
        torque = a == "--torque";
        target = std::atof(argv[i + 1]);
        have = true;
      } else if (a == "--seconds") {
        seconds = std::atof(argv[i + 1]);
      }
    }
    if (!have) return usage();
    return enable(argv[2], static_cast<int>(number(argv[3])), torque, target, seconds);
  }
  return usage();
}
