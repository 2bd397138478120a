// Conversions between Eigen and ODE's row-major 3 x 4 rotation storage, and the small pose
// helpers the plant needs. Private to sim_hal.
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>

namespace pact::sim::detail {

inline Eigen::Matrix3d to_matrix(const std::array<double, 9>& r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return m;
}
inline Eigen::Vector3d to_vector(const std::array<double, 3>& v) {
  return {v[0], v[1], v[2]};
}

inline void to_ode(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = R(i, j);
    out[4 * i + 3] = 0.0;
  }
}
inline Eigen::Matrix3d rotation_of(dBodyID b) {
  const dReal* r = dBodyGetRotation(b);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
  }
  return m;
}
inline Eigen::Vector3d vec(const dReal* p) {
  return {p[0], p[1], p[2]};
}

inline Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d m;
  const double c = std::cos(a), s = std::sin(a);
  m << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

}  // namespace pact::sim::detail
