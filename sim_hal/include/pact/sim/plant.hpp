// The ODE-simulated plant: both agents' rigid bodies, hinges driven by simulated joint boards,
// the ground, the chair and the bar, and sensors as hardware gives them. The plant owns time:
// step() advances it by one firmware period. ODE stays behind this header (pimpl), so users
// of the plant need no ODE include.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pact/hal/command_frame.hpp"
#include "pact/hal/sensor_frame.hpp"
#include "pact/sim/plant_config.hpp"
#include "pact/sim/scene.hpp"

namespace pact::sim {

// Ground truth of the simulation, for tests and plots (never given to the firmware).
struct ContactSummary {
  int ground_contacts = 0;       // contact points with the ground this step
  int ground_contacts_feet = 0;  // of them, on a foot body
  int chair_contacts = 0;
  // Of them, on a foot body: a heel against the chair's front face (the seated robot's heels
  // are at it), which is not sitting. Their force's magnitude:
  int chair_contacts_feet = 0;
  double chair_force_feet_N = 0.0;
  double chair_normal_force_N = 0.0;  // world z: what the seat carries
  // The magnitude of the chair's whole force (a leg on its front face too).
  double chair_force_magnitude_N = 0.0;
  double max_slip_m_s = 0.0;        // fastest tangential velocity of a body at a ground contact
  double max_chair_slip_m_s = 0.0;  // the same at a chair contact
};

// Everything in the plant that evolves, for replaying a logged run from one of its ticks into a
// plant of the same scene with other settings (the convergence study). Contacts are made anew
// each step from the bodies' poses, so they need no saving.
struct PlantState {
  std::int64_t ticks = 0;
  // Per ODE body (the partner's, the robot's, then the bar): position, quaternion (w, x, y, z),
  // linear and angular velocity, world axes.
  std::vector<std::array<double, 13>> bodies;
  std::vector<double> board_torque_Nm;  // each board's lagged torque, the partner's first
};

// Where the plant's wall time goes, summed since construction.
struct PlantCost {
  double collide_s = 0.0;  // contact generation
  double solve_s = 0.0;    // dWorldStep or dWorldQuickStep
  long steps = 0;          // physics steps (substeps)
  long contact_points = 0;
  long constraint_rows = 0;  // hinges 5, welds 6, contact points 3 (one normal, two friction)
};

class Plant {
 public:
  // Builds the world (allowed to allocate; throws std::invalid_argument on a bad scene).
  Plant(const Scene& scene, const PlantConfig& config);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Commands for one agent's joints (as many as it has), kept until replaced.
  void set_commands(Agent a, const hal::JointCommand* commands, int count) noexcept;
  // One firmware period of physics.
  void step() noexcept;
  double time_s() const noexcept;
  std::int64_t time_ns() const noexcept;

  // The agent's sensors as of the last step (or the one before, with one_tick_delay).
  void read(Agent a, hal::JointSample* joints, int count, hal::WrenchSample* wrenches,
            hal::ImuSample& imu) const noexcept;

  // Ground truth.
  Eigen::Isometry3d frame_pose(Agent a, int frame) const noexcept;
  Eigen::Isometry3d base_pose(Agent a) const noexcept;
  Eigen::Vector3d center_of_mass_m(Agent a) const noexcept;
  ContactSummary contacts(Agent a) const noexcept;
  // Motor torque each board applied in the last step, N m.
  double applied_torque_Nm(Agent a, int joint) const noexcept;
  // A joint's velocity now (the child body's angular velocity relative to its parent's about
  // the joint axis, as the encoders are made), rad/s; 0 for an unknown joint.
  double joint_velocity_rad_s(Agent a, int joint) const noexcept;
  // The agent's centroidal momentum, [linear; angular about its CoM], world axes (kg m/s, kg
  // m^2/s), and the wrench sensor's last sample before any delay (sensor frame), for checking
  // a model against the plant.
  Eigen::Matrix<double, 6, 1> centroidal_momentum(Agent a) const noexcept;
  hal::WrenchSample wrench_now(Agent a, int site) const noexcept;
  // The velocity of the agent's base body (at its CoM) and its angular velocity, world axes.
  Eigen::Matrix<double, 6, 1> base_velocity(Agent a) const noexcept;
  PlantCost cost() const noexcept;
  // Host-side (allocates): for the convergence study's replays, not for a control loop.
  PlantState save_state() const;
  void restore_state(const PlantState& state);
  // Makes one board stop answering (its samples invalid, flagged lost): for fault tests.
  void silence_joint(Agent a, int joint, bool silent) noexcept;

  int num_joints(Agent a) const noexcept;
  const Scene& scene() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pact::sim
