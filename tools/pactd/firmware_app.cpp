#include "firmware_app.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "fault_names.hpp"
#include "log_writer.hpp"
#include "operator_server.hpp"
#include "pact/hal/posix/monotonic_clock.hpp"
#include "pact/hal/posix/realtime_thread.hpp"
#include "runtime/fixed_rate_loop.hpp"
#include "target.hpp"

namespace pact::daemon {

namespace {

using Loop = firmware::FixedRateLoop<Controller, kJoints, kJoints>;

// SIGINT and SIGTERM post a shutdown, as the operator would (lock-free atomics only).
std::atomic<firmware::OperatorMailbox*> g_signal_mailbox{nullptr};
extern "C" void on_signal(int) {
  if (firmware::OperatorMailbox* m = g_signal_mailbox.load()) {
    m->post(firmware::OperatorCommand::kShutdown);
  }
}

std::unique_ptr<Target> make_target(const daemon::RuntimeConfig& c, hal::Clock& wall,
                                    LoopObserver* observer, std::string& error) {
  switch (c.backend) {
    case daemon::BackendKind::kSim:
      return make_sim_target(c, wall, observer, error);
    case daemon::BackendKind::kSocketCan:
      return make_socketcan_target(c, error);
  }
  error = "unknown backend";
  return nullptr;
}

}  // namespace

bool load_runtime_config(const std::string& path, daemon::RuntimeConfig& config,
                         std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  daemon::ConfigError e;
  if (!daemon::parse_runtime_config(text.str(), path, config, e)) {
    error = e.message;
    return false;
  }
  return true;
}

RunReport run_firmware(const daemon::RuntimeConfig& c, LoopObserver* observer) {
  RunReport report;
  hal::posix::MonotonicClock wall;
  std::unique_ptr<Target> target = make_target(c, wall, observer, report.error);
  if (!target) return report;
  Backend& backend = target->backend();

  // Everything the loop touches is made here, before the first tick.
  auto controller = std::make_unique<Controller>(target->controller_config());
  controller->time_solves_on(&wall);  // the wall clock: a simulated backend's stands still
  auto mailbox = std::make_unique<firmware::OperatorMailbox>();
  auto log_ring = std::make_unique<firmware::LogRing>();
  auto stats_ring = std::make_unique<firmware::StatsRing>();
  firmware::LoopConfig lc;
  lc.period_ns = std::llround(c.period_s * 1e9);
  lc.max_consecutive_overruns = c.max_consecutive_overruns;
  lc.log_decimation = c.log_decimation;
  auto loop = std::make_unique<Loop>(backend, *controller, *mailbox, lc,
                                     c.log_path.empty() ? nullptr : log_ring.get(),
                                     stats_ring.get(), target->companion());

  LogWriter log_writer(*log_ring);
  if (!c.log_path.empty()) {
    firmware::LogHeader h;
    h.record_bytes = sizeof(firmware::LogRecord);
    h.robot_joints = h.partner_joints = kJoints;
    h.period_s = c.period_s;
    std::strncpy(h.model_name.data(), Model::kModelName, h.model_name.size() - 1);
    if (!log_writer.start(c.log_path, h, report.error)) return report;
  }
  OperatorServer server(*mailbox, *stats_ring);
  if (!c.operator_socket.empty() && !server.start(c.operator_socket, report.error)) return report;

  if (backend.start() != hal::Status::kOk) {
    report.error = "the backend refused to start" +
                   (target->start_error().empty() ? std::string() : ": " + target->start_error());
    return report;
  }
  auto first = std::make_unique<Backend::Sensors>();
  backend.read(*first);
  target->prepare(*first);

  hal::posix::RealtimeRequest rt;
  rt.priority = c.realtime.priority;
  rt.cpu = c.realtime.cpu;
  rt.lock_memory = c.realtime.lock_memory;
  rt.prefault_stack_bytes = c.realtime.prefault_stack_bytes;
  report.warnings = hal::posix::make_thread_realtime(rt).warnings;

  g_signal_mailbox = mailbox.get();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (c.autostart) mailbox->post(firmware::OperatorCommand::kStart);  // taken by the first tick

  const std::uint64_t max_ticks =
      c.duration_s > 0.0 ? static_cast<std::uint64_t>(std::llround(c.duration_s / c.period_s)) : 0;
  const auto wall_start = std::chrono::steady_clock::now();
  if (observer) observer->loop_started();
  loop->start();
  loop->run(max_ticks);
  if (observer) observer->loop_finished();
  target->report(report);
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  g_signal_mailbox = nullptr;
  backend.stop();
  server.stop();
  const bool log_ok = log_writer.stop();

  report.ok = true;
  report.ticks = loop->ticks();
  report.overruns = loop->timer().overruns();
  report.missed_periods = loop->timer().missed_periods();
  report.faults = controller->faults();
  report.backend_time_s = loop->sensors().time_s;
  report.wake_latency = loop->timer().wake_latency();
  report.compute_time = loop->timer().compute_time();
  report.control_time = loop->control_time();
  report.log_written = log_writer.written();
  report.log_dropped = log_ring->dropped();
  if (!log_ok) report.warnings.push_back("writing the log " + c.log_path + " failed");
  return report;
}

std::string describe(const RunReport& r) {
  char buf[1024];
  auto us = [](std::int64_t ns) { return static_cast<double>(ns) * 1e-3; };
  std::snprintf(
      buf, sizeof(buf),
      "ticks %llu in %.2f s wall (backend time %.2f s); overruns %llu, missed periods %llu\n"
      "wake-up latency us: p50 %.1f  p99 %.1f  max %.1f\n"
      "compute time us:    p50 %.1f  p99 %.1f  max %.1f  (backend I/O included)\n"
      "controller tick us: p50 %.1f  p99 %.1f  max %.1f\n"
      "faults at the end: %s\n"
      "log records written %llu, dropped %llu\n",
      static_cast<unsigned long long>(r.ticks), r.wall_time_s, r.backend_time_s,
      static_cast<unsigned long long>(r.overruns),
      static_cast<unsigned long long>(r.missed_periods), us(r.wake_latency.percentile_ns(0.5)),
      us(r.wake_latency.percentile_ns(0.99)), us(r.wake_latency.max_ns()),
      us(r.compute_time.percentile_ns(0.5)), us(r.compute_time.percentile_ns(0.99)),
      us(r.compute_time.max_ns()), us(r.control_time.percentile_ns(0.5)),
      us(r.control_time.percentile_ns(0.99)), us(r.control_time.max_ns()),
      fault_names(r.faults).c_str(), static_cast<unsigned long long>(r.log_written),
      static_cast<unsigned long long>(r.log_dropped));
  std::string out = buf;
  if (!r.buses.empty()) {
    BusReport total;
    std::string malformed_on;
    for (const BusReport& b : r.buses) {
      total.received += b.received;
      total.malformed += b.malformed;
      total.dropped += b.dropped;
      total.late += b.late;
      total.bus_off += b.bus_off;
      if (b.malformed > 0) {
        malformed_on += " " + b.name + ":" + std::to_string(b.malformed);
      }
    }
    std::snprintf(buf, sizeof(buf),
                  "CAN: %zu buses, frames received %llu, malformed %llu%s%s, RX drops %llu, "
                  "late TX %llu, bus-offs %llu\n",
                  r.buses.size(), static_cast<unsigned long long>(total.received),
                  static_cast<unsigned long long>(total.malformed),
                  malformed_on.empty() ? "" : " on", malformed_on.c_str(),
                  static_cast<unsigned long long>(total.dropped),
                  static_cast<unsigned long long>(total.late),
                  static_cast<unsigned long long>(total.bus_off));
    out += buf;
  }
  for (const DeviceFaultReport& d : r.device_faults) {
    out += "device fault during the run: " + d.device + ": " + device_fault_names(d.faults_seen) +
           "\n";
  }
  return out;
}

}  // namespace pact::daemon
