// The executable's configuration: every key parses, and each kind of bad input gets a message
// that names the file, the line and the key.
#include <gtest/gtest.h>

#include "runtime_config.hpp"

namespace pact::daemon {
namespace {

TEST(RuntimeConfig, ParsesEveryKeyWithCommentsAndBlanks) {
  const char* text =
      "# a robot PC\n"
      "backend = sim\n"
      "\n"
      "period_s = 0.002   # 500 Hz\n"
      "overrun.max_consecutive = 4\n"
      "rt.priority = 80\n"
      "rt.cpu = 1\n"
      "rt.lock_memory = false\n"
      "rt.prefault_stack_bytes = 65536\n"
      "controller.mode = cancel\n"
      "controller.standing_tasks = true\n"
      "controller.force_filter_s = 0.05\n"
      "run.autostart = yes\n"
      "run.duration_s = 5\n"
      "log.path = /var/log/pact.log\n"
      "log.decimation = 2\n"
      "operator.socket = /run/pact.sock\n"
      "sim.partner = opposing\n"
      "sim.mass_error = 0.05\n"
      "sim.noise = on\n"
      "sim.one_tick_delay = false\n"
      "sim.stepper = quick\n"
      "sim.substeps = 4\n"
      "sim.solver_iterations = 200\n"
      "sim.lockstep = false\n";
  RuntimeConfig c;
  ConfigError e;
  ASSERT_TRUE(parse_runtime_config(text, "robot.conf", c, e)) << e.message;
  EXPECT_EQ(c.backend, BackendKind::kSim);
  EXPECT_DOUBLE_EQ(c.period_s, 0.002);
  EXPECT_EQ(c.max_consecutive_overruns, 4u);
  EXPECT_EQ(c.realtime.priority, 80);
  EXPECT_EQ(c.realtime.cpu, 1);
  EXPECT_FALSE(c.realtime.lock_memory);
  EXPECT_EQ(c.realtime.prefault_stack_bytes, 65536u);
  EXPECT_EQ(c.controller_mode, "cancel");
  EXPECT_TRUE(c.standing_tasks);
  EXPECT_DOUBLE_EQ(c.force_filter_s, 0.05);
  EXPECT_LT(RuntimeConfig{}.force_filter_s, 0.0) << "unset: the experiment's";
  EXPECT_TRUE(c.autostart);
  EXPECT_DOUBLE_EQ(c.duration_s, 5.0);
  EXPECT_EQ(c.log_path, "/var/log/pact.log");
  EXPECT_EQ(c.log_decimation, 2u);
  EXPECT_EQ(c.operator_socket, "/run/pact.sock");
  EXPECT_EQ(c.sim.partner, "opposing");
  EXPECT_DOUBLE_EQ(c.sim.mass_error, 0.05);
  EXPECT_TRUE(c.sim.noise);
  EXPECT_FALSE(c.sim.one_tick_delay);
  EXPECT_TRUE(RuntimeConfig{}.sim.one_tick_delay) << "samples one tick old by default, as over CAN";
  EXPECT_EQ(c.sim.stepper, "quick");
  EXPECT_EQ(c.sim.substeps, 4);
  EXPECT_EQ(c.sim.solver_iterations, 200);
  EXPECT_FALSE(c.sim.lockstep);
  EXPECT_TRUE(RuntimeConfig{}.sim.lockstep) << "the converged plant does not keep up paced";
}

TEST(RuntimeConfig, ThePlantSolverKeysAreChecked) {
  RuntimeConfig c;
  ConfigError e;
  EXPECT_FALSE(parse_runtime_config("sim.stepper = dantzig\n", "robot.conf", c, e));
  EXPECT_EQ(e.key, "sim.stepper");
  EXPECT_FALSE(parse_runtime_config("sim.substeps = 0\n", "robot.conf", c, e));
  EXPECT_EQ(e.key, "sim.substeps");
  EXPECT_FALSE(parse_runtime_config("sim.solver_iterations = -3\n", "robot.conf", c, e));
  EXPECT_EQ(e.key, "sim.solver_iterations");
}

TEST(RuntimeConfig, TheCanBackendsKeysAreRead) {
  const char* text =
      "backend = socketcan\n"
      "can.map = /etc/pact/robot.can\n"
      "can.calibration = /etc/pact/robot.calib\n"
      "can.lost_after_ticks = 3\n"
      "can.max_load = 0.6\n"
      "can.lockstep = true\n"
      "can.sdo_setup = false\n";
  RuntimeConfig c;
  ConfigError e;
  ASSERT_TRUE(parse_runtime_config(text, "robot.conf", c, e)) << e.message;
  EXPECT_EQ(c.backend, BackendKind::kSocketCan);
  EXPECT_EQ(c.can.map_path, "/etc/pact/robot.can");
  EXPECT_EQ(c.can.calibration_path, "/etc/pact/robot.calib");
  EXPECT_EQ(c.can.lost_after_ticks, 3u);
  EXPECT_DOUBLE_EQ(c.can.max_load, 0.6);
  EXPECT_TRUE(c.can.lockstep);
  EXPECT_FALSE(c.can.sdo_setup);
  EXPECT_TRUE(RuntimeConfig{}.can.calibration_path.empty()) << "no offsets written by default";
}

struct BadCase {
  const char* text;
  int line;
  const char* key;
  const char* message;
};

TEST(RuntimeConfig, BadInputNamesFileLineAndKey) {
  const BadCase cases[] = {
      {"rt.priority = high\n", 1, "rt.priority",
       "robot.conf:1: key 'rt.priority': expected an integer 0..99 (0: no SCHED_FIFO)"},
      {"backend = sim\nrt.priorty = 80\n", 2, "rt.priorty",
       "robot.conf:2: key 'rt.priorty': unknown key"},
      {"\n\nbackend = canbus\n", 3, "backend",
       "robot.conf:3: key 'backend': expected sim or socketcan, got 'canbus'"},
      {"controller.force_filter_s = -0.1\n", 1, "controller.force_filter_s",
       "robot.conf:1: key 'controller.force_filter_s': expected a time constant in s, 0..1 (0: "
       "single samples)"},
      {"period_s = 0\n", 1, "period_s",
       "robot.conf:1: key 'period_s': expected a period in s, 1e-5..1"},
      {"period_s = nan\n", 1, "period_s",
       "robot.conf:1: key 'period_s': expected a period in s, 1e-5..1"},
      {"rt.cpu = 1x\n", 1, "rt.cpu",
       "robot.conf:1: key 'rt.cpu': expected a CPU number, or -1 for no pinning"},
      {"just words\n", 1, "just words", "robot.conf:1: expected 'key = value', got 'just words'"},
      {" = 3\n", 1, "", "robot.conf:1: expected 'key = value', got '= 3'"},
      {"sim.lockstep = maybe\n", 1, "sim.lockstep",
       "robot.conf:1: key 'sim.lockstep': expected true or false"},
  };
  for (const BadCase& b : cases) {
    RuntimeConfig c;
    ConfigError e;
    EXPECT_FALSE(parse_runtime_config(b.text, "robot.conf", c, e)) << b.text;
    EXPECT_EQ(e.line, b.line) << b.text;
    EXPECT_EQ(e.key, b.key) << b.text;
    EXPECT_EQ(e.message, b.message) << b.text;
  }
}

TEST(RuntimeConfig, EmptyTextKeepsTheDefaults) {
  RuntimeConfig c;
  ConfigError e;
  ASSERT_TRUE(parse_runtime_config("", "empty.conf", c, e));
  EXPECT_EQ(c.backend, BackendKind::kSim);
  EXPECT_DOUBLE_EQ(c.period_s, 0.001);
  EXPECT_FALSE(c.autostart);
}

}  // namespace
}  // namespace pact::daemon
