// The unchanged firmware executable over vcan: `pactd` (backend = socketcan, lockstep) and
// `pact_can_emulator` run as two separate processes, as on a robot PC with its boards. A few
// seconds of seated balancing (simulated time), then the operator's `shutdown` through pactd's
// socket. Checks both exit codes, that no fault latched, and pactd's binary log: every tick
// logged in order and the CoM within 15 mm of its reference on each axis once settled on the
// seat (20 mm in the first second). The sustained tick rate is printed and recorded (never
// pass/fail: the VM's speed varies).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "experiment_bus_map.hpp"
#include "log_reader.hpp"
#include "operator_server.hpp"

namespace pact {
namespace {

constexpr double kBalanceSeconds = 2.0;  // simulated
constexpr double kWallLimit_s = 300.0;   // a generous deadline, not a measurement

// "key=value" from a status line (empty if absent).
std::string field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(" " + key + "=");
  if (at == std::string::npos) return {};
  const std::size_t from = at + key.size() + 2;
  return line.substr(from, line.find(' ', from) - from);
}

TEST(PactdOverCan, SeatedBalancingAsTwoProcessesThenOperatorShutdown) {
  const std::string base = "/tmp/pact-exe-" + std::to_string(::getpid());
  const std::string map_path = base + ".can.conf", conf_path = base + ".conf";
  const std::string log_path = base + ".log", sock = base + ".sock";
  int buses = 0;
  std::ofstream(map_path) << emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  std::ofstream(conf_path) << "backend = socketcan\n"
                              "can.map = "
                           << map_path
                           << "\n"
                              "can.lockstep = true      # the emulator owns time (the VM is slow)\n"
                              "can.lost_after_ticks = 2\n"
                              "run.autostart = true\n"
                              "log.path = "
                           << log_path << "\noperator.socket = " << sock
                           << "\n"
                              "overrun.max_consecutive = 0\n"
                              "rt.lock_memory = false\n"
                              "sim.partner = passive\n";

  testing::ChildProcess boards, firmware;
  std::string error;
  const std::string emulator_exe = testing::helper_path("pact_can_emulator", PACT_EMULATOR_EXE);
  const std::string pactd_exe = testing::helper_path("pactd", PACT_PACTD_EXE);
  ASSERT_TRUE(boards.start({emulator_exe, "--map", map_path}, base + ".emulator.out", error))
      << error;
  // pactd's start waits 1 s for the boards' first answers: the emulator must be up by then.
  ASSERT_TRUE(boards.wait_for_output("devices on", 60.0)) << boards.output();
  ASSERT_TRUE(firmware.start({pactd_exe, "--config", conf_path}, base + ".pactd.out", error))
      << error;

  // The operator watches the simulated time, then shuts pactd down.
  const auto wall_start = std::chrono::steady_clock::now();
  double time_s = 0.0;
  std::string status;
  while (time_s < kBalanceSeconds && firmware.running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    ASSERT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
              kWallLimit_s)
        << "last status: " << status;
    std::string reply, err;
    if (daemon::operator_request(sock, "status", reply, err) && reply.rfind("ok status", 0) == 0) {
      status = reply;
      time_s = std::atof(field(reply, "time_s").c_str());
    }
  }
  ASSERT_TRUE(firmware.running()) << "pactd left early:\n" << firmware.output();
  EXPECT_EQ(field(status, "faults").rfind("0x0", 0), 0u) << status;
  std::string reply, err;
  EXPECT_TRUE(daemon::operator_request(sock, "shutdown", reply, err)) << err;
  EXPECT_EQ(reply.rfind("ok shutdown", 0), 0u) << reply;

  int pactd_code = -1, emulator_code = -1;
  ASSERT_TRUE(firmware.wait(60.0, pactd_code)) << "pactd did not exit after shutdown";
  boards.signal(SIGTERM);
  ASSERT_TRUE(boards.wait(60.0, emulator_code)) << "the emulator did not exit on SIGTERM";
  const std::string pactd_out = firmware.output();
  std::printf("--- pactd:\n%s--- pact_can_emulator:\n%s", pactd_out.c_str(),
              boards.output().c_str());
  EXPECT_EQ(pactd_code, 0);
  EXPECT_EQ(emulator_code, 0);
  // The operator's shutdown latches "stopped" (the safe state) on its own tick: nothing else.
  EXPECT_NE(pactd_out.find("faults at the end: stopped\n"), std::string::npos);

  // pactd's summary: "ticks N in W s wall".
  unsigned long long ticks = 0;
  double wall_s = 0.0;
  const std::size_t at = pactd_out.find("ticks ");
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(std::sscanf(pactd_out.c_str() + at, "ticks %llu in %lf s wall", &ticks, &wall_s), 2);
  EXPECT_GE(ticks, static_cast<unsigned long long>(kBalanceSeconds / 0.001));
  std::printf(
      "pactd over %d vcan buses, two processes: %llu ticks in %.1f s wall = %.0f ticks/s "
      "sustained\n",
      buses, ticks, wall_s, ticks / wall_s);
  RecordProperty("ticks_per_wall_s", static_cast<int>(ticks / wall_s));

