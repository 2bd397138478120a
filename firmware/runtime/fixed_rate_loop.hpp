// The firmware's fixed-rate loop: sleep until the deadline on the backend's clock, read every
// device, take the operator's request, run the controller, write the commands; then time the
// tick, log it and publish statistics, all through lock-free rings. After construction nothing
// here allocates, locks or makes a syscall other than the backend's (clock included).
//
// Operator requests (runtime/operator_command.hpp) are taken at the start of a tick, so an
// e-stop makes that very tick's commands safe. Start and reset initialize the controller from
// the sensor frame of that tick: its references are seeded from the measured state.
#pragma once

#include <cstdint>

#include "control/tick_status.hpp"
#include "pact/hal/backend.hpp"
#include "runtime/log_record.hpp"
#include "runtime/loop_companion.hpp"
#include "runtime/loop_stats.hpp"
#include "runtime/operator_command.hpp"
#include "runtime/spsc_ring.hpp"
#include "runtime/tick_timer.hpp"

namespace pact::firmware {

struct LoopConfig {
  std::int64_t period_ns = 1'000'000;
  std::uint32_t max_consecutive_overruns = 10;  // 0: never a fault
  std::uint32_t log_decimation = 1;             // log every n-th tick
  std::uint32_t stats_every_ticks = 50;         // publish LoopStats this often
};

inline constexpr std::size_t kLogRingRecords = 4096;  // 4 s at 1 kHz before records drop
using LogRing = SpscRing<LogRecord, kLogRingRecords>;
using StatsRing = SpscRing<LoopStats, 16>;

template <typename Controller, int kPartnerJoints, int kRobotJoints>
class FixedRateLoop {
 public:
  using Backend = hal::Backend<kPartnerJoints, kRobotJoints>;
  using Sensors = typename Backend::Sensors;
  using Commands = typename Backend::RobotCommands;
  using Companion = LoopCompanion<kPartnerJoints, kRobotJoints>;
  static_assert(kRobotJoints <= kLogMaxJoints && kPartnerJoints <= kLogMaxJoints);

  // The rings and the companion are optional (nullptr).
  FixedRateLoop(Backend& backend, Controller& controller, OperatorMailbox& mailbox,
                const LoopConfig& config, LogRing* log = nullptr, StatsRing* stats = nullptr,
                Companion* companion = nullptr) noexcept
      : backend_(backend),
        controller_(controller),
        mailbox_(mailbox),
        config_(config),
        log_(log),
        stats_(stats),
        companion_(companion) {}

  // Arms the first deadline one period from now.
  void start() noexcept {
    control_time_.clear();
    timer_.start(backend_.clock().now_ns(), config_.period_ns, config_.max_consecutive_overruns);
  }

  // Sleeps until the next deadline and runs that tick. Returns false once shut down.
  bool step() noexcept {
    if (shutdown_) return false;
    hal::Clock& clock = backend_.clock();
    clock.sleep_until_ns(timer_.next_deadline_ns());
    const std::int64_t wake_ns = clock.now_ns();

    const hal::Status read = backend_.read(sensors_);
    const std::int64_t read_done_ns = clock.now_ns();
    if (companion_) companion_->before_control(sensors_, backend_);
    take_operator_request();
    if (read != hal::Status::kOk) controller_.raise_fault(kFaultExternal);
    if (timer_.overrun_fault()) controller_.raise_fault(kFaultOverrun);
    controller_.tick(sensors_, commands_, status_);
    const std::int64_t control_done_ns = clock.now_ns();
    backend_.write_robot(commands_);
    const std::int64_t done_ns = clock.now_ns();

    TickTiming t;
    timer_.finish(t, wake_ns, done_ns);
    t.read_ns = read_done_ns - wake_ns;
    t.control_ns = control_done_ns - read_done_ns;
    t.write_ns = done_ns - control_done_ns;
    last_timing_ = t;
    control_time_.add(t.control_ns);
    status_.compute_time_s = static_cast<double>(t.compute_ns) * 1e-9;
    if (log_ && ticks_ % config_.log_decimation == 0) log_tick(t);
    ++ticks_;
    if (stats_ && (ticks_ % config_.stats_every_ticks == 0 || shutdown_)) publish_stats();
    return !shutdown_;
  }

  // Runs until shutdown, or for max_ticks ticks (0: no limit). Returns the ticks run.
  std::uint64_t run(std::uint64_t max_ticks = 0) noexcept {
    const std::uint64_t first = ticks_;
    while ((max_ticks == 0 || ticks_ - first < max_ticks) && step()) {
    }
    return ticks_ - first;
  }

  std::uint64_t ticks() const noexcept { return ticks_; }
  bool shut_down() const noexcept { return shutdown_; }
  const TickTimer& timer() const noexcept { return timer_; }
  const TickTiming& last_timing() const noexcept { return last_timing_; }
  // The controller's share of compute time (compute minus the backend's read and write).
  const LatencyHistogram& control_time() const noexcept { return control_time_; }
  const TickStatus& status() const noexcept { return status_; }
  const Sensors& sensors() const noexcept { return sensors_; }
  const Commands& commands() const noexcept { return commands_; }

