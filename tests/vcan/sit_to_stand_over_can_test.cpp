// The whole sit-to-stand over vcan, with the in-process demo's success criteria: the unchanged
// `pactd` (backend = socketcan, lockstep, helping partner, the standing tasks) and
// `pact_can_emulator` as two processes, 20 s of simulated time. Label `hil_long`, not in
// `tools/pact test`: in this machine's VM (CPU emulated, about 30 ticks/s) it takes about
// 12 minutes; natively on a host with vcan, about as long as the demo.
//   ctest --test-dir build -L hil_long -V
// Criteria, from pactd's binary log (what the firmware knew) and from the emulator's last line
// (the plant's truth): states 1, 2, 3, 4 in order within 20 s; no fault on any tick; the final
// CoM height within 2 cm of its reference; base tilt under 10 degrees; at the end only the feet
// touch the ground and nothing but a heel the chair (against its front face, under 25 N); no
// torque command beyond the joints' effort limits.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "child_process.hpp"
#include "experiment_bus_map.hpp"
#include "log_reader.hpp"
#include "pact_icub_algorithms.hpp"

namespace pact {
namespace {

using Model = model::pact_icub::Model;
constexpr double kRunSeconds = 20.0;     // simulated, the in-process demo's duration
constexpr double kWallLimit_s = 3000.0;  // a generous deadline for the VM, not a measurement

TEST(PactdOverCan, SitToStandWithHelpMeetsTheDemosCriteria) {
  const std::string base = "/tmp/pact-sts-" + std::to_string(::getpid());
  const std::string map_path = base + ".can.conf", conf_path = base + ".conf";
  const std::string log_path = base + ".log";
  int buses = 0;
  std::ofstream(map_path) << emulator::experiment_bus_map(0.001, 0.7, "vcan", buses);
  std::ofstream(conf_path) << "backend = socketcan\ncan.map = " << map_path
                           << "\ncan.lockstep = true\nrun.autostart = true\nrun.duration_s = "
                           << kRunSeconds << "\nlog.path = " << log_path
                           << "\noperator.socket = " << base
                           << ".sock\noverrun.max_consecutive = 0\nrt.lock_memory = false\n"
                              "sim.partner = helping\ncontroller.standing_tasks = true\n";

  testing::ChildProcess boards, firmware;
  std::string error;
  ASSERT_TRUE(boards.start(
      {testing::helper_path("pact_can_emulator", PACT_EMULATOR_EXE), "--map", map_path},
      base + ".emulator.out", error))
      << error;
  ASSERT_TRUE(boards.wait_for_output("devices on", 60.0)) << boards.output();
  ASSERT_TRUE(firmware.start({testing::helper_path("pactd", PACT_PACTD_EXE), "--config", conf_path},
                             base + ".pactd.out", error))
      << error;
  int pactd_code = -1, emulator_code = -1;
  ASSERT_TRUE(firmware.wait(kWallLimit_s, pactd_code)) << "pactd still running";
  boards.signal(SIGTERM);
  ASSERT_TRUE(boards.wait(60.0, emulator_code)) << "the emulator did not exit on SIGTERM";
  const std::string pactd_out = firmware.output(), boards_out = boards.output();
  std::printf("--- pactd:\n%s--- pact_can_emulator:\n%s", pactd_out.c_str(), boards_out.c_str());
  EXPECT_EQ(pactd_code, 0);
  EXPECT_EQ(emulator_code, 0);
  EXPECT_NE(pactd_out.find("faults at the end: none\n"), std::string::npos);

  logs::Log log;
  ASSERT_TRUE(logs::read_log(log_path, log, error)) << error;
  ASSERT_FALSE(log.records.empty());
  EXPECT_FALSE(log.truncated);
  unsigned last_state = 0;
  double state_at_s[5] = {-1, -1, -1, -1, -1}, worst_torque_ratio = 0.0;
  int worst_torque_joint = 0;
  for (const firmware::LogRecord& r : log.records) {
    ASSERT_EQ(r.faults, 0u) << "a fault at " << r.time_s << " s";
    ASSERT_GE(r.state, last_state) << "the state went back at " << r.time_s << " s";
    if (r.state > last_state && r.state <= 4) state_at_s[r.state] = r.time_s;
    last_state = r.state;
    for (int j = 0; j < Model::kNumJoints; ++j) {
      const double ratio =
          std::abs(r.robot_torque_command_Nm[j]) / Model::kJointLimits[j].effort_Nm;
      if (ratio > worst_torque_ratio) {
        worst_torque_ratio = ratio;
        worst_torque_joint = j;
      }
    }
  }
  const firmware::LogRecord& end = log.records.back();
  std::printf(
      "over CAN: states 1-4 at %.3f %.3f %.3f %.3f s; at %.2f s CoM z %.4f m (reference "
      "%.4f), estimated tilt %.2f deg, seat force %.1f N; peak torque %.1f %% of its limit (%s)\n",
      state_at_s[1], state_at_s[2], state_at_s[3], state_at_s[4], end.time_s, end.com_m[2],
      end.com_desired_m[2], end.base_tilt_rad * 180.0 / M_PI, end.seat_force_z_world_N,
      worst_torque_ratio * 100.0, model::pact_icub::kJointNames[worst_torque_joint]);
  for (int s = 1; s <= 4; ++s) {
    EXPECT_GE(state_at_s[s], 0.0) << "state " << s << " never reached";
    if (s > 1) {
      EXPECT_GT(state_at_s[s], state_at_s[s - 1]) << "state " << s;
    }
  }
  EXPECT_GE(end.time_s, kRunSeconds - 0.01);
  EXPECT_LT(std::abs(end.com_m[2] - end.com_desired_m[2]), 0.02);
  EXPECT_LT(end.base_tilt_rad, 10.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(end.seat_force_z_world_N), 1.0);
  EXPECT_LE(worst_torque_ratio, 1.0 + 1e-6);

  // The plant's truth, as the emulator prints it at its exit.
  double tilt_deg = 99.0, com_z_m = 0.0, chair_N = -1.0;
  int ground = -1, feet = -1, chair = -1, chair_feet = -1;
  const std::size_t at = boards_out.find("robot at the end: ");
  ASSERT_NE(at, std::string::npos) << boards_out;
  ASSERT_EQ(std::sscanf(boards_out.c_str() + at,
                        "robot at the end: base tilt %lf deg, CoM z %lf m, ground contacts %d "
                        "(on the feet %d), chair contacts %d (on the feet %d; %lf N)",
                        &tilt_deg, &com_z_m, &ground, &feet, &chair, &chair_feet, &chair_N),
            7);
  EXPECT_LT(tilt_deg, 10.0);
  EXPECT_GT(ground, 0);
  EXPECT_EQ(feet, ground) << "only the feet touch the ground";
  EXPECT_EQ(chair, chair_feet) << "nothing but a heel against its front touches the chair";
  EXPECT_LT(chair_N, 25.0) << "a heel's touch, not a support (the demo's bound)";
  for (const std::string& p :
       {map_path, conf_path, log_path, base + ".emulator.out", base + ".pactd.out"}) {
    std::remove(p.c_str());
  }
}

}  // namespace
}  // namespace pact
