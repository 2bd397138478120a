// The one source of time the firmware reads. A real backend sleeps on CLOCK_MONOTONIC; the
// simulated plant owns time instead and advances its physics when the loop sleeps, so that a
// simulated run is deterministic and in lockstep with the tick.
#pragma once

#include <cstdint>

#include "pact/hal/status.hpp"

namespace pact::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // Time since the backend started, in ns.
  virtual std::int64_t now_ns() const noexcept = 0;
  // Returns when now_ns() >= t_ns (at once if it already is).
  virtual Status sleep_until_ns(std::int64_t t_ns) noexcept = 0;
};

}  // namespace pact::hal
