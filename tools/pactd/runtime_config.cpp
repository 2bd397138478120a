#include "runtime_config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace pact::daemon {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_double(std::string_view v, double lo, double hi, double& out) {
  const std::string s(v);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(d) || d < lo || d > hi) {
    return false;
  }
  out = d;
  return true;
}

bool parse_int(std::string_view v, long lo, long hi, long& out) {
  const std::string s(v);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size() || n < lo || n > hi) return false;
  out = n;
  return true;
}

bool parse_bool(std::string_view v, bool& out) {
  if (v == "true" || v == "yes" || v == "on" || v == "1") {
    out = true;
  } else if (v == "false" || v == "no" || v == "off" || v == "0") {
    out = false;
  } else {
    return false;
  }
  return true;
}

bool one_of(std::string_view v, std::initializer_list<std::string_view> allowed) {
  for (std::string_view a : allowed) {
    if (v == a) return true;
  }
  return false;
}

// Applies one key; returns an empty string, or what is wrong with the value.
std::string apply(std::string_view key, std::string_view v, RuntimeConfig& c) {
  long n = 0;
  double d = 0.0;
  if (key == "backend") {
    if (v == "sim") {
      c.backend = BackendKind::kSim;
    } else if (v == "socketcan") {
      c.backend = BackendKind::kSocketCan;
    } else {
      return "expected sim or socketcan, got '" + std::string(v) + "'";
    }
  } else if (key == "period_s") {
    if (!parse_double(v, 1e-5, 1.0, d)) return "expected a period in s, 1e-5..1";
    c.period_s = d;
  } else if (key == "overrun.max_consecutive") {
    if (!parse_int(v, 0, 1000000, n)) return "expected an integer 0..1000000 (0: never a fault)";
    c.max_consecutive_overruns = static_cast<std::uint32_t>(n);
  } else if (key == "rt.priority") {
    if (!parse_int(v, 0, 99, n)) return "expected an integer 0..99 (0: no SCHED_FIFO)";
    c.realtime.priority = static_cast<int>(n);
  } else if (key == "rt.cpu") {
    if (!parse_int(v, -1, 1023, n)) return "expected a CPU number, or -1 for no pinning";
    c.realtime.cpu = static_cast<int>(n);
  } else if (key == "rt.lock_memory") {
    if (!parse_bool(v, c.realtime.lock_memory)) return "expected true or false";
  } else if (key == "rt.prefault_stack_bytes") {
    if (!parse_int(v, 0, 64L << 20, n)) return "expected a byte count 0..67108864";
    c.realtime.prefault_stack_bytes = static_cast<std::uint32_t>(n);
  } else if (key == "controller.mode") {
    if (!one_of(v, {"partner_aware", "cancel", "robot_only"})) {
      return "expected partner_aware, cancel or robot_only, got '" + std::string(v) + "'";
    }
    c.controller_mode = std::string(v);
  } else if (key == "controller.standing_tasks") {
    if (!parse_bool(v, c.standing_tasks)) return "expected true or false";
  } else if (key == "controller.force_filter_s") {
    if (!parse_double(v, 0.0, 1.0, d))
      return "expected a time constant in s, 0..1 (0: single samples)";
    c.force_filter_s = d;
  } else if (key == "run.autostart") {
    if (!parse_bool(v, c.autostart)) return "expected true or false";
  } else if (key == "run.duration_s") {
    if (!parse_double(v, 0.0, 1e7, d)) return "expected a duration in s, >= 0 (0: until shutdown)";
    c.duration_s = d;
  } else if (key == "log.path") {
    c.log_path = std::string(v);
  } else if (key == "log.decimation") {
    if (!parse_int(v, 1, 1000000, n)) return "expected an integer >= 1";
    c.log_decimation = static_cast<std::uint32_t>(n);
  } else if (key == "operator.socket") {
    if (v.size() >= 108) return "a Unix socket path is at most 107 bytes";
    c.operator_socket = std::string(v);
  } else if (key == "sim.partner") {
    if (!one_of(v, {"helping", "passive", "opposing"})) {
      return "expected helping, passive or opposing, got '" + std::string(v) + "'";
    }
    c.sim.partner = std::string(v);
  } else if (key == "sim.mass_error") {
    if (!parse_double(v, 0.0, 0.5, d)) return "expected a fraction 0..0.5";
    c.sim.mass_error = d;
  } else if (key == "sim.noise") {
    if (!parse_bool(v, c.sim.noise)) return "expected true or false";
  } else if (key == "sim.one_tick_delay") {
    if (!parse_bool(v, c.sim.one_tick_delay)) return "expected true or false";
  } else if (key == "sim.stepper") {
    if (!one_of(v, {"exact", "quick"})) {
      return "expected exact or quick, got '" + std::string(v) + "'";
    }
    c.sim.stepper = std::string(v);
  } else if (key == "sim.substeps") {
    if (!parse_int(v, 1, 64, n)) return "expected an integer 1..64 (physics steps per tick)";
    c.sim.substeps = static_cast<int>(n);
  } else if (key == "sim.solver_iterations") {
    if (!parse_int(v, 1, 10000, n)) return "expected an integer 1..10000 (QuickStep sweeps)";
    c.sim.solver_iterations = static_cast<int>(n);
  } else if (key == "sim.lockstep") {
    if (!parse_bool(v, c.sim.lockstep)) return "expected true or false";
  } else if (key == "can.map") {
    c.can.map_path = std::string(v);
  } else if (key == "can.calibration") {
    c.can.calibration_path = std::string(v);
  } else if (key == "can.lost_after_ticks") {
    if (!parse_int(v, 1, 1000, n)) return "expected an integer 1..1000";
    c.can.lost_after_ticks = static_cast<std::uint32_t>(n);
  } else if (key == "can.lockstep") {
    if (!parse_bool(v, c.can.lockstep)) return "expected true or false";
  } else if (key == "can.sdo_setup") {
    if (!parse_bool(v, c.can.sdo_setup)) return "expected true or false";
  } else if (key == "can.max_load") {
    if (!parse_double(v, 0.05, 1.0, d)) return "expected a fraction 0.05..1";
    c.can.max_load = d;
  } else {
    return "unknown key";
  }
  return {};
}

}  // namespace

