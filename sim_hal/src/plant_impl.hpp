// The plant's private state: ODE handles, per-agent bookkeeping, the contact feedback pool
// and the sensor noise. Sized at construction; stepping allocates nothing of its own.
#pragma once

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <random>
#include <vector>

#include "joint_board.hpp"
#include "pact/sim/plant.hpp"

namespace pact::sim {

struct GeomInfo {
  enum Kind { kGround, kChair, kAgent } kind = kGround;
  int agent = -1;
  int body = -1;
};

// A contact joint made this substep whose feedback lands on an agent body.
struct ContactRecord {
  dJointFeedback feedback{};
  int agent = -1;
  int body = -1;
  bool agent_is_body1 = true;
  GeomInfo::Kind other = GeomInfo::kGround;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
};

struct Weld {
  dJointID joint = nullptr;
  int body = -1;  // the agent body (ODE body 1 of the weld)
};

// A compliant grip applied as forces (GripCompliance): where the hand's grasp point sits in
// its body and in the bar, and the body's orientation relative to the bar, at start.
struct GripSpring {
  int body = -1;
  Eigen::Vector3d body_point_m = Eigen::Vector3d::Zero();  // from the body's CoM, body axes
  Eigen::Vector3d bar_point_m = Eigen::Vector3d::Zero();   // from the bar's CoM, bar axes
  Eigen::Matrix3d bar_R_body = Eigen::Matrix3d::Identity();
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    // on the hand this step, world axes
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  // about the grasp point
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();    // the grasp point, world
};

struct AgentSamples {
  std::vector<hal::JointSample> joints;
  std::array<hal::WrenchSample, hal::kNumWrenchSites> wrenches{};
  hal::ImuSample imu{};
};

struct AgentSim {
  const AgentSetup* setup = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<Eigen::Vector3d> com_local;  // body CoM in the body frame
  std::vector<dJointID> hinges;            // joint j moves body j + 1
  std::vector<Eigen::Matrix3d> parent_R_body0;
  std::vector<JointBoard> boards;
  std::vector<hal::JointCommand> commands;
  std::vector<double> applied_Nm;
  std::vector<double> joint_q, joint_dq;
  std::vector<char> silent;
  std::vector<int> site_of_body;  // hal::WrenchSite of the sensor the body carries, or -1
  std::vector<int> foot_bodies;
  std::vector<GeomInfo> geom_info;
  dSpaceID space = nullptr;
  std::array<dJointFeedback, 8> weld_feedback{};
  std::vector<Weld> welds;
  std::vector<GripSpring> grips;

  // The last substep's wrench per site (world axes, torque about the site's frame origin).
  std::array<Eigen::Vector3d, hal::kNumWrenchSites> site_force{}, site_torque{};
  ContactSummary contact_summary{};
  Eigen::Vector3d imu_velocity_prev = Eigen::Vector3d::Zero();
  bool imu_velocity_valid = false;
  // Constant sensor biases, drawn once.
  std::vector<double> position_bias, torque_bias;
  std::array<std::array<double, 3>, hal::kNumWrenchSites> force_bias{};

  AgentSamples samples_now, samples_prev;

  void clear_accumulators() {
    for (auto& f : site_force) f.setZero();
    for (auto& t : site_torque) t.setZero();
  }
};

class SensorNoiseSource {
 public:
  void seed(const SensorNoise& n) {
    config_ = n;
    rng_.seed(n.seed);
  }
  double gauss(double sigma) {
    if (!config_.enabled || sigma <= 0.0) return 0.0;
    return sigma * normal_(rng_);
  }
  void draw_biases(AgentSim& a) {
    const std::size_t n = a.setup->model.joints.size();
    a.position_bias.assign(n, 0.0);
    a.torque_bias.assign(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      a.position_bias[j] = gauss(config_.position_bias_rad);
      a.torque_bias[j] = gauss(config_.torque_bias_Nm);
    }
    for (auto& b : a.force_bias) {
      for (double& x : b) x = gauss(config_.force_bias_N);
    }
  }
  const SensorNoise& config() const { return config_; }

 private:
  SensorNoise config_{};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

struct Plant::Impl {
  Impl(const Scene& s, const PlantConfig& c);
  ~Impl();

  void build_agent(AgentSim& s, const AgentSetup& setup, int index);
  void build_environment();
  void build_bar();
  void update_joint_state(AgentSim& s) noexcept;
  // Joint j's rate: the child body's angular velocity relative to its parent's, about the
  // joint axis (the child's z), as the encoders are made.
  static double joint_rate_rad_s(const AgentSim& s, int j,
                                 const Eigen::Matrix3d& world_R_child) noexcept;
  void apply_board_torques(AgentSim& s) noexcept;
  void apply_grip_forces(AgentSim& s) noexcept;
  void step() noexcept;
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void collide(dGeomID a, dGeomID b) noexcept;
  void accumulate_wrenches(bool last_substep) noexcept;
  void sample_sensors(AgentSim& s) noexcept;
  Eigen::Isometry3d body_frame_pose(const AgentSim& s, int body) const noexcept;

  double step_s() const noexcept { return config.period_s / config.solver.substeps; }

  Scene scene;
  PlantConfig config;
  double contact_erp = 0.0, contact_cfm = 0.0;  // from the contact material and the step
  long rows_without_contacts = 0;               // the hinges' and welds' constraint rows
  PlantCost cost{};
  dThreadingImplementationID threading = nullptr;
  dThreadingThreadPoolID thread_pool = nullptr;
  using Clock = std::chrono::steady_clock;
  dWorldID world = nullptr;
  dSpaceID env_space = nullptr;
  dJointGroupID contact_group = nullptr;
  dBodyID bar = nullptr;
  std::array<GeomInfo, 2> env_info{};
  std::array<AgentSim, 2> agents{};  // [partner, robot], as Agent numbers them

  static constexpr int kMaxContacts = 256;
  std::array<ContactRecord, kMaxContacts> contact_pool{};
  struct ContactList {
    int count = 0;
    void clear() { count = 0; }
  } contacts;
  long contacts_dropped = 0;  // beyond the pool: made, but not measured

  SensorNoiseSource noise;
  std::int64_t ticks = 0;
  unsigned long solver_seed = 0;  // ODE's shuffling state for this plant
};

}  // namespace pact::sim
