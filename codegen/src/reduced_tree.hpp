// The URDF reduced to what the firmware computes with: one rigid body per actuated joint plus
// the floating base, every other link merged into the body it is rigidly attached to.
//
// Each body's frame is "joint aligned": its origin is on the joint axis and its z axis is the
// axis, so the generated code only ever rotates about z. Inertias, frames and collision shapes
// are re-expressed in these frames.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "description.hpp"

namespace pact::codegen {

struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // a_R_b
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // origin of b in a, m
  RigidTransform operator*(const RigidTransform& o) const { return {R * o.R, R * o.p + p}; }
};

struct Body {
  std::string link;   // the URDF link that moves with the joint (the base link for body 0)
  std::string joint;  // the actuated joint ("" for the base)
  int parent = -1;    // body index; -1 for the base
  RigidTransform parent_X_body;  // at q = 0, in the parent's joint-aligned frame
  double lower_rad = 0, upper_rad = 0, effort_Nm = 0, velocity_rad_s = 0;
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();         // in the body frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about the CoM, body frame
  std::vector<std::string> links;                          // all URDF links merged into this body
};

struct Frame {
  std::string name;
  int body = 0;
  RigidTransform body_X_frame;
};

enum class Shape { kBox, kCylinder, kSphere };

struct Collision {
  std::string link;
  int body = 0;
  Shape shape = Shape::kBox;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius length 0;
                                                     // sphere: radius 0 0
  RigidTransform body_X_shape;
};

// A movable URDF joint that is not actuated: held at the description's 'lock' value, or at 0.
struct LockedJoint {
  std::string name;
  double position = 0;  // rad or m
  bool explicit_lock = false;
};

struct ReducedTree {
  std::string urdf_name;         // the <robot name=...>
  std::vector<Body> bodies;      // body 0 = base, body j + 1 = actuated joint j
  std::vector<int> topological;  // body indices, parents before children
  std::vector<Frame> frames;     // in the description's order
  std::vector<Collision> collisions;
  std::vector<LockedJoint> locked;  // every locked joint of the model, by name
  double total_mass_kg = 0;
  std::vector<std::string> warnings;  // "<file>:<line>: <problem>", for stderr
};

// Throws std::runtime_error("<file>[:<line>]: <problem naming the element>") on the first
// problem in the URDF or the description.
ReducedTree reduce(const Description& description);

}  // namespace pact::codegen
