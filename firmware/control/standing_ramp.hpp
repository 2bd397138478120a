// How far the standing tasks are switched in, since the robot began standing.
#pragma once

#include <algorithm>

namespace pact::firmware {

// 0 before standing, rising linearly to 1 over ramp_s (at once if ramp_s <= 0). Switched on in
// one tick, the pelvis and posture tasks are a step in the QP's objective while the robot
// still leans 15-25 degrees, and runs one step from falling fell there (docs/simulation.md).
inline double standing_task_ramp(double since_standing_s, double ramp_s) noexcept {
  if (since_standing_s < 0.0) return 0.0;
  if (ramp_s <= 0.0) return 1.0;
  return std::min(1.0, since_standing_s / ramp_s);
}

}  // namespace pact::firmware
