// How far the robot's pelvis leans, from its pose in the world (the plant's truth): the tilt, the
// angle of its z axis from the vertical, and the signed pitch, that angle about world y.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pact::demo {

inline double tilt_of(const Eigen::Isometry3d& T) {
  return std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
}

// > 0: the z axis leans toward world +x, forward for the seated robot (toward the partner).
inline double pitch_of(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(0, 2), T.linear()(2, 2));
}

}  // namespace pact::demo
