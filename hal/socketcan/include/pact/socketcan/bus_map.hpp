// Where every device is: a config file maps each joint, wrench sensor and IMU of both agents to
// a (bus, node id), and names each bus's interface and bit rate. parse_bus_map() is pure (text
// in, map or an error naming file, line and key out); check_bus_load() refuses a map that
// would load any bus beyond the limit at the tick rate, and says which bus and why.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "pact/socketcan/canopen.hpp"

namespace pact::socketcan {

inline constexpr int kMaxBuses = 32;
inline constexpr int kMaxDevices = 128;  // both agents' joints, wrench sites and IMUs
inline constexpr int kMaxAgentJoints = 64;

enum class AgentId : std::uint8_t { kRobot, kPartner };

struct BusSpec {
  std::string name;       // as devices refer to it
  std::string interface;  // can0, vcan3, ...
  std::uint32_t bitrate_bit_s = 1'000'000;
};

struct DeviceSpec {
  DeviceKind kind = DeviceKind::kNone;
  AgentId agent = AgentId::kRobot;
  int index = 0;  // joint index, hal::WrenchSite, or 0 for the IMU
  int bus = 0;    // into BusMap::buses
  std::uint8_t node = 0;
};

struct BusMap {
  std::array<BusSpec, kMaxBuses> buses;
  int bus_count = 0;
  std::array<DeviceSpec, kMaxDevices> devices;
  int device_count = 0;
};

// Names the parser resolves devices against (the generated model's joint names).
struct DeviceNames {
  const char* const* joint_names = nullptr;
  int joint_count = 0;
};

struct BusMapError {
  int line = 0;
  std::string message;  // "<file>:<line>: ..."
};

bool parse_bus_map(std::string_view text, std::string_view file_name, const DeviceNames& names,
                   BusMap& map, BusMapError& error);

// Reads `path` and parses it; false with `error` naming the file (and line) and the problem.
bool load_bus_map(const std::string& path, const DeviceNames& names, BusMap& map,
                  std::string& error);

// Frames on each bus per tick and the load they make, worst-case bit stuffing.
struct BusLoad {
  double frames_per_tick = 0.0;
  double bits_per_tick = 0.0;
  double load = 0.0;  // fraction of the bus's capacity
};

// Bits of a classic CAN data frame with an 11-bit id and `bytes` data bytes, worst-case
// stuffing (SOF to intermission).
int frame_bits(int bytes);

std::array<BusLoad, kMaxBuses> bus_loads(const BusMap& map, double period_s);

// False with `error` naming the first bus over `max_load` (e.g. 0.70), its load and devices.
bool check_bus_load(const BusMap& map, double period_s, double max_load, std::string& error);

}  // namespace pact::socketcan
