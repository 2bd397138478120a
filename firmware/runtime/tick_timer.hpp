// Deadlines of a fixed-rate loop: when each tick should wake, how late it woke, how long its
// work took, and whether it finished after the next tick's release (an overrun). A run of
// `max_consecutive_overruns` overruns is a fault the loop latches. After an overrun the next
// deadline stays on the original phase: missed periods are skipped, not run late in a burst.
#pragma once

#include <cstdint>

#include "runtime/latency_histogram.hpp"

namespace pact::firmware {

struct TickTiming {
  std::int64_t deadline_ns = 0;      // when this tick was due
  std::int64_t wake_latency_ns = 0;  // woke this long after the deadline
  std::int64_t read_ns = 0;          // HAL read
  std::int64_t control_ns = 0;       // controller tick
  std::int64_t write_ns = 0;         // HAL write
  std::int64_t compute_ns = 0;       // wake-up to the end of the tick's work
  bool overrun = false;              // finished after the next deadline
};

class TickTimer {
 public:
  // period_ns > 0; max_consecutive_overruns == 0 disables the fault.
  void start(std::int64_t now_ns, std::int64_t period_ns,
             std::uint32_t max_consecutive_overruns) noexcept {
    period_ns_ = period_ns;
    max_consecutive_ = max_consecutive_overruns;
    next_deadline_ns_ = now_ns + period_ns;
    overruns_ = missed_periods_ = consecutive_ = 0;
    latency_.clear();
    compute_.clear();
  }

  std::int64_t next_deadline_ns() const noexcept { return next_deadline_ns_; }

  // After the work of the tick that was due at `deadline_ns` (the value next_deadline_ns() had
  // before the sleep), woken at `wake_ns`, done at `done_ns`. Advances the next deadline.
  void finish(TickTiming& t, std::int64_t wake_ns, std::int64_t done_ns) noexcept {
    t.deadline_ns = next_deadline_ns_;
    t.wake_latency_ns = wake_ns - next_deadline_ns_;
    t.compute_ns = done_ns - wake_ns;
    latency_.add(t.wake_latency_ns);
    compute_.add(t.compute_ns);
    next_deadline_ns_ += period_ns_;
    t.overrun = done_ns > next_deadline_ns_;
    if (t.overrun) {
      ++overruns_;
      ++consecutive_;
      while (next_deadline_ns_ < done_ns) {  // keep the phase: skip what was missed
        next_deadline_ns_ += period_ns_;
        ++missed_periods_;
      }
    } else {
      consecutive_ = 0;
    }
  }

  // The run of overruns has reached the configured limit.
  bool overrun_fault() const noexcept {
    return max_consecutive_ > 0 && consecutive_ >= max_consecutive_;
  }
  void clear_overrun_run() noexcept { consecutive_ = 0; }

  std::uint64_t overruns() const noexcept { return overruns_; }
  std::uint64_t missed_periods() const noexcept { return missed_periods_; }
  std::uint32_t consecutive_overruns() const noexcept { return consecutive_; }
  const LatencyHistogram& wake_latency() const noexcept { return latency_; }
  const LatencyHistogram& compute_time() const noexcept { return compute_; }

 private:
  std::int64_t period_ns_ = 1'000'000;
  std::int64_t next_deadline_ns_ = 0;
  std::uint32_t max_consecutive_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t missed_periods_ = 0;
  std::uint32_t consecutive_ = 0;
  LatencyHistogram latency_;
  LatencyHistogram compute_;
};

}  // namespace pact::firmware