 private:
  void take_operator_request() noexcept {
    std::uint32_t seq = 0;
    OperatorCommand c = OperatorCommand::kNone;
    if (!mailbox_.take(seq, c)) return;
    OperatorResult r = OperatorResult::kDone;
    constexpr std::uint32_t kStartable = kFaultNotInitialized | kFaultStopped;
    switch (c) {
      case OperatorCommand::kStart:
        if ((controller_.faults() & ~kStartable) != 0) {
          r = OperatorResult::kRefusedFaultLatched;
        } else {
          timer_.clear_overrun_run();
          r = controller_.init(sensors_) ? OperatorResult::kDone : OperatorResult::kFailed;
        }
        break;
      case OperatorCommand::kReset:
        timer_.clear_overrun_run();
        backend_.reset_devices();
        r = controller_.reset(sensors_) ? OperatorResult::kDone : OperatorResult::kFailed;
        break;
      case OperatorCommand::kStop:
        controller_.raise_fault(kFaultStopped);
        break;
      case OperatorCommand::kEStop:
        controller_.raise_fault(kFaultEStop);
        break;
      case OperatorCommand::kShutdown:
        controller_.raise_fault(kFaultStopped);
        shutdown_ = true;
        break;
      case OperatorCommand::kNone:
        break;
    }
    mailbox_.answer(seq, r, ticks_);
  }

  void log_tick(const TickTiming& t) noexcept {
    LogRecord& r = record_;
    r.tick = ticks_;
    r.time_s = sensors_.time_s;
    r.state = static_cast<std::uint32_t>(status_.state);
    r.faults = status_.faults;
    r.wake_latency_ns = t.wake_latency_ns;
    r.compute_ns = t.compute_ns;
    r.control_ns = t.control_ns;
    r.overrun = t.overrun ? 1u : 0u;
    r.torque_limited_joints = status_.torque_limited_joints;
    r.com_m = status_.com_m;
    r.com_desired_m = status_.com_desired_m;
    r.momentum = status_.chi;
    r.momentum_desired = status_.chi_desired;
    r.alpha = status_.alpha;
    r.V = status_.V;
    r.left_hand_force_world_N = status_.hand_force_world_N[0];
    r.right_hand_force_world_N = status_.hand_force_world_N[1];
    r.foot_force_z_world_N = status_.foot_force_z_world_N;
    r.seat_force_z_world_N = status_.seat_force_z_world_N;
    r.base_tilt_rad = status_.base_tilt_rad;
    r.dV_sent = status_.dV_sent;
    for (int k = 0; k < 6; ++k) r.partner_momentum_rate[k] = status_.partner_momentum_rate[k];
    r.qp_solve_ns = static_cast<std::int64_t>(status_.qp_solve_time_s * 1e9);
    r.qp_iterations = static_cast<std::uint32_t>(status_.qp_iterations);
    r.qp_active_constraints = static_cast<std::uint32_t>(status_.qp_active_constraints);
    for (int j = 0; j < kRobotJoints; ++j)
      r.robot_torque_command_Nm[j] = status_.torque_command_Nm[j];
    for (int j = 0; j < kPartnerJoints; ++j) {
      r.partner_torque_measured_Nm[j] = sensors_.partner.joints[j].torque_Nm;
    }
    log_->push(r);
  }

  void publish_stats() noexcept {
    LoopStats s;
    s.tick = ticks_;
    s.time_s = sensors_.time_s;
    s.state = static_cast<std::uint32_t>(status_.state);
    s.faults = status_.faults;
    s.safe_state = status_.safe_state ? 1u : 0u;
    s.consecutive_overruns = timer_.consecutive_overruns();
    s.overruns = timer_.overruns();
    s.missed_periods = timer_.missed_periods();
    s.log_dropped = log_ ? log_->dropped() : 0;
    s.last_wake_latency_ns = last_timing_.wake_latency_ns;
    s.max_wake_latency_ns = timer_.wake_latency().max_ns();
    s.p99_wake_latency_ns = timer_.wake_latency().percentile_ns(0.99);
    s.max_compute_ns = timer_.compute_time().max_ns();
    s.p99_compute_ns = timer_.compute_time().percentile_ns(0.99);
    stats_->push(s);
  }

  Backend& backend_;
  Controller& controller_;
  OperatorMailbox& mailbox_;
  LoopConfig config_;
  LogRing* log_;
  StatsRing* stats_;
  Companion* companion_;
  TickTimer timer_;
  TickTiming last_timing_;
  LatencyHistogram control_time_;
  TickStatus status_;
  Sensors sensors_{};
  Commands commands_{};
  LogRecord record_;
  std::uint64_t ticks_ = 0;
  bool shutdown_ = false;
};

}  // namespace pact::firmware
