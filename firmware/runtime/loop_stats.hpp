// What the loop publishes about itself for the status query and the logs: plain data, copied
// out of the real-time thread through an SpscRing every few ticks.
#pragma once

#include <cstdint>

namespace pact::firmware {

struct LoopStats {
  std::uint64_t tick = 0;
  double time_s = 0.0;  // the backend's time of the last sensor frame
  std::uint32_t state = 0;
  std::uint32_t faults = 0;
  std::uint32_t safe_state = 1;
  std::uint32_t consecutive_overruns = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed_periods = 0;
  std::uint64_t log_dropped = 0;
  std::int64_t last_wake_latency_ns = 0;
  std::int64_t max_wake_latency_ns = 0;
  std::int64_t p99_wake_latency_ns = 0;
  std::int64_t max_compute_ns = 0;
  std::int64_t p99_compute_ns = 0;
};

}  // namespace pact::firmware
