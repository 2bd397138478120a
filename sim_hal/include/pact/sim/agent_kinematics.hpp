// Forward kinematics straight from an AgentModel's tables: where the plant puts each body at
// start, and what the scene builder uses to place chair, agents and bar.
#pragma once

#include <Eigen/Geometry>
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

}  // namespace pact::sim
