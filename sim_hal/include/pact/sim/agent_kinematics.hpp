// Forward kinematics straight from an AgentModel's tables: where the plant puts each body at
// start, and what the scene builder uses to place chair, agents and bar.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pact/sim/agent_model.hpp"
#include "pact/sim/scene.hpp"

namespace pact::sim {

inline Eigen::Isometry3d table_pose(const std::array<double, 9>& R,
                                    const std::array<double, 3>& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  T.translation() << p[0], p[1], p[2];
  return T;
}

// World pose of every body's (joint-aligned) frame.
inline std::vector<Eigen::Isometry3d> body_poses(const AgentModel& m, const AgentPose& pose) {
  std::vector<Eigen::Isometry3d> T(m.bodies.size(), Eigen::Isometry3d::Identity());
  for (int k : m.topological_order) {
    const BodySpec& b = m.bodies[k];
    if (b.parent < 0) {
      T[k].linear() = pose.base_R;
      T[k].translation() = pose.base_p_m;
      continue;
    }
    T[k] = T[b.parent] * table_pose(b.parent_R_body, b.parent_p_body_m) *
           Eigen::AngleAxisd(pose.joints_rad[k - 1], Eigen::Vector3d::UnitZ());
  }
  return T;
}

inline Eigen::Isometry3d frame_pose(const AgentModel& m, const std::vector<Eigen::Isometry3d>& T,
                                    int frame) {
  const FrameSpec& f = m.frames[frame];
  return T[f.body] * table_pose(f.body_R_frame, f.body_p_frame_m);
}

inline Eigen::Isometry3d shape_pose(const std::vector<Eigen::Isometry3d>& T, const ShapeSpec& s) {
  return T[s.body] * table_pose(s.body_R_shape, s.body_p_shape_m);
}

// Lowest world z of a collision shape at pose T.
inline double lowest_point_z(const ShapeSpec& s, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  const double cz = T.translation().z();
  switch (s.kind) {
    case ShapeKind::kSphere:
      return cz - s.size_m[0];
    case ShapeKind::kCylinder: {
      const double az = std::abs(R(2, 2));
      return cz - 0.5 * s.size_m[1] * az - s.size_m[0] * std::sqrt(std::max(0.0, 1.0 - az * az));
    }
    case ShapeKind::kBox:
    default: {
      double ext = 0.0;
      for (int k = 0; k < 3; ++k) ext += 0.5 * s.size_m[k] * std::abs(R(2, k));
      return cz - ext;
    }
  }
}

// Lowest world z of the part of a collision shape whose world x lies in [x_min, x_max], from
// points sampled on its surface (within 0.1 mm for the shapes of this model); +inf
// if no part of it is in that range. The chair needs this: an inclined thigh is lowest at the
// knee, beyond the chair's front edge, and a chair top there would leave the robot in the air.
inline double lowest_point_z_within_x(const ShapeSpec& s, const Eigen::Isometry3d& T, double x_min,
                                      double x_max) {
  constexpr int kAround = 72, kAlong = 65;
  double lowest = INFINITY;
  auto consider = [&](const Eigen::Vector3d& local) {
    const Eigen::Vector3d w = T * local;
    if (w.x() >= x_min && w.x() <= x_max) lowest = std::min(lowest, w.z());
  };
  for (int i = 0; i < kAround; ++i) {
    const double a = 2.0 * M_PI * i / kAround;
    for (int k = 0; k < kAlong; ++k) {
      const double u = -0.5 + static_cast<double>(k) / (kAlong - 1);  // -1/2 .. 1/2
      switch (s.kind) {
        case ShapeKind::kSphere: {
          const double polar = M_PI * (u + 0.5);
          consider(s.size_m[0] * Eigen::Vector3d(std::sin(polar) * std::cos(a),
                                                 std::sin(polar) * std::sin(a), std::cos(polar)));
          break;
        }
        case ShapeKind::kCylinder:  // axis local z, radius size_m[0], length size_m[1]
          consider({s.size_m[0] * std::cos(a), s.size_m[0] * std::sin(a), u * s.size_m[1]});
          break;
        case ShapeKind::kBox:
        default: {  // the four long edges along each axis are enough for the lowest point
          const int axis = i % 3;
          const double c1 = (i / 3) % 2 ? 0.5 : -0.5, c2 = (i / 6) % 2 ? 0.5 : -0.5;
          Eigen::Vector3d q;
          q(axis) = u * s.size_m[axis];
          q((axis + 1) % 3) = c1 * s.size_m[(axis + 1) % 3];
          q((axis + 2) % 3) = c2 * s.size_m[(axis + 2) % 3];
          consider(q);
          break;
        }
      }
    }
  }
  return lowest;
}

}  // namespace pact::sim
