// The whole firmware executable's run (pact_daemon's run_firmware) against the in-process ODE
// plant, paced by the wall clock at 1 kHz: nothing allocated on the loop's thread after start,
// overruns counted and reported, every tick logged in order and readable by pact_log2csv.
#include "firmware_app.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "allocation_counter.hpp"
#include "log_reader.hpp"

namespace pact::daemon {
namespace {

// The loop's thread, from the first tick to the last. The ODE step that stands for the joint
// boards runs on this thread too (paced sim backend); it allocates, and is counted apart.
class CountLoopAllocations final : public LoopObserver {
 public:
  void loop_started() override { counter_ = test::ThreadAllocationCounter(); }
  void loop_finished() override {
    count_ = counter_.count();
    physics_count_ = counter_.paused_count();
  }
  void physics_begin() noexcept override { test::ThreadAllocationCounter::pause(); }
  void physics_end() noexcept override { test::ThreadAllocationCounter::resume(); }
  std::size_t count() const { return count_; }
  std::size_t physics_count() const { return physics_count_; }

 private:
  test::ThreadAllocationCounter counter_;
  std::size_t count_ = 0, physics_count_ = 0;
};

TEST(FirmwareRun, ThreeSecondsOnTheSimulatedPlantAllocateNothingAndLogEveryTick) {
  const std::string log_path = "/tmp/pact-run-test-" + std::to_string(::getpid()) + ".log";
  daemon::RuntimeConfig c;
  c.autostart = true;
  c.duration_s = 3.0;
  c.max_consecutive_overruns = 0;  // CI machines (and sanitizers) are slower than real time
  c.operator_socket.clear();
  c.log_path = log_path;
  c.realtime.lock_memory = false;
  c.sim.partner = "passive";
  CountLoopAllocations observer;
  const RunReport r = run_firmware(c, &observer);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.ticks, 3000u);
  EXPECT_NEAR(r.backend_time_s, 3.0, 0.002);  // the plant moved one period per tick
  EXPECT_EQ(r.faults, 0u) << "seated balancing, the partner passive";
  if (test::allocation_counting_available()) {
    EXPECT_EQ(observer.count(), 0u) << "heap allocations on the loop's thread after start";
    std::printf("allocations inside ODE's step (the simulated hardware): %zu\n",
                observer.physics_count());
    RecordProperty("ode_step_allocations", static_cast<int>(observer.physics_count()));
  }
  std::printf("%s", describe(r).c_str());
  RecordProperty("overruns", static_cast<int>(r.overruns));
  RecordProperty("wake_latency_p99_us",
                 static_cast<int>(r.wake_latency.percentile_ns(0.99) / 1000));
  RecordProperty("compute_p99_us", static_cast<int>(r.compute_time.percentile_ns(0.99) / 1000));

  EXPECT_EQ(r.log_written + r.log_dropped, r.ticks);
  logs::Log log;
  std::string error;
  ASSERT_TRUE(logs::read_log(log_path, log, error)) << error;
  EXPECT_FALSE(log.truncated);
  ASSERT_EQ(log.records.size(), r.log_written);
  for (std::size_t i = 1; i < log.records.size(); ++i) {
    ASSERT_GT(log.records[i].tick, log.records[i - 1].tick);
    ASSERT_GT(log.records[i].time_s, log.records[i - 1].time_s);
  }
  const std::string csv = log_path + ".csv";
  ASSERT_TRUE(logs::write_log_csv(log, csv, error)) << error;
  std::remove(log_path.c_str());
  std::remove(csv.c_str());
}

TEST(FirmwareRun, AConfigFileWithABadKeyIsRefusedByName) {
  const std::string path = "/tmp/pact-bad-" + std::to_string(::getpid()) + ".conf";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("backend = sim\nrt.priority = urgent\n", f);
  std::fclose(f);
  daemon::RuntimeConfig c;
  std::string error;
  EXPECT_FALSE(load_runtime_config(path, c, error));
  EXPECT_EQ(error, path + ":2: key 'rt.priority': expected an integer 0..99 (0: no SCHED_FIFO)");
  std::remove(path.c_str());
  EXPECT_FALSE(load_runtime_config("/nonexistent/pact.conf", c, error));
  EXPECT_EQ(error.rfind("/nonexistent/pact.conf: cannot open", 0), 0u) << error;
}

// A bad calibration file stops pactd before any bus is opened, naming the file and the line
// (so this runs without CAN).
TEST(FirmwareRun, ABadCalibrationFileRefusesTheStartByName) {
  const std::string base = "/tmp/pact-calib-" + std::to_string(::getpid());
  std::FILE* f = std::fopen((base + ".can").c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("bus bus0 vcan0 1000000\njoint robot torso_pitch bus0 1\n", f);
  std::fclose(f);
  f = std::fopen((base + ".calib").c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs("robot torso_pitch 0.01\nrobot r_knees 0.02\n", f);
  std::fclose(f);
  daemon::RuntimeConfig c;
  c.backend = daemon::BackendKind::kSocketCan;
  c.can.map_path = base + ".can";
  c.can.calibration_path = base + ".calib";
  c.realtime.lock_memory = false;
  const RunReport r = run_firmware(c);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(
      r.error.find("can.calibration: " + base + ".calib:2: joint 'r_knees' is not in the model"),
      std::string::npos)
      << r.error;
  EXPECT_EQ(r.ticks, 0u);
  std::remove((base + ".can").c_str());
  std::remove((base + ".calib").c_str());
}

}  // namespace
}  // namespace pact::daemon
