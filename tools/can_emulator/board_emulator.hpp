// Every joint board, force/torque sensor and IMU of both robots, played on CAN buses with the
// ODE plant behind them: the hardware-in-the-loop rehearsal for the unchanged firmware. Each
// joint runs the CiA 402 drive state machine with an RPDO watchdog (a few SYNCs without a
// command: quick stop, as real drives do). On every tick's SYNC (once it has arrived on every
// bus) the boards apply their commands, the plant steps one period, and every device answers
// with its PDOs. Fault injection: silence a node, corrupt frames, delay replies, raise an EMCY,
// force a bus-off (and its restart).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "pact/sim/plant.hpp"
#include "pact/socketcan/bus_map.hpp"
#include "pact/socketcan/calibration.hpp"
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/socketcan_bus.hpp"

namespace pact::emulator {

struct FaultInjection {
  // Each at a time in s of plant time (< 0: never).
  double silence_at_s = -1.0;    // this node stops answering (PDOs, heartbeat) for good
  int silence_device = -1;       // index into the bus map's devices
  double corrupt_from_s = -1.0;  // from then on every corrupt_every-th frame gets a bad DLC
  int corrupt_every = 0;
  int corrupt_bus = -1;        // counting only this bus's frames (-1: every bus's)
  double delay_from_s = -1.0;  // from then on replies wait this long after the SYNC (wall
  int delay_us = 0;            // time, every board: the emulator sleeps)
  double late_from_s = -1.0;   // from then on this board's replies go out late_by_syncs SYNCs
  int late_device = -1;        // late (plant time: in lockstep, a wall-time delay means nothing)
  int late_by_syncs = 0;
  // At start (SDO): this board reports another protocol version (0x1018:3) or PDO layout.
  int wrong_version_device = -1;
  int wrong_layout_device = -1;
  int sdo_silent_device = -1;  // this board never answers an SDO (its PDOs run once started)
  double emcy_at_s = -1.0;     // the device raises this EMCY code and enters fault
  int emcy_device = -1;
  std::uint16_t emcy_code = 0x4310;  // over-temperature
  double bus_off_at_s = -1.0;        // an error frame: bus-off on this bus ...
  int bus_off_bus = -1;
  double bus_off_for_s = 0.2;  // ... then restarted (CAN_ERR_RESTARTED) after this long
};

struct EmulatorSettings {
  double period_s = 0.001;      // one SYNC per firmware tick
  double plant_step_s = 0.001;  // the plant steps period_s / plant_step_s times per SYNC
  int rpdo_watchdog_syncs = 5;  // SYNCs without an RPDO before quick stop
  int heartbeat_every_syncs = 100;
  int rcvbuf_bytes = 1 << 20;
  // The calibration each joint board needs (0x2004): its encoder reads the true angle less this,
  // plus the offset written to it. Bench boards are rarely zeroed; nothing listed: zeroed.
  socketcan::JointCalibration encoder_calibration_needed;
};

struct EmulatorCounters {
  std::uint64_t syncs = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_corrupted = 0;
  std::uint64_t watchdog_quick_stops = 0;
  std::uint64_t malformed_received = 0;
  std::uint64_t sdo_requests = 0;
};

// What the master wrote into one joint board's object dictionary (by SDO), as the board uses it.
struct BoardObjects {
  double torque_limit_Nm = 0.0;  // 0x2003 (0: none written; the board then has no limit)
  double position_min_rad = 0.0, position_max_rad = 0.0;       // 0x607D:1,2 (equal: none)
  int rpdo_watchdog_syncs = 0;                                 // 0x2005
  double position_kp_Nm_rad = 0.0, position_kd_Nms_rad = 0.0;  // 0x2001, 0x2002 (stored)
  double calibration_offset_rad = 0.0;                         // 0x2004, added to the encoder
};

class BoardEmulator {
 public:
  BoardEmulator(const socketcan::BusMap& map, sim::Plant& plant, const EmulatorSettings& settings,
                const FaultInjection& faults);
  ~BoardEmulator();

  bool open(std::string& error);
  // Serves until `stop` is set (polling the buses; sleeps briefly when idle).
  void run(const std::atomic<bool>& stop);
  // One pass over the buses: handles what arrived, and a whole tick if every bus has its
  // SYNC. Returns true if a tick was served.
  bool poll();
  // Blocks until a frame arrives on some bus, at most timeout_ms (instead of spinning).
  void wait_for_frames(int timeout_ms);

  const EmulatorCounters& counters() const noexcept { return counters_; }
  double plant_time_s() const noexcept;
  // The objects of the map's device `index` (for tests: what the master configured).
  BoardObjects objects(int index) const;

 private:
  void answer(sim::Agent agent, int joints);
  void idle_heartbeats();
  void send(int bus, const socketcan::Message& m);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  EmulatorCounters counters_;
};

}  // namespace pact::emulator
