// Hardware in the loop over vcan: the board emulator plays every board of both robots (ODE
// plant behind it) while the firmware's own run_firmware() drives them through the SocketCAN
// backend, in lockstep (the boards own time: this VM emulates the CPU and runs far slower than
// real time). Checks seated balancing (and the SDO configuration every board got at start), a
// silenced board (safe state within 3 ticks), a bus-off (safe state, recovered only by the
// operator's reset), corrupt frames (counted, ignored; a node whose every frame is corrupt is
// lost), an EMCY (safe state, the device's fault by the code's class, until reset), a board
// late beyond the lost threshold (lost, safe state), and a start refused for a board with
// another protocol version or PDO layout, or one that never answers an SDO, and boards whose
// encoders need the calibration offsets the master writes at start. The wall-clock rate the VM
// sustained is printed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "board_emulator.hpp"
#include "experiment_bus_map.hpp"
#include "firmware_app.hpp"
#include "log_reader.hpp"
#include "operator_server.hpp"
#include "pact/hal/device_fault.hpp"
#include "pact/sim/plant.hpp"
#include "pact/sim/plant_config.hpp"
#include "pact/socketcan/calibration.hpp"
#include "pact/socketcan/node_setup.hpp"
#include "pact_icub_algorithms.hpp"
#include "sim_experiment.hpp"

