// What the simulated world holds at start: the two agents (models and initial poses), the
// chair, the bar and its grasps, and the contact properties. Plain host-side data; a scene
// builder (sit_to_stand_scene.hpp) makes the experiment's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "pact/hal/sensor_frame.hpp"
#include "pact/sim/agent_model.hpp"

namespace pact::sim {

enum class Agent : int { kPartner = 0, kRobot = 1 };

struct AgentPose {
  Eigen::Matrix3d base_R = Eigen::Matrix3d::Identity();  // world_R_base
  Eigen::Vector3d base_p_m = Eigen::Vector3d::Zero();
  std::vector<double> joints_rad;
};

// Where an agent's sensors sit: a frame index per hal::WrenchSite (-1: no sensor there) and
// the IMU's frame.
struct SensorSites {
  std::array<int, hal::kNumWrenchSites> wrench_frame{-1, -1, -1, -1, -1, -1};
  int imu_frame = -1;
};

struct AgentSetup {
  AgentModel model;
  AgentPose pose;
  SensorSites sites;
};

// A rigid weld of a robot frame to the bar and of a partner frame to the bar, made at start at
// the poses the scene gives.
struct Grasp {
  int robot_frame = -1;
  int partner_frame = -1;
};

struct Scene {
  AgentSetup partner, robot;
  bool has_chair = true;
  Eigen::Vector3d chair_center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d chair_size_m = Eigen::Vector3d::Zero();
  bool has_bar = true;
  std::vector<Grasp> grasps;
  double bar_mass_kg = 0.3;
  double bar_radius_m = 0.015;
  double friction = 1.0 / 3.0;  // Coulomb coefficient of every contact (design note, simulation)

  const AgentSetup& agent(Agent a) const { return a == Agent::kRobot ? robot : partner; }
};

}  // namespace pact::sim
