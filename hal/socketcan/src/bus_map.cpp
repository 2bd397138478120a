#include "pact/socketcan/bus_map.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "text_fields.hpp"

namespace pact::socketcan {

namespace {

using detail::split;

// The cyclic frames a device puts on its bus per tick (docs/can-protocol.md).
double frames_per_tick(DeviceKind k) {
  switch (k) {
    case DeviceKind::kJoint:
      return 2.0 + 0.1;  // TPDO1 + RPDO1 every SYNC, TPDO2 every 10th
    case DeviceKind::kWrench:
      return 2.0;  // TPDO1 + TPDO2
    case DeviceKind::kImu:
      return 3.0;  // TPDO1..3
    default:
      return 0.0;
  }
}

bool parse_uint(std::string_view v, long lo, long hi, long& out) {
  const std::string s(v);
  char* end = nullptr;
  const long n = std::strtol(s.c_str(), &end, 0);  // decimal or 0x hex
  if (s.empty() || end != s.c_str() + s.size() || n < lo || n > hi) return false;
  out = n;
  return true;
}

constexpr const char* kSiteNames[] = {"l_hand", "r_hand",      "l_foot",
                                      "r_foot", "l_upper_leg", "r_upper_leg"};

}  // namespace

int frame_bits(int bytes) {
  // 1 SOF + 11 id + RTR + IDE + r0 + 4 DLC + 8n data + 15 CRC = 34 + 8n bits can be stuffed
  // (one bit per 4 in the worst case after the first), then CRC delimiter, ACK slot and
  // delimiter, 7 EOF and 3 intermission.
  const int stuffable = 34 + 8 * bytes;
  return stuffable + (stuffable - 1) / 4 + 13;
}

bool parse_bus_map(std::string_view text, std::string_view file_name, const DeviceNames& names,
                   BusMap& map, BusMapError& error) {
  map = BusMap{};
  int line_no = 0;
  std::array<std::array<bool, 128>, kMaxBuses> used{};
  std::array<std::array<bool, kMaxAgentJoints>, 2> joint_seen{};
  std::array<std::array<bool, 6>, 2> site_seen{};
  std::array<bool, 2> imu_seen{};
  std::string_view line;
  while (detail::next_content_line(text, line_no, line)) {
    const std::string at = std::string(file_name) + ":" + std::to_string(line_no) + ": ";
    auto fail = [&](const std::string& what) {
      error = {line_no, at + what};
      return false;
    };
    std::string_view w[6];
    const int n = split(line, w);
    if (w[0] == "bus") {
      long rate = 0;
      if (n != 4) return fail("expected 'bus <name> <interface> <bitrate_bit_s>'");
      if (!parse_uint(w[3], 10'000, 1'000'000, rate)) {
        return fail("bus '" + std::string(w[1]) + "': bit rate must be 10000..1000000 bit/s");
      }
      for (int b = 0; b < map.bus_count; ++b) {
        if (map.buses[b].name == w[1]) return fail("bus '" + std::string(w[1]) + "' defined twice");
      }
      if (map.bus_count == kMaxBuses) return fail("more than 32 buses");
      map.buses[map.bus_count++] = {std::string(w[1]), std::string(w[2]),
                                    static_cast<std::uint32_t>(rate)};
      continue;
    }
    // joint <agent> <name> <bus> <node> | wrench <agent> <site> <bus> <node> | imu <agent> <bus>
    // <node>
    const bool is_imu = w[0] == "imu";
    if (w[0] != "joint" && w[0] != "wrench" && !is_imu) {
      return fail("unknown entry '" + std::string(w[0]) + "' (bus, joint, wrench or imu)");
    }
    if (n != (is_imu ? 4 : 5)) {
      return fail(is_imu
                      ? "expected 'imu <robot|partner> <bus> <node>'"
                      : "expected '" + std::string(w[0]) + " <robot|partner> <name> <bus> <node>'");
    }
    DeviceSpec d;
    if (w[1] == "robot") {
      d.agent = AgentId::kRobot;
    } else if (w[1] == "partner") {
      d.agent = AgentId::kPartner;
    } else {
      return fail("agent '" + std::string(w[1]) + "': expected robot or partner");
    }
    const int a = static_cast<int>(d.agent);
    const std::string_view bus_name = w[is_imu ? 2 : 3], node_text = w[is_imu ? 3 : 4];
    d.bus = -1;
    for (int b = 0; b < map.bus_count; ++b) {
      if (map.buses[b].name == bus_name) d.bus = b;
    }
    if (d.bus < 0)
      return fail("bus '" + std::string(bus_name) + "' is not defined (above this line)");
    long node = 0;
    if (w[0] == "joint") {
      d.kind = DeviceKind::kJoint;
      d.index = -1;
      for (int j = 0; j < names.joint_count; ++j) {
        if (w[2] == names.joint_names[j]) d.index = j;
      }
      if (d.index < 0) return fail("joint '" + std::string(w[2]) + "' is not in the model");
      if (joint_seen[a][d.index]) return fail("joint '" + std::string(w[2]) + "' mapped twice");
      joint_seen[a][d.index] = true;
      if (!parse_uint(node_text, kFirstJointNode, kLastJointNode, node)) {
        return fail("joint '" + std::string(w[2]) + "': node id must be 1..63 (0x01..0x3F)");
      }
    } else if (w[0] == "wrench") {
      d.kind = DeviceKind::kWrench;
      d.index = -1;
      for (int s = 0; s < 6; ++s) {
        if (w[2] == kSiteNames[s]) d.index = s;
      }
      if (d.index < 0) {
        return fail("wrench site '" + std::string(w[2]) +
                    "': expected l_hand, r_hand, l_foot, r_foot, l_upper_leg or r_upper_leg");
      }
      if (site_seen[a][d.index]) return fail("wrench '" + std::string(w[2]) + "' mapped twice");
      site_seen[a][d.index] = true;
      if (!parse_uint(node_text, kFirstWrenchNode, kLastWrenchNode, node)) {
        return fail("wrench '" + std::string(w[2]) + "': node id must be 64..95 (0x40..0x5F)");
      }
    } else {
      d.kind = DeviceKind::kImu;
      if (imu_seen[a]) return fail("imu of the " + std::string(w[1]) + " mapped twice");
      imu_seen[a] = true;
      if (!parse_uint(node_text, kFirstImuNode, kLastImuNode, node)) {
        return fail("imu: node id must be 96..111 (0x60..0x6F)");
      }
    }
    d.node = static_cast<std::uint8_t>(node);
    if (used[d.bus][d.node]) {
      return fail("node " + std::to_string(node) + " is already used on bus '" +
                  map.buses[d.bus].name + "'");
    }
    used[d.bus][d.node] = true;
    if (map.device_count == kMaxDevices) return fail("more than 128 devices");
    map.devices[map.device_count++] = d;
  }
  return true;
}

bool load_bus_map(const std::string& path, const DeviceNames& names, BusMap& map,
                  std::string& error) {
  std::string text;
  if (!detail::read_text_file(path, text)) {
    error = path + ": cannot open the bus map";
    return false;
  }
  BusMapError e;
  if (!parse_bus_map(text, path, names, map, e)) {
    error = e.message;
    return false;
  }
  return true;
}

std::array<BusLoad, kMaxBuses> bus_loads(const BusMap& map, double period_s) {
  std::array<BusLoad, kMaxBuses> loads{};
  for (int i = 0; i < map.device_count; ++i) {
    const DeviceSpec& d = map.devices[i];
    const double f = frames_per_tick(d.kind);
    loads[d.bus].frames_per_tick += f;
    loads[d.bus].bits_per_tick += f * frame_bits(8);
  }
  for (int b = 0; b < map.bus_count; ++b) {
    BusLoad& l = loads[b];
    if (l.frames_per_tick > 0.0) {
      l.frames_per_tick += 1.0;  // the SYNC
      l.bits_per_tick += frame_bits(1);
    }
    l.load = l.bits_per_tick / (map.buses[b].bitrate_bit_s * period_s);
  }
  return loads;
}

bool check_bus_load(const BusMap& map, double period_s, double max_load, std::string& error) {
  const auto loads = bus_loads(map, period_s);
  for (int b = 0; b < map.bus_count; ++b) {
    if (loads[b].load <= max_load) continue;
    int joints = 0, wrenches = 0, imus = 0;
    for (int i = 0; i < map.device_count; ++i) {
      if (map.devices[i].bus != b) continue;
      joints += map.devices[i].kind == DeviceKind::kJoint;
      wrenches += map.devices[i].kind == DeviceKind::kWrench;
      imus += map.devices[i].kind == DeviceKind::kImu;
    }
    char buf[400];
    std::snprintf(buf, sizeof(buf),
                  "bus '%s' (%s, %u bit/s) would be %.0f %% loaded at %.0f Hz, above the %.0f %% "
                  "limit: %.1f frames (%.0f bits) per tick from %d joints, %d wrench sensors, %d "
                  "IMUs and the SYNC; move devices to another bus",
                  map.buses[b].name.c_str(), map.buses[b].interface.c_str(),
                  map.buses[b].bitrate_bit_s, 100.0 * loads[b].load, 1.0 / period_s,
                  100.0 * max_load, loads[b].frames_per_tick, loads[b].bits_per_tick, joints,
                  wrenches, imus);
    error = buf;
    return false;
  }
  return true;
}

}  // namespace pact::socketcan
