// The real clock: CLOCK_MONOTONIC, sleeping with clock_nanosleep(TIMER_ABSTIME) so that the
// loop's period does not drift with its own work. Time is counted from construction.
#pragma once

#include <cstdint>

#include "pact/hal/clock.hpp"

namespace pact::hal::posix {

class MonotonicClock final : public Clock {
 public:
  MonotonicClock() noexcept;
  std::int64_t now_ns() const noexcept override;
  // Retries after signals; returns kOk once now_ns() >= t_ns.
  Status sleep_until_ns(std::int64_t t_ns) noexcept override;

 private:
  std::int64_t origin_ns_;  // CLOCK_MONOTONIC at construction
};

}  // namespace pact::hal::posix
