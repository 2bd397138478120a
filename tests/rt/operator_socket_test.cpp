// The operator's Unix socket end to end: a loop running at 1 kHz on the wall clock (scripted
// sensors), requests sent as lines over the socket from this thread, replies checked, and the
// e-stop's tick checked against what the backend was sent.
#include "operator_server.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <thread>

#include "control/sit_to_stand_controller.hpp"
#include "loop_test_backend.hpp"
#include "pact/hal/posix/monotonic_clock.hpp"
#include "pact_icub_algorithms.hpp"
#include "runtime/fixed_rate_loop.hpp"
#include "seated_sensor_frame.hpp"

namespace pact::daemon {
namespace {

using Model = model::pact_icub::Model;
using Controller = firmware::SitToStandController<Model, Model>;
constexpr int kN = Model::kNumJoints;
using Backend = test::LoopTestBackend<kN>;
using Loop = firmware::FixedRateLoop<Controller, kN, kN>;

class OperatorSocket : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = "/tmp/pact-operator-test-" + std::to_string(::getpid()) + ".sock";
    backend_->sensors() = test::seated_sensor_frame<Model>(0.0);
    backend_->use_clock(wall_);
    firmware::LoopConfig c;
    c.max_consecutive_overruns = 0;  // a loaded test machine must not fault the loop
    c.stats_every_ticks = 10;
    loop_ = std::make_unique<Loop>(*backend_, *controller_, *mailbox_, c, nullptr, stats_.get());
    std::string error;
    ASSERT_TRUE(server_->start(path_, error)) << error;
    loop_thread_ = std::thread([this] {
      loop_->start();
      loop_->run(30000);  // 30 s at most; the test ends it with shutdown
    });
  }
  void TearDown() override {
    if (loop_thread_.joinable()) {
      mailbox_->post(firmware::OperatorCommand::kShutdown);
      loop_thread_.join();
    }
    server_->stop();
  }
  std::string send(const std::string& line) {
    std::string reply, error;
    EXPECT_TRUE(operator_request(path_, line, reply, error)) << error;
    return reply;
  }
  static std::uint64_t tick_of(const std::string& reply) {
    const std::size_t p = reply.find("tick=");
    return p == std::string::npos ? 0 : std::stoull(reply.substr(p + 5));
  }

  std::string path_;
  hal::posix::MonotonicClock wall_;
  std::unique_ptr<Backend> backend_ = std::make_unique<Backend>();
  std::unique_ptr<Controller> controller_ =
      std::make_unique<Controller>(firmware::ControllerConfig{});
  std::unique_ptr<firmware::OperatorMailbox> mailbox_ =
      std::make_unique<firmware::OperatorMailbox>();
  std::unique_ptr<firmware::StatsRing> stats_ = std::make_unique<firmware::StatsRing>();
  std::unique_ptr<OperatorServer> server_ = std::make_unique<OperatorServer>(*mailbox_, *stats_);
  std::unique_ptr<Loop> loop_;
  std::thread loop_thread_;
};

TEST_F(OperatorSocket, CommandsRoundTripAndEStopIsSafeInItsOwnTick) {
  EXPECT_EQ(send("help"), "ok help commands: start stop reset estop shutdown status help");
  EXPECT_EQ(send("jump"), "error unknown request 'jump' (try: help)");

  const std::string started = send("start");
  ASSERT_EQ(started.rfind("ok start tick=", 0), 0u) << started;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string status = send("status");
  EXPECT_EQ(status.rfind("ok status tick=", 0), 0u) << status;
  EXPECT_NE(status.find("safe=0"), std::string::npos) << status;
  EXPECT_NE(status.find("faults=0x0(none)"), std::string::npos) << status;

  const std::string stopped = send("estop");
  ASSERT_EQ(stopped.rfind("ok estop tick=", 0), 0u) << stopped;
  const std::uint64_t k = tick_of(stopped);
  ASSERT_GT(k, 0u);
  EXPECT_FALSE(backend_->safe_at(k - 1)) << "controlled before the e-stop";
  EXPECT_TRUE(backend_->safe_at(k)) << "the tick that took the e-stop wrote safe commands";

  const std::string refused = send("start");
  EXPECT_EQ(refused, "error start: a fault is latched; send reset");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_NE(send("status").find("estop"), std::string::npos);

  const std::string reset = send("reset");
  ASSERT_EQ(reset.rfind("ok reset tick=", 0), 0u) << reset;
  EXPECT_FALSE(backend_->safe_at(tick_of(reset)));

  const std::string down = send("shutdown");
  EXPECT_EQ(down.rfind("ok shutdown tick=", 0), 0u) << down;
  loop_thread_.join();
  EXPECT_TRUE(loop_->shut_down());
  RecordProperty("overruns", static_cast<int>(loop_->timer().overruns()));
}

TEST_F(OperatorSocket, ARequestToAStoppedLoopTimesOutWithAMessage) {
  mailbox_->post(firmware::OperatorCommand::kShutdown);
  loop_thread_.join();
  EXPECT_EQ(send("start"),
            "error start: the loop did not take the request within 2 s (is it running?)");
}

}  // namespace
}  // namespace pact::daemon
