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
#include "pact/socketcan/messages.hpp"
#include "pact/socketcan/socketcan_bus.hpp"

namespace pact::emulator {

struct FaultInjection {
  // Each at a time in s of plant time (< 0: never).
  double silence_at_s = -1.0;    // this node stops answering (PDOs, heartbeat) for good
  int silence_device = -1;       // index into the bus map's devices
  double corrupt_from_s = -1.0;  // from then on every corrupt_every-th frame gets a bad DLC
  int corrupt_every = 0;
  double delay_from_s = -1.0;  // from then on replies wait this long after the SYNC
  int delay_us = 0;
  double emcy_at_s = -1.0;  // the device raises this EMCY code and enters fault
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
};

struct EmulatorCounters {
  std::uint64_t syncs = 0;
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_corrupted = 0;
  std::uint64_t watchdog_quick_stops = 0;
  std::uint64_t malformed_received = 0;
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

  const EmulatorCounters& counters() const noexcept { return counters_; }
  double plant_time_s() const noexcept;

 private:
  void answer(sim::Agent agent, int joints);
  void send(int bus, const socketcan::Message& m);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  EmulatorCounters counters_;
};

}  // namespace pact::emulator
