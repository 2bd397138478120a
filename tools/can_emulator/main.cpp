// pact_can_emulator: every board of both robots on CAN, backed by the ODE plant.
//   pact_can_emulator --map FILE [--period S] [--duration S] [fault injection...]
//   pact_can_emulator --print-map [--period S] [--prefix vcan]   (the experiment's bus map)
// Fault injection (times in s of plant time):
//   --silence DEVICE@T  --emcy DEVICE@T[:CODE]  --bus-off BUS@T[:FOR]  --corrupt N@T[:BUS]
//   --delay US@T  --late DEVICE@T:SYNCS  --wrong-version DEVICE  --wrong-layout DEVICE
//   (DEVICE: index in the map's device lines; BUS: index of its bus lines)
// Bench boards: --uncalibrated FILE   the joint boards' encoders need the offsets of FILE (the
//   format of pactd's can.calibration) and read off by them until the master writes them
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "board_emulator.hpp"
#include "experiment_bus_map.hpp"
#include "pact/sim/plant.hpp"
#include "pact_icub_algorithms.hpp"
#include "sim_experiment.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop = true;
}

bool parse_at(const std::string& v, double& a, double& at, double* extra) {
  const std::size_t p = v.find('@');
  if (p == std::string::npos) return false;
  char* end = nullptr;
  a = std::strtod(v.c_str(), &end);
  if (end != v.c_str() + p) return false;
  const std::string rest = v.substr(p + 1);
  const std::size_t q = rest.find(':');
  at = std::strtod(rest.substr(0, q).c_str(), &end);
  if (extra && q != std::string::npos) *extra = std::strtod(rest.substr(q + 1).c_str(), nullptr);
  return at >= 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pact;
  std::string map_path, prefix = "vcan", uncalibrated_path;
  double period_s = 0.001, duration_s = 0.0;
  bool print_map = false;
  emulator::FaultInjection faults;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    double x = 0.0, at = 0.0, extra = -1.0;
    if (a == "--map") {
      map_path = value();
    } else if (a == "--uncalibrated") {
      uncalibrated_path = value();
    } else if (a == "--print-map") {
      print_map = true;
    } else if (a == "--prefix") {
      prefix = value();
    } else if (a == "--period") {
      period_s = std::atof(value().c_str());
    } else if (a == "--duration") {
      duration_s = std::atof(value().c_str());
    } else if (a == "--silence" && parse_at(value(), x, at, nullptr)) {
      faults.silence_device = static_cast<int>(x);
      faults.silence_at_s = at;
    } else if (a == "--emcy" && parse_at(value(), x, at, &extra)) {
      faults.emcy_device = static_cast<int>(x);
      faults.emcy_at_s = at;
      if (extra >= 0) faults.emcy_code = static_cast<std::uint16_t>(extra);
    } else if (a == "--bus-off" && parse_at(value(), x, at, &extra)) {
      faults.bus_off_bus = static_cast<int>(x);
      faults.bus_off_at_s = at;
      if (extra > 0) faults.bus_off_for_s = extra;
    } else if (a == "--corrupt" && parse_at(value(), x, at, &extra)) {
      faults.corrupt_every = static_cast<int>(x);
      faults.corrupt_from_s = at;
      if (extra >= 0) faults.corrupt_bus = static_cast<int>(extra);
    } else if (a == "--late" && parse_at(value(), x, at, &extra) && extra >= 1) {
      faults.late_device = static_cast<int>(x);
      faults.late_from_s = at;
      faults.late_by_syncs = static_cast<int>(extra);
    } else if (a == "--wrong-version" && i + 1 < argc) {
      faults.wrong_version_device = std::atoi(value().c_str());
    } else if (a == "--wrong-layout" && i + 1 < argc) {
      faults.wrong_layout_device = std::atoi(value().c_str());
    } else if (a == "--delay" && parse_at(value(), x, at, nullptr)) {
      faults.delay_us = static_cast<int>(x);
      faults.delay_from_s = at;
    } else {
      std::fprintf(stderr, "pact_can_emulator: bad argument '%s' (see the header of main.cpp)\n",
                   a.c_str());
      return 2;
    }
  }
  if (!(period_s >= 1e-4 && period_s <= 0.1)) {
    std::fprintf(stderr, "pact_can_emulator: --period must be 1e-4..0.1 s\n");
    return 2;
  }
  if (print_map) {
    int buses = 0;
    std::fputs(emulator::experiment_bus_map(period_s, 0.7, prefix, buses).c_str(), stdout);
    return 0;
  }
  socketcan::BusMap map;
  std::string map_error;
  const socketcan::DeviceNames names{model::pact_icub::kJointNames.data(),
                                     model::pact_icub::kNumJoints};
  if (!socketcan::load_bus_map(map_path, names, map, map_error)) {
    std::fprintf(stderr, "pact_can_emulator: %s\n", map_error.c_str());
    return 2;
  }
  emulator::EmulatorSettings s;
  if (!uncalibrated_path.empty() &&
      !socketcan::load_calibration(uncalibrated_path, names, s.encoder_calibration_needed,
                                   map_error)) {
    std::fprintf(stderr, "pact_can_emulator: --uncalibrated: %s\n", map_error.c_str());
    return 2;
  }
  // The boards answer every SYNC in real time, and the CAN bus delays the samples itself: the
  // plant is the bench that keeps up at 1 kHz (QuickStep, fresh samples), not the converged
  // one (1 ms of computing per tick on a 2-core host). What runs here is the CAN path and the
  // faults; the controller's verdicts come from the converged bench (docs/simulation.md).
  demo::ExperimentOptions bench;
  bench.plant = sim::PlantConfig::unconverged_quickstep40();
  demo::SimExperiment e = demo::make_sim_experiment(bench);
  sim::Plant plant(e.scene, e.plant);
  s.period_s = period_s;
  s.plant_step_s = e.plant.period_s;
  emulator::BoardEmulator boards(map, plant, s, faults);
  std::string open_error;
  if (!boards.open(open_error)) {
    std::fprintf(stderr, "pact_can_emulator: %s\n", open_error.c_str());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("pact_can_emulator: %d devices on %d buses, SYNC period %.1f ms\n", map.device_count,
              map.bus_count, period_s * 1e3);
  std::fflush(stdout);
  while (!g_stop.load()) {
    if (!boards.poll()) boards.wait_for_frames(1);
    if (duration_s > 0.0 && boards.plant_time_s() >= duration_s) break;
  }
  const auto& c = boards.counters();
  std::printf(
      "pact_can_emulator: %llu SYNCs served, %llu frames sent (%llu corrupted), %llu "
      "watchdog quick stops, %llu malformed received, plant time %.2f s\n",
      static_cast<unsigned long long>(c.syncs), static_cast<unsigned long long>(c.frames_sent),
      static_cast<unsigned long long>(c.frames_corrupted),
      static_cast<unsigned long long>(c.watchdog_quick_stops),
      static_cast<unsigned long long>(c.malformed_received), boards.plant_time_s());
  // The plant's truth, which no firmware sees: how the robot ends (for the sit-to-stand over CAN).
  const sim::ContactSummary robot = plant.contacts(sim::Agent::kRobot);
  const Eigen::Isometry3d base = plant.base_pose(sim::Agent::kRobot);
  std::printf(
      "pact_can_emulator: robot at the end: base tilt %.2f deg, CoM z %.4f m, ground contacts "
      "%d (on the feet %d), chair contacts %d (on the feet %d; %.1f N)\n",
      std::acos(std::clamp(base.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI,
      plant.center_of_mass_m(sim::Agent::kRobot).z(), robot.ground_contacts,
      robot.ground_contacts_feet, robot.chair_contacts, robot.chair_contacts_feet,
      robot.chair_force_magnitude_N);
  return 0;
}
