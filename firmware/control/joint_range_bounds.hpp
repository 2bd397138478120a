// The acceleration a joint may have this tick so that it can still stop inside its range: the
// bounds of the QP's range rows. Free of the controller so that tests can reach it.
#pragma once

#include <algorithm>

namespace pact::firmware {

struct AccelerationBounds {
  double lower_rad_s2, upper_rad_s2;
};

// With constant acceleration a over the horizon h_s, q + dq h + a h^2 / 2 stays in
// [lower_rad, upper_rad] (the stops less the margin). A joint already past a bound (pulled there
// by its posture, by the partner through the bar, or resting on its stop) is asked only not to go
// further, that is to stop within h: not to be back inside at once. Getting back within h from
// 0.05 rad past the bound takes 10 rad/s^2, which in the closed chain of feet, arms and bar
// costs tens of N m on every joint of the loop; asked of an elbow on its stop it made the QP's
// solution jump from tick to tick until the lift fell.
inline AccelerationBounds joint_range_acceleration_bounds(double q_rad, double dq_rad_s,
                                                          double lower_rad, double upper_rad,
                                                          double h_s) noexcept {
  const double reach = 2.0 / (h_s * h_s);
  const double stop = -dq_rad_s / h_s;  // the acceleration that stops the joint within h
  AccelerationBounds b;
  b.upper_rad_s2 = std::max(reach * (upper_rad - q_rad - dq_rad_s * h_s), std::min(0.0, stop));
  b.lower_rad_s2 = std::min(reach * (lower_rad - q_rad - dq_rad_s * h_s), std::max(0.0, stop));
  return b;
}

}  // namespace pact::firmware
