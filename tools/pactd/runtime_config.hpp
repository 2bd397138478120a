// The firmware executable's configuration: which HAL backend, the loop's rate and real-time
// settings, logging, the operator socket, and the backends' own keys. A plain `key = value`
// text, `#` comments; parse_runtime_config() is a pure function (no I/O), so it can be tested and
// fuzzed, and every error names the file, the line and the key.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace pact::daemon {

enum class BackendKind : std::uint8_t { kSim, kSocketCan };

struct RealtimeSettings {
  int priority = 0;         // SCHED_FIFO 1..99; 0: leave the scheduler alone
  int cpu = -1;             // pin the loop thread to this CPU; -1: don't
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE)
  std::uint32_t prefault_stack_bytes = 256 * 1024;  // touched once so the tick never faults it in
};

struct SimBackendSettings {
  std::string partner = "helping";  // helping, passive, opposing (allowed at init)
  double mass_error = 0.0;          // fraction, plant side
  bool noise = false;
  bool one_tick_delay = true;  // samples one tick old, as over a CAN bus
  // true: the plant's clock, as fast as it computes; false: paced by the wall clock, for a
  // plant setting that keeps up at the loop's rate (the converged default takes about 1 ms of
  // a 2-core host per tick, which paced would count as the firmware's overruns).
  bool lockstep = true;
  // The plant's solver (sim_hal's SolverConfig); empty or 0: the plant's converged default.
  std::string stepper;  // exact | quick (allowed at init)
  int substeps = 0;
  int solver_iterations = 0;
};

struct CanBackendConfig {
  std::string map_path;                // the bus map file (allowed at init)
  std::uint32_t lost_after_ticks = 2;  // reads without a device's cyclic frame: lost
  double max_load = 0.70;              // refuse a map that loads any bus beyond this
  bool lockstep = false;               // the boards own time (an emulator slower than real time)
  bool sdo_setup = true;               // check and configure every node by SDO at start
  std::string calibration_path;        // joint encoder offsets written at start (empty: none)
};

struct RuntimeConfig {
  BackendKind backend = BackendKind::kSim;
  double period_s = 0.001;
  std::uint32_t max_consecutive_overruns = 10;  // 0: overruns are counted, never a fault
  RealtimeSettings realtime;
  std::string controller_mode = "partner_aware";  // or cancel, robot_only (allowed at init)
  bool standing_tasks = true;  // the observer, base-orientation and posture tasks after the lift
  // The state machine's force filter time constant (s); < 0: the experiment's (0, single
  // samples, built with the simulation; the firmware's 50 ms without it).
  double force_filter_s = -1.0;
  bool autostart = false;                          // enable control at once (else: operator start)
  double duration_s = 0.0;                         // stop after this long; 0: until shutdown
  std::string log_path;                            // binary log; empty: no log
  std::uint32_t log_decimation = 1;                // log every n-th tick
  std::string operator_socket = "/tmp/pact.sock";  // empty: no operator socket
  SimBackendSettings sim;
  CanBackendConfig can;
};

struct ConfigError {
  int line = 0;  // 1-based; 0 for the whole file
  std::string key;
  std::string message;  // "<file>:<line>: key '<key>': <what is wrong>"
};

// Starts from `config` as given (defaults) and applies every line. Returns false on the first
// error, with `error` filled; `config` is then partly applied and must not be used.
bool parse_runtime_config(std::string_view text, std::string_view file_name, RuntimeConfig& config,
                          ConfigError& error);

// The keys the parser knows, one per line with its meaning, for --help and the docs.
const char* runtime_config_keys();

}  // namespace pact::daemon