namespace pact {
namespace {

struct HilRun {
  daemon::RunReport report;
  logs::Log log;
  emulator::EmulatorCounters boards;
  std::vector<emulator::BoardObjects> objects;            // what each board was configured with
  Eigen::Vector3d plant_com_m = Eigen::Vector3d::Zero();  // the robot's true CoM at the end
  double wall_s = 0.0;
};

constexpr double kPeriod_s = 0.001;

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

// The experiment's map as text, and the index of one device line in it.
int experiment_device(const std::string& prefix) {
  int buses = 0;
  return device_index(emulator::experiment_bus_map(kPeriod_s, 0.7, "vcan", buses), prefix);
}

// encoder_offsets: a calibration file's text: the boards' encoders need it (the emulator's
// --uncalibrated); master_calibrates: pactd's can.calibration is that file.
HilRun run_hil(double duration_s, const emulator::FaultInjection& faults, double reset_at_s = -1,
               bool expect_start = true, const std::string& encoder_offsets = "",
               bool master_calibrates = false) {
  HilRun out;
  const std::string dir = "/tmp/pact-hil-" + std::to_string(::getpid());
  const std::string map_path = dir + ".can.conf", log_path = dir + ".log", sock = dir + ".sock";
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  std::ofstream(map_path) << map_text;

  socketcan::BusMap map;
  socketcan::BusMapError e;
  std::string error;
  const socketcan::DeviceNames names{model::pact_icub::kJointNames.data(),
                                     model::pact_icub::kNumJoints};
  EXPECT_TRUE(socketcan::parse_bus_map(map_text, map_path, names, map, e)) << e.message;
  // The boards answer every SYNC in real time, and the CAN bus delays the samples itself: the
  // plant is the bench that keeps up at 1 kHz (QuickStep, fresh samples), not the converged
  // one (1 ms of computing per tick on a 2-core host). What runs here is the CAN path and the
  // faults; the controller's verdicts come from the converged bench (docs/simulation.md).
  demo::ExperimentOptions bench;
  bench.plant = sim::PlantConfig::unconverged_quickstep40();
  demo::SimExperiment ex = demo::make_sim_experiment(bench);
  sim::Plant plant(ex.scene, ex.plant);
  emulator::EmulatorSettings es;
  es.rpdo_watchdog_syncs = 5;
  const std::string calibration_path = dir + ".calibration";
  std::ofstream(calibration_path) << encoder_offsets;
  EXPECT_TRUE(socketcan::parse_calibration(encoder_offsets, calibration_path, names,
                                           es.encoder_calibration_needed, error))
      << error;
  emulator::BoardEmulator boards(map, plant, es, faults);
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
  if (master_calibrates) c.can.calibration_path = calibration_path;
  const auto t0 = std::chrono::steady_clock::now();
  out.report = daemon::run_firmware(c);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stop = true;
  board_thread.join();
  if (operator_thread.joinable()) operator_thread.join();
  out.boards = boards.counters();
  for (int i = 0; i < map.device_count; ++i) out.objects.push_back(boards.objects(i));
  out.plant_com_m = plant.center_of_mass_m(sim::Agent::kRobot);
  std::remove(calibration_path.c_str());
  if (!expect_start) {
    std::remove(map_path.c_str());
    std::remove(log_path.c_str());
    return out;
  }
  EXPECT_TRUE(out.report.ok) << out.report.error;
  EXPECT_TRUE(logs::read_log(log_path, out.log, error)) << error;
  std::fputs(daemon::describe(out.report).c_str(), stdout);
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

// The safe state came no earlier than the injected fault at from_s and at most 3 ticks (and
// the rounding of a tick) after it. Returns the safe state's time.
double expect_safe_within_three_ticks(const logs::Log& log, double from_s) {
  const double t = first_fault_s(log);
  EXPECT_GE(t, from_s) << "a fault before the injected one";
  EXPECT_LE((t - from_s) / kPeriod_s, 3.5) << "safe state at " << t << " s";
  return t;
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

  // Every joint board got its limits by SDO at start (socketcan_target.cpp: the model's).
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(kPeriod_s, 0.7, "vcan", buses);
  for (int j = 0; j < model::pact_icub::kNumJoints; ++j) {
    for (const char* agent : {"robot", "partner"}) {
      const int i = device_index(
          map_text, std::string("joint ") + agent + " " + model::pact_icub::kJointNames[j]);
      ASSERT_GE(i, 0);
      const emulator::BoardObjects& o = r.objects[i];
      const auto& l = model::pact_icub::kJointLimits[j];
      EXPECT_NEAR(o.position_min_rad, l.lower_rad, 1e-6) << agent << " joint " << j;
      EXPECT_NEAR(o.position_max_rad, l.upper_rad, 1e-6) << agent << " joint " << j;
      EXPECT_GT(o.torque_limit_Nm, 0.0) << agent << " joint " << j;
      EXPECT_LE(o.torque_limit_Nm, l.effort_Nm + 1e-3) << agent << " joint " << j;
      EXPECT_EQ(o.rpdo_watchdog_syncs, 5);
      // The partner's boards run its position loops with the experiment's gains; the robot's
      // are in torque mode and keep their own.
      const std::string name = model::pact_icub::kJointNames[j];
      const bool arm =
          name.find("shoulder") != std::string::npos || name.find("elbow") != std::string::npos;
      const sim::BoardConfig boards;
      if (std::string(agent) == "partner") {
        EXPECT_NEAR(o.position_kp_Nm_rad,
                    arm ? boards.arm_position_kp_Nm_rad : boards.position_kp_Nm_rad, 1e-4)
            << "partner joint " << j;
        EXPECT_NEAR(o.position_kd_Nms_rad,
                    arm ? boards.arm_position_kd_Nm_s_rad : boards.position_kd_Nm_s_rad, 1e-5)
            << "partner joint " << j;
      } else {
        EXPECT_EQ(o.position_kp_Nm_rad, 0.0) << "robot joint " << j;
      }
    }
  }
  EXPECT_EQ(r.report.device_faults.size(), 0u);
}

// Bench boards whose encoders are not zeroed: the master writes each one's calibration offset
// (0x2004) from pactd's can.calibration at start, and the run is then the one of zeroed boards:
// the firmware's CoM estimate against the plant's true CoM is the same. Without it the same
// boards mislead the estimate by the offsets.
TEST(Hil, CalibrationOffsetsAreWrittenAndTheEncodersReadTrue) {
  const std::string offsets =
      "# agent joint offset_rad\n"
      "robot torso_pitch 0.10\n"
      "robot r_knee -0.05\n"
      "partner l_elbow 0.05\n";
  const HilRun zeroed = run_hil(0.3, {});
  const HilRun calibrated = run_hil(0.3, {}, -1, true, offsets, true);
  const HilRun uncalibrated = run_hil(0.3, {}, -1, true, offsets, false);
  EXPECT_EQ(calibrated.report.faults, 0u);
  ASSERT_FALSE(zeroed.log.records.empty());
  ASSERT_FALSE(calibrated.log.records.empty());
  ASSERT_FALSE(uncalibrated.log.records.empty());
  // The estimate's error against the plant's CoM, as a vector (a few mm even when zeroed:
  // the seated base estimate's own).
  auto estimate_error_m = [](const HilRun& r) -> Eigen::Vector3d {
    const auto& com = r.log.records.back().com_m;
    return Eigen::Vector3d(com[0], com[1], com[2]) - r.plant_com_m;
  };
  const double calibrated_m = (estimate_error_m(calibrated) - estimate_error_m(zeroed)).norm();
  const double uncalibrated_m = (estimate_error_m(uncalibrated) - estimate_error_m(zeroed)).norm();
  std::printf(
      "CoM estimate error, against that of zeroed boards: %.3f mm calibrated, %.1f mm without\n",
      calibrated_m * 1e3, uncalibrated_m * 1e3);
  EXPECT_LT(calibrated_m, 2e-4);
  EXPECT_GT(uncalibrated_m, 2e-3);

  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(kPeriod_s, 0.7, "vcan", buses);
  const auto offset_of = [&](const HilRun& r, const char* device) {
    const int i = device_index(map_text, device);
    EXPECT_GE(i, 0) << device;
    return i < 0 ? -1.0 : r.objects[static_cast<std::size_t>(i)].calibration_offset_rad;
  };
  EXPECT_NEAR(offset_of(calibrated, "joint robot torso_pitch"), 0.10, 1e-6);
  EXPECT_NEAR(offset_of(calibrated, "joint robot r_knee"), -0.05, 1e-6);
  EXPECT_NEAR(offset_of(calibrated, "joint partner l_elbow"), 0.05, 1e-6);
  EXPECT_EQ(offset_of(calibrated, "joint robot l_knee"), 0.0) << "not listed: not written";
  EXPECT_EQ(offset_of(uncalibrated, "joint robot torso_pitch"), 0.0);
}

TEST(Hil, ASilencedBoardIsTheSafeStateWithinThreeTicks) {
  emulator::FaultInjection f;
  f.silence_device = experiment_device("joint robot l_knee");
  ASSERT_GE(f.silence_device, 0);
  f.silence_at_s = 0.2;
  const HilRun r = run_hil(0.35, f);
  const double t = expect_safe_within_three_ticks(r.log, f.silence_at_s);
  std::printf("silenced at %.3f s, safe state at %.3f s (%.0f ticks)\n", f.silence_at_s, t,
              (t - f.silence_at_s) / kPeriod_s);
  EXPECT_NE(r.report.faults & firmware::kFaultDevice, 0u);
}

TEST(Hil, BusOffIsSafeAndOnlyResetRecovers) {
  emulator::FaultInjection f;
  f.bus_off_bus = 0;
  f.bus_off_at_s = 0.15;
  f.bus_off_for_s = 0.1;  // restarted at 0.25 s
  const HilRun r = run_hil(0.6, f, /*reset_at_s=*/0.4);
  expect_safe_within_three_ticks(r.log, f.bus_off_at_s);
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

// Every 7th frame on bus 0 (two joint boards) gets a bad DLC: each is counted as malformed on
// that bus and ignored. No board misses two ticks in a row (lost_after_ticks = 2), so there is
// no safe state: isolated corruptions cost a sample one tick of age.
TEST(Hil, CorruptFramesAreCountedOnTheirBusAndIgnored) {
  emulator::FaultInjection f;
  f.corrupt_bus = 0;
  f.corrupt_every = 7;
  f.corrupt_from_s = 0.05;
  const HilRun r = run_hil(0.25, f);
  EXPECT_EQ(r.report.faults, 0u);
  EXPECT_EQ(first_fault_s(r.log), -1.0);
  EXPECT_EQ(r.report.device_faults.size(), 0u);
  ASSERT_GE(r.report.buses.size(), 2u);
  EXPECT_GT(r.boards.frames_corrupted, 40u);
  // The last tick's replies may be sent after the firmware's last read.
  EXPECT_LE(r.report.buses[0].malformed, r.boards.frames_corrupted);
  EXPECT_GE(r.report.buses[0].malformed + 4, r.boards.frames_corrupted);
  for (std::size_t b = 1; b < r.report.buses.size(); ++b) {
    EXPECT_EQ(r.report.buses[b].malformed, 0u) << r.report.buses[b].name;
  }
}

// Every frame on bus 0 corrupt: its nodes are heard but never understood, so they are lost
// after lost_after_ticks reads, which is the safe state.
TEST(Hil, ANodeWhoseEveryFrameIsCorruptIsLost) {
  emulator::FaultInjection f;
  f.corrupt_bus = 0;
  f.corrupt_every = 1;
  f.corrupt_from_s = 0.1;
  const HilRun r = run_hil(0.15, f);
  expect_safe_within_three_ticks(r.log, f.corrupt_from_s);
  EXPECT_NE(r.report.faults & firmware::kFaultDevice, 0u);
  ASSERT_FALSE(r.report.device_faults.empty());
  for (const auto& d : r.report.device_faults) {
    EXPECT_EQ(d.bus, 0) << d.device;
    EXPECT_NE(d.faults_seen & hal::kDeviceLost, 0u) << d.device;
  }
  EXPECT_GT(r.report.buses[0].malformed, 80u);
}

// An EMCY 0x2310 (over-current) from the left knee's board: the safe state within 3 ticks,
// that device's fault word is its class (over-current, nothing else, no other device), and it
// holds until the operator's reset, which walks the drive out of fault and re-enables.
TEST(Hil, AnEmcyIsTheSafeStateByItsClassUntilReset) {
  emulator::FaultInjection f;
  f.emcy_device = experiment_device("joint robot l_knee");
  ASSERT_GE(f.emcy_device, 0);
  f.emcy_at_s = 0.1;
  f.emcy_code = 0x2310;
  const HilRun r = run_hil(0.35, f, /*reset_at_s=*/0.2);
  const double t = expect_safe_within_three_ticks(r.log, f.emcy_at_s);
  ASSERT_EQ(r.report.device_faults.size(), 1u);
  EXPECT_NE(r.report.device_faults[0].device.find("joint 14 of the robot"), std::string::npos)
      << r.report.device_faults[0].device;
  EXPECT_EQ(r.report.device_faults[0].faults_seen, hal::kDeviceOverCurrent);
  bool safe_until_reset = true;
  double enabled_s = -1.0;
  for (const auto& rec : r.log.records) {
    if (rec.time_s > t && rec.time_s < 0.199) safe_until_reset &= rec.faults != 0;
    if (enabled_s < 0.0 && rec.time_s > t && rec.faults == 0) enabled_s = rec.time_s;
  }
  EXPECT_TRUE(safe_until_reset) << "the fault is latched until the operator's reset";
  EXPECT_GE(enabled_s, 0.2) << "re-enabled at " << enabled_s << " s, before the reset";
  EXPECT_EQ(r.log.records.back().faults, 0u) << "the reset re-enabled the robot";
}

// The left knee's replies go out 3 SYNCs late from 0.1 s on: two reads in a row without its
// state PDO (lost_after_ticks = 2) make it lost, which is the safe state. (A board late by fewer
// SYNCs than that is not lost: TPDOs carry no SYNC counter, so its data is then that stale.)
TEST(Hil, ABoardLateBeyondTheLostThresholdIsLost) {
  emulator::FaultInjection f;
  f.late_device = experiment_device("joint robot l_knee");
  ASSERT_GE(f.late_device, 0);
  f.late_from_s = 0.1;
  f.late_by_syncs = 3;
  const HilRun r = run_hil(0.15, f);
  expect_safe_within_three_ticks(r.log, f.late_from_s);
  EXPECT_NE(r.report.faults & firmware::kFaultDevice, 0u);
  ASSERT_EQ(r.report.device_faults.size(), 1u);
  EXPECT_NE(r.report.device_faults[0].device.find("joint 14 of the robot"), std::string::npos);
  EXPECT_NE(r.report.device_faults[0].faults_seen & hal::kDeviceLost, 0u);
}

// A board reporting another protocol version, or another PDO layout: the start is refused,
// naming the bus, the node and the object, before any PDO or SYNC.
TEST(Hil, AWrongProtocolVersionOrPdoLayoutRefusesTheStart) {
  const int knee = experiment_device("joint robot l_knee");
  ASSERT_GE(knee, 0);
  // Its bus and node, as the map places it ("joint robot l_knee bus7 1").
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(kPeriod_s, 0.7, "vcan", buses);
  const std::size_t at = map_text.find("joint robot l_knee ");
  ASSERT_NE(at, std::string::npos);
  char bus[16] = {};
  int node = 0;
  ASSERT_EQ(std::sscanf(map_text.c_str() + at, "joint robot l_knee %15s %d", bus, &node), 2);
  char where[96];
  std::snprintf(where, sizeof(where),
                "bus '%s' (vcan%s) node 0x%02X (joint 14 of the robot): ", bus, bus + 3, node);
  emulator::FaultInjection f;
  f.wrong_layout_device = knee;
  HilRun r = run_hil(0.1, f, -1, /*expect_start=*/false);
  EXPECT_FALSE(r.report.ok);
  EXPECT_NE(r.report.error.find(std::string(where) +
                                "object 0x2100:0 (PDO layout) reads 0x50410002, expected "
                                "0x50410001"),
            std::string::npos)
      << r.report.error;
  EXPECT_EQ(r.boards.syncs, 0u) << "refused before the first SYNC";
  std::printf("refused: %s\n", r.report.error.c_str());

  f = {};
  f.wrong_version_device = knee;
  r = run_hil(0.1, f, -1, /*expect_start=*/false);
  EXPECT_FALSE(r.report.ok);
  EXPECT_NE(r.report.error.find(std::string(where) +
                                "object 0x1018:3 (protocol version) reads 0x00000002, "
                                "expected 0x00000001"),
            std::string::npos)
      << r.report.error;
  std::printf("refused: %s\n", r.report.error.c_str());
}

// A board that never answers its SDOs: after the configured tries the start is refused, naming
// the node and the object it was asked for, before any SYNC.
TEST(Hil, ABoardThatNeverAnswersAnSdoRefusesTheStart) {
  const int knee = experiment_device("joint robot l_knee");
  ASSERT_GE(knee, 0);
  emulator::FaultInjection f;
  f.sdo_silent_device = knee;
  const socketcan::NodeSetup setup;  // the default tries and timeout, as pactd uses them
  const auto t0 = std::chrono::steady_clock::now();
  const HilRun r = run_hil(0.1, f, -1, /*expect_start=*/false);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(r.report.ok);
  char what[160];
  std::snprintf(what, sizeof(what),
                "(joint 14 of the robot): no answer to the SDO read of object 0x1018:3 "
                "(protocol version) after %d tries of %.0f ms",
                setup.attempts, setup.timeout_s * 1e3);
  EXPECT_NE(r.report.error.find(what), std::string::npos) << r.report.error;
  EXPECT_EQ(r.boards.syncs, 0u) << "refused before the first SYNC";
  EXPECT_GE(waited_s, setup.attempts * setup.timeout_s) << "it waited for every try";
  std::printf("refused after %.2f s: %s\n", waited_s, r.report.error.c_str());
}

}  // namespace
}  // namespace pact
