// The firmware executable as a function: pick the backend from the configuration, make the
// calling thread real-time, start the logger and the operator socket, run the fixed-rate loop
// until shutdown (or the configured duration), and report. pactd's main() and the `rt` tests
// call this.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/latency_histogram.hpp"
#include "runtime_config.hpp"

namespace pact::daemon {

// Called on the loop's thread around the loop proper (after every allocation of start-up).
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void loop_started() {}
  virtual void loop_finished() {}
  // Around the simulated hardware's physics step, when it runs on the loop's thread (the sim
  // backend, paced or in lockstep): that work stands for the joint boards', not the firmware's.
  virtual void physics_begin() noexcept {}
  virtual void physics_end() noexcept {}
};

// One CAN bus's counters at the end of a run (backend = socketcan).
struct BusReport {
  std::string name;
  std::uint64_t received = 0, malformed = 0, dropped = 0, late = 0, bus_off = 0, restarted = 0;
};

// A device that reported a fault word at some tick of the run (hal::DeviceFault bits, OR-ed).
struct DeviceFaultReport {
  std::string device;  // "bus 'bus3' (vcan3) node 0x02 (joint 14 of the robot)"
  int bus = 0;
  int node = 0;
  std::uint32_t faults_seen = 0;
};

struct RunReport {
  bool ok = false;                    // ran; false with `error` when it could not start
  std::string error;                  // what stopped it from starting
  std::vector<std::string> warnings;  // real-time settings the OS refused
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed_periods = 0;
  std::uint32_t faults = 0;  // latched at the end
  double backend_time_s = 0.0;
  double wall_time_s = 0.0;
  firmware::LatencyHistogram wake_latency;
  firmware::LatencyHistogram compute_time;  // wake-up to commands written (backend I/O included)
  firmware::LatencyHistogram control_time;  // the controller's tick alone
  std::uint64_t log_written = 0;
  std::uint64_t log_dropped = 0;
  std::vector<BusReport> buses;                  // backend = socketcan
  std::vector<DeviceFaultReport> device_faults;  // backend = socketcan
};

RunReport run_firmware(const daemon::RuntimeConfig& config, LoopObserver* observer = nullptr);

// Reads and parses a config file; false with a message naming the file (and line, and key).
bool load_runtime_config(const std::string& path, daemon::RuntimeConfig& config,
                         std::string& error);

// A multi-line human summary of a report.
std::string describe(const RunReport& report);

}  // namespace pact::daemon
