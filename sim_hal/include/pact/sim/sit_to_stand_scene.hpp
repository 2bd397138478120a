// The experiment's world: the robot seated on a chair of fitting height with its soles flat on
// the ground, the partner standing in front of it, facing it, its hands on a bar that the
// robot holds too. Built from the two agents' models only.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "pact/sim/scene.hpp"

namespace pact::sim {

struct SceneOptions {
  double friction = 1.0 / 3.0;
  bool bar = true;  // false: no bar, no partner contact (the partner stands apart)
  // Each robot link's mass and inertia scaled by 1 +- this (signs alternate from a seeded
  // shuffle): the controller's model is then wrong by that much on every link.
  double robot_mass_error = 0.0;
  unsigned robot_mass_error_seed = 7;
};

// Throws std::invalid_argument (naming the model and the problem) if a model lacks the frames
// the experiment needs or the partner cannot reach the bar.
Scene make_sit_to_stand_scene(const AgentModel& partner, const AgentModel& robot,
                              const SceneOptions& options = {});

// World pose of a named frame of an agent at the scene's start.
Eigen::Isometry3d start_pose(const Scene& scene, Agent agent, const std::string& frame);

}  // namespace pact::sim
