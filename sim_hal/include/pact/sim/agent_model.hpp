// One agent's rigid-body model as the simulated plant needs it: bodies with joint-aligned
// frames, frames, collision shapes and joint limits, copied from the generated constant
// tables (no URDF is read at run time). Host-side plain data, built once before the plant.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pact::sim {

struct BodySpec {
  int parent = -1;                        // body index; -1 for the floating base
  std::array<double, 9> parent_R_body{};  // row-major, at zero joint position
  std::array<double, 3> parent_p_body_m{};
  double mass_kg = 0.0;
  std::array<double, 3> com_m{};         // in the body frame
  std::array<double, 6> inertia_kgm2{};  // xx, xy, xz, yy, yz, zz about the CoM, body axes
};

struct FrameSpec {
  std::string name;
  int body = 0;
  std::array<double, 9> body_R_frame{};
  std::array<double, 3> body_p_frame_m{};
};

enum class ShapeKind { kBox, kCylinder, kSphere };
struct ShapeSpec {
  int body = 0;
  ShapeKind kind = ShapeKind::kBox;
  std::array<double, 3> size_m{};  // box: x y z; cylinder: radius, length along z; sphere: radius
  std::array<double, 9> body_R_shape{};
  std::array<double, 3> body_p_shape_m{};
};

struct JointSpec {
  std::string name;
  double lower_rad = 0.0, upper_rad = 0.0, effort_Nm = 0.0;
};

// Body k > 0 turns about the z axis of its own frame by joint k - 1.
struct AgentModel {
  std::string name;
  std::vector<BodySpec> bodies;
  std::vector<int> topological_order;  // parents before children
  std::vector<FrameSpec> frames;
  std::vector<ShapeSpec> shapes;
  std::vector<JointSpec> joints;

  int frame(const std::string& frame_name) const {  // -1 if absent
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
      if (frames[i].name == frame_name) return i;
    }
    return -1;
  }
};

// Copies a generated model's tables (its `Model` facade) into an AgentModel.
template <typename Model>
AgentModel describe_agent() {
  AgentModel a;
  a.name = Model::kModelName;
  for (const auto& b : Model::kBodies) {
    BodySpec s;
    s.parent = b.parent;
    for (int k = 0; k < 9; ++k) s.parent_R_body[k] = b.parent_R_body[k];
    for (int k = 0; k < 3; ++k) s.parent_p_body_m[k] = b.parent_p_body_m[k];
    s.mass_kg = b.mass_kg;
    for (int k = 0; k < 3; ++k) s.com_m[k] = b.com_m[k];
    for (int k = 0; k < 6; ++k) s.inertia_kgm2[k] = b.inertia_kgm2[k];
    a.bodies.push_back(s);
  }
  for (int k : Model::kTopologicalOrder) a.topological_order.push_back(k);
  for (const auto& f : Model::kFrames) {
    FrameSpec s;
    s.name = f.name;
    s.body = f.body;
    for (int k = 0; k < 9; ++k) s.body_R_frame[k] = f.body_R_frame[k];
    for (int k = 0; k < 3; ++k) s.body_p_frame_m[k] = f.body_p_frame_m[k];
    a.frames.push_back(s);
  }
  for (const auto& c : Model::kCollisions) {
    ShapeSpec s;
    s.body = c.body;
    s.kind = c.shape == Model::Shape::kBox        ? ShapeKind::kBox
             : c.shape == Model::Shape::kCylinder ? ShapeKind::kCylinder
                                                  : ShapeKind::kSphere;
    for (int k = 0; k < 3; ++k) s.size_m[k] = c.size_m[k];
    for (int k = 0; k < 9; ++k) s.body_R_shape[k] = c.body_R_shape[k];
    for (int k = 0; k < 3; ++k) s.body_p_shape_m[k] = c.body_p_shape_m[k];
    a.shapes.push_back(s);
  }
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& l = Model::kJointLimits[j];
    a.joints.push_back({Model::kJointNames[j], l.lower_rad, l.upper_rad, l.effort_Nm});
  }
  return a;
}

}  // namespace pact::sim