bool parse_runtime_config(std::string_view text, std::string_view file_name, RuntimeConfig& config,
                          ConfigError& error) {
  int line_no = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    const std::string_view key = trim(line.substr(0, eq));
    const std::string prefix = std::string(file_name) + ":" + std::to_string(line_no) + ": ";
    if (eq == std::string_view::npos || key.empty()) {
      error = {line_no, std::string(key),
               prefix + "expected 'key = value', got '" + std::string(line) + "'"};
      return false;
    }
    const std::string_view value = trim(line.substr(eq + 1));
    const std::string what = apply(key, value, config);
    if (!what.empty()) {
      error = {line_no, std::string(key), prefix + "key '" + std::string(key) + "': " + what};
      return false;
    }
  }
  return true;
}

const char* runtime_config_keys() {
  return "  backend = sim | socketcan          the HAL backend\n"
         "  period_s = 0.001                   tick period (s)\n"
         "  overrun.max_consecutive = 10       this many overruns in a row is a fault (0: never)\n"
         "  rt.priority = 0                    SCHED_FIFO priority 1..99 (0: not real-time)\n"
         "  rt.cpu = -1                        pin the loop thread to a CPU (-1: no)\n"
         "  rt.lock_memory = true              mlockall(MCL_CURRENT | MCL_FUTURE)\n"
         "  rt.prefault_stack_bytes = 262144   stack touched at start\n"
         "  controller.mode = partner_aware    partner_aware | cancel | robot_only\n"
         "  controller.standing_tasks = true   momentum observer, base orientation and posture "
         "after the lift\n"
         "  controller.force_filter_s =        state changes on forces low-passed this long (s)\n"
         "                                     unset: the experiment's; 0: single samples\n"
         "  run.autostart = false              enable control at once (else: operator start)\n"
         "  run.duration_s = 0                 stop after this long (0: until shutdown)\n"
         "  log.path =                         binary log file (empty: no log)\n"
         "  log.decimation = 1                 log every n-th tick\n"
         "  operator.socket = /tmp/pact.sock   operator Unix socket (empty: none)\n"
         "  sim.partner = helping              helping | passive | opposing\n"
         "  sim.mass_error = 0                 plant-side link mass error (fraction)\n"
         "  sim.noise = false                  sensor noise and bias\n"
         "  sim.one_tick_delay = true          sensors one tick old, as over CAN\n"
         "  sim.stepper = exact                exact (dWorldStep) | quick (dWorldQuickStep)\n"
         "  sim.substeps = 1                   physics steps per tick, 1..64\n"
         "  sim.solver_iterations = 40         QuickStep's sweeps per step, 1..10000\n"
         "  sim.lockstep = true                the plant's clock, as fast as it computes (false: "
         "paced at the loop's rate, for a plant that keeps up)\n"
         "  can.map =                          the CAN bus map (backend = socketcan)\n"
         "  can.lost_after_ticks = 2           ticks without a device's PDO before it is lost\n"
         "  can.max_load = 0.70                refuse a bus map above this load on any bus\n"
         "  can.lockstep = false               time from the boards' answers (slow emulators)\n"
         "  can.sdo_setup = true               check and configure every node by SDO at start\n"
         "  can.calibration =                  joint encoder offsets, written by SDO at start\n";
}

}  // namespace pact::daemon
