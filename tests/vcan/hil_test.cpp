// Hardware in the loop over vcan: the board emulator plays every board of both robots (ODE
// plant behind it) while the firmware's own run_firmware() drives them through the SocketCAN
// backend, in lockstep (the boards own time: this VM emulates the CPU and runs far slower than
// real time). Checks seated balancing, a silenced board (safe state within 3 ticks), and a
// bus-off (safe state, recovered only by the operator's reset). The wall-clock rate the VM
// sustained is printed and recorded.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "board_emulator.hpp"
#include "experiment_bus_map.hpp"
#include "firmware_app.hpp"
#include "log_reader.hpp"
#include "operator_server.hpp"
#include "pact/sim/plant.hpp"
#include "pact_icub_algorithms.hpp"
#include "sim_experiment.hpp"

namespace pact {
namespace {

struct HilRun {
  daemon::RunReport report;
  logs::Log log;
  emulator::EmulatorCounters boards;
  double wall_s = 0.0;
};

// Index of a device line in the map, by its text ("joint robot l_knee").
int device_index(const std::string& map_text, const std::string& prefix) {
  int index = 0;
  std::size_t at = 0;
  while (at < map_text.size()) {
    const std::size_t eol = map_text.find('\n', at);
    const std::string line = map_text.substr(at, eol - at);
    at = eol == std::string::npos ? map_text.size() : eol + 1;
    if (line.rfind("joint ", 0) != 0 && line.rfind("wrench ", 0) != 0 &&
        line.rfind("imu ", 0) != 0) {
      continue;
    }
    if (line.rfind(prefix + " ", 0) == 0) return index;
    ++index;
  }
  return -1;
}

HilRun run_hil(double duration_s, const emulator::FaultInjection& faults, double reset_at_s = -1) {
  HilRun out;
  const std::string dir = "/tmp/pact-hil-" + std::to_string(::getpid());
  const std::string map_path = dir + ".can.conf", log_path = dir + ".log", sock = dir + ".sock";
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  std::ofstream(map_path) << map_text;

  socketcan::BusMap map;
  socketcan::BusMapError e;
  const socketcan::DeviceNames names{model::pact_icub::kJointNames.data(),
                                     model::pact_icub::kNumJoints};
  EXPECT_TRUE(socketcan::parse_bus_map(map_text, map_path, names, map, e)) << e.message;
  demo::SimExperiment ex = demo::make_sim_experiment({});
  sim::Plant plant(ex.scene, ex.plant);
  emulator::EmulatorSettings es;
  es.rpdo_watchdog_syncs = 5;
  emulator::BoardEmulator boards(map, plant, es, faults);
  std::string error;
  EXPECT_TRUE(boards.open(error)) << error;
  std::atomic<bool> stop{false};
  std::thread board_thread([&] { boards.run(stop); });

  // The operator, if asked: reset once the plant's time passes reset_at_s.
  std::thread operator_thread;
  if (reset_at_s >= 0.0) {
    operator_thread = std::thread([&] {
      while (!stop.load() && boards.plant_time_s() < reset_at_s) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      std::string reply, err;
      for (int tries = 0; tries < 50 && reply.rfind("ok reset", 0) != 0; ++tries) {
        daemon::operator_request(sock, "reset", reply, err);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      std::printf("operator: %s\n", reply.c_str());
    });
  }

  daemon::RuntimeConfig c;
  c.backend = daemon::BackendKind::kSocketCan;
  c.can.map_path = map_path;
  c.can.lockstep = true;
  c.can.lost_after_ticks = 2;
  c.autostart = true;
  c.duration_s = duration_s;
  c.log_path = log_path;
  c.operator_socket = reset_at_s >= 0.0 ? sock : "";
  c.max_consecutive_overruns = 0;
  c.realtime.lock_memory = false;
  c.sim.partner = "passive";
  const auto t0 = std::chrono::steady_clock::now();
  out.report = daemon::run_firmware(c);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stop = true;
  board_thread.join();
  if (operator_thread.joinable()) operator_thread.join();
  out.boards = boards.counters();
  EXPECT_TRUE(out.report.ok) << out.report.error;
  EXPECT_TRUE(logs::read_log(log_path, out.log, error)) << error;
  std::remove(map_path.c_str());
  std::remove(log_path.c_str());
  std::printf(
      "HIL over %d vcan buses: %llu ticks in %.1f s wall = %.0f ticks/s sustained; "
      "boards served %llu SYNCs, %llu frames\n",
      buses, static_cast<unsigned long long>(out.report.ticks), out.wall_s,
      out.report.ticks / out.wall_s, static_cast<unsigned long long>(out.boards.syncs),
      static_cast<unsigned long long>(out.boards.frames_sent));
  return out;
}

double first_fault_s(const logs::Log& log) {
  for (const auto& r : log.records) {
    if (r.faults != 0) return r.time_s;
  }
  return -1.0;
}

TEST(Hil, SeatedBalancingOverCan) {
  const HilRun r = run_hil(0.5, {});
  EXPECT_EQ(r.report.ticks, 500u);
  EXPECT_EQ(r.report.faults, 0u);
  EXPECT_EQ(first_fault_s(r.log), -1.0);
  ASSERT_FALSE(r.log.records.empty());
  const auto& end = r.log.records.back();
  EXPECT_NEAR(end.com_m[2], end.com_desired_m[2], 0.015) << "the CoM holds while seated";
  RecordProperty("ticks_per_wall_s", static_cast<int>(r.report.ticks / r.wall_s));
}

TEST(Hil, ASilencedBoardIsTheSafeStateWithinThreeTicks) {
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  emulator::FaultInjection f;
  f.silence_device = device_index(map_text, "joint robot l_knee");
  ASSERT_GE(f.silence_device, 0);
  f.silence_at_s = 0.2;
  const HilRun r = run_hil(0.35, f);
  const double t = first_fault_s(r.log);
  ASSERT_GE(t, f.silence_at_s) << "a fault before the board was silenced";
  const double ticks_late = (t - f.silence_at_s) / 0.001;
  std::printf("silenced at %.3f s, safe state at %.3f s (%.0f ticks)\n", f.silence_at_s, t,
              ticks_late);
  EXPECT_LE(ticks_late, 3.5);
  EXPECT_NE(r.report.faults & (1u << 7), 0u) << "kFaultDevice";
}

TEST(Hil, BusOffIsSafeAndOnlyResetRecovers) {
  emulator::FaultInjection f;
  f.bus_off_bus = 0;
  f.bus_off_at_s = 0.15;
  f.bus_off_for_s = 0.1;  // restarted at 0.25 s
  const HilRun r = run_hil(0.6, f, /*reset_at_s=*/0.4);
  const double t = first_fault_s(r.log);
  ASSERT_GE(t, f.bus_off_at_s) << "a fault before the bus-off";
  EXPECT_LE((t - f.bus_off_at_s) / 0.001, 3.5);
  bool safe_after_restart = false, enabled_at_end = false;
  double reset_s = -1.0;
  for (const auto& rec : r.log.records) {
    if (rec.time_s > 0.3 && rec.time_s < 0.39) safe_after_restart = rec.faults != 0;
    if (reset_s < 0.0 && rec.time_s > 0.3 && rec.faults == 0) reset_s = rec.time_s;
  }
  enabled_at_end = r.log.records.back().faults == 0;
  EXPECT_TRUE(safe_after_restart) << "the bus came back, but only a reset re-enables";
  EXPECT_GE(reset_s, 0.4) << "re-enabled at " << reset_s << " s, before the operator's reset";
  EXPECT_TRUE(enabled_at_end);
}

}  // namespace
}  // namespace pact