  logs::Log log;
  ASSERT_TRUE(logs::read_log(log_path, log, error)) << error;
  EXPECT_FALSE(log.truncated);
  ASSERT_EQ(log.records.size(), ticks) << "every tick logged";
  // The seated criterion: each axis within 15 mm of its reference every tick once settled on
  // the seat (after 1 s), within 20 mm while settling (15.6 mm in x at 0.6 s in process).
  double worst_com_error_m[3] = {0.0, 0.0, 0.0}, worst_settling_m = 0.0;
  const double t0_s = log.records.empty() ? 0.0 : log.records[0].time_s;
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const firmware::LogRecord& r = log.records[i];
    ASSERT_EQ(r.tick, log.records[0].tick + i) << "ticks logged in order, none missing";
    const bool shutdown_tick = i + 1 == log.records.size();
    ASSERT_EQ(r.faults, shutdown_tick ? r.faults & (1u << 9) : 0u) << "a fault at tick " << r.tick;
    for (int k = 0; k < 3; ++k) {
      const double e = std::abs(r.com_m[k] - r.com_desired_m[k]);
      if (r.time_s - t0_s > 1.0) {
        worst_com_error_m[k] = std::max(worst_com_error_m[k], e);
      } else {
        worst_settling_m = std::max(worst_settling_m, e);
      }
    }
  }
  std::printf(
      "CoM: worst error to its reference after 1 s to %.2f s, x %.1f y %.1f z %.1f mm; "
      "settling %.1f mm\n",
      log.records.back().time_s, worst_com_error_m[0] * 1e3, worst_com_error_m[1] * 1e3,
      worst_com_error_m[2] * 1e3, worst_settling_m * 1e3);
  for (int k = 0; k < 3; ++k) EXPECT_LT(worst_com_error_m[k], 0.015) << "axis " << k;
  EXPECT_LT(worst_settling_m, 0.020);
  EXPECT_GE(log.records.back().time_s, kBalanceSeconds - 0.01);
  for (const std::string& p :
       {map_path, conf_path, log_path, base + ".emulator.out", base + ".pactd.out"}) {
    std::remove(p.c_str());
  }
}

// The bring-up tool against the emulator's boards (no master running): `pact_can_tool scan`
// lists every node of the bus with its kind, NMT state (pre-operational: nobody started
// them), protocol version and PDO layout check.
TEST(CanToolOverCan, ScanListsEveryNodeWithItsStateAndProtocolVersion) {
  const std::string base = "/tmp/pact-scan-" + std::to_string(::getpid());
  const std::string map_path = base + ".can.conf";
  int buses = 0;
  const std::string map_text = emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  std::ofstream(map_path) << map_text;
  testing::ChildProcess boards, tool;
  std::string error;
  ASSERT_TRUE(boards.start(
      {testing::helper_path("pact_can_emulator", PACT_EMULATOR_EXE), "--map", map_path},
      base + ".emulator.out", error))
      << error;
  ASSERT_TRUE(boards.wait_for_output("devices on", 60.0)) << boards.output();
  ASSERT_TRUE(
      tool.start({testing::helper_path("pact_can_tool", PACT_CAN_TOOL_EXE), "scan", "vcan0"},
                 base + ".scan.out", error))
      << error;
  int code = -1;
  ASSERT_TRUE(tool.wait(60.0, code));
  const std::string out = tool.output();
  std::printf("%s", out.c_str());
  EXPECT_EQ(code, 0);
  // The nodes the map puts on bus0 (vcan0), each listed once, all answering.
  int expected = 0;
  std::istringstream lines(map_text);
  for (std::string l; std::getline(lines, l);) {
    const std::size_t at = l.find(" bus0 ");
    if (l.rfind("joint ", 0) != 0 || at == std::string::npos) continue;
    const int node = std::atoi(l.c_str() + at + 6);
    ++expected;
    char line[96];
    std::snprintf(line, sizeof(line), "node %3d  joint       NMT 0x7f  protocol 1  PDO layout ok",
                  node);
    EXPECT_NE(out.find(line), std::string::npos) << "missing: " << line;
  }
  EXPECT_GE(expected, 2);
  EXPECT_NE(out.find(std::to_string(expected) + " nodes on vcan0"), std::string::npos);
  boards.signal(SIGTERM);
  int emulator_code = -1;
  ASSERT_TRUE(boards.wait(60.0, emulator_code));
  EXPECT_EQ(emulator_code, 0);
  for (const std::string& p : {map_path, base + ".emulator.out", base + ".scan.out"}) {
    std::remove(p.c_str());
  }
}

}  // namespace
}  // namespace pact
