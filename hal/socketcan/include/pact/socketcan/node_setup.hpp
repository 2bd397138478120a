// The configuration of every node at start, by expedited SDO, before the real-time loop: each
// device's protocol version (0x1018:3) and PDO layout signature (0x2100) are read and checked,
// then each joint board gets its limits written (torque limit, position limits, RPDO watchdog).
// A node that does not answer (after retries), reports another version or layout, or refuses a
// write stops the start, with an error naming the bus, the node and the object. All nodes are
// asked at once (one request outstanding per node), so a step costs one round trip, not one per
// node. Allocates and blocks: start-up only, never in the tick.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "pact/socketcan/bus_map.hpp"
#include "pact/socketcan/socketcan_bus.hpp"

namespace pact::socketcan {

// What one joint board is told at start (0x2003, 0x607D, 0x2001, 0x2002, 0x2004; 0x2005 is per
// bus).
struct JointBoardLimits {
  double torque_limit_Nm = 0.0;  // <= 0: not written
  double position_min_rad = 0.0;
  double position_max_rad = 0.0;  // min >= max: not written
  // The board's position loop (cyclic synchronous position): <= 0: not written, the board
  // keeps its own.
  double position_kp_Nm_rad = 0.0;
  double position_kd_Nm_s_rad = 0.0;
  // The encoder's calibration offset (0x2004, calibration.hpp): written only if given.
  bool write_calibration = false;
  double calibration_offset_rad = 0.0;
};

struct NodeSetup {
  bool enabled = true;          // false: no SDO at start (boards configured otherwise)
  double timeout_s = 0.2;       // per attempt, wall time
  int attempts = 3;             // per object, before the node is declared silent
  int rpdo_watchdog_syncs = 5;  // 0x2005; 0: not written
  std::array<JointBoardLimits, kMaxAgentJoints> robot_joints{};
  std::array<JointBoardLimits, kMaxAgentJoints> partner_joints{};
};

// Runs the whole setup over the map's buses (already open). False with `error` set, e.g.
//   bus 'bus3' (vcan3) node 0x02 (joint 14 of the robot): object 0x2100:0 (PDO layout)
//   reads 0x50410002, expected 0x50410001
bool setup_nodes(SocketCanBus* buses, const BusMap& map, const NodeSetup& setup,
                 std::string& error);

// "bus 'bus3' (vcan3) node 0x02 (joint 14 of the robot)", for messages.
std::string describe_node(const BusMap& map, const DeviceSpec& device);

}  // namespace pact::socketcan
