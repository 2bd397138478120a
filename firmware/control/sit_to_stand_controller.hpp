// The controller tick: one entry point from a HAL sensor frame to the robot's torque commands
// and a status struct. Estimation, both agents' dynamics, the coupled contact model, the
// sit-to-stand state machine, the momentum task and the partner-aware law, in that order.
// Everything here runs in the tick unless marked "allowed at init": no allocation, no throw.
//
// This header declares the class; its members are defined in sit_to_stand_controller_impl.hpp.
// The firmware library instantiates them once for the experiment's pair (pact_icub for both
// agents, sit_to_stand_controller.cpp), so a file that uses that pair compiles only this
// declaration: instantiated in each of eight files, the members cost 20-30 s of compile time
// in each, several times that under the sanitizers. For another pair of models, include the
// _impl header in one .cpp and instantiate the class there.
#pragma once

#include <array>
#include <cstdint>

#include "control/contact_set.hpp"
#include "control/controller_config.hpp"
#include "control/coupled_dynamics.hpp"
#include "control/dual_active_set_qp.hpp"
#include "control/joint_range_bounds.hpp"
#include "control/momentum_observer.hpp"
#include "control/momentum_task.hpp"
#include "control/partner_aware_law.hpp"
#include "control/scene_contacts.hpp"
#include "control/sensor_check.hpp"
#include "control/standing_ramp.hpp"
#include "control/tick_status.hpp"
#include "estimation/base_estimator.hpp"
#include "pact/hal/clock.hpp"
#include "pact/hal/command_frame.hpp"
#include "pact/hal/sensor_frame.hpp"
#include "statemachine/sit_to_stand.hpp"
#include "trajectory/min_jerk.hpp"

namespace pact::firmware {

template <typename ModelH, typename ModelR>
class SitToStandController {
 public:
  static constexpr int kNH = ModelH::kNumJoints;
  static constexpr int kNR = ModelR::kNumJoints;
  static_assert(kNR <= kStatusMaxJoints, "status holds at most kStatusMaxJoints torques");
  using Sensors = hal::SensorFrame<kNH, kNR>;
  using Commands = hal::CommandFrame<kNR>;
  using JointsH = Eigen::Matrix<double, kNH, 1>;
  using JointsR = Eigen::Matrix<double, kNR, 1>;
  using DofsR = Eigen::Matrix<double, ModelR::kNumDofs, 1>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  explicit SitToStandController(const ControllerConfig& config) noexcept;

  // Anchors both agents' base estimates, makes the grasp, holds the CoM where it is. Call on
  // the first sensor frame, and through reset() after a fault.
  bool init(const Sensors& s) noexcept;

  // Clears latched faults and starts again from the measured state (allowed only on an
  // explicit operator request).
  bool reset(const Sensors& s) noexcept { return init(s); }

  // A fault from outside the controller (e-stop, lost device, missed deadline): latched.
  void raise_fault(std::uint32_t bits) noexcept { faults_ |= bits; }

  void tick(const Sensors& s, Commands& cmd, TickStatus& st) noexcept;

  // The QP's solves are timed on this clock for the status (nullptr: not timed). A wall clock:
  // a simulated plant's clock stands still within a tick.
  void time_solves_on(const hal::Clock* clock) noexcept { solve_clock_ = clock; }

  std::uint32_t faults() const noexcept { return faults_; }
  // Ticks on the feet whose QP ended infeasible or unfinished (the last optimal torque was held).
  std::uint64_t qp_failures() const noexcept { return qp_failures_; }
  const SitToStand& state_machine() const noexcept { return machine_; }
  const typename ModelR::Data& robot_data() const noexcept { return dR_; }
  const typename ModelH::Data& partner_data() const noexcept { return dH_; }
  const CoupledDynamics<ModelH, ModelR>& coupled() const noexcept { return coupled_; }
  // The contacts of the coupled model, in the order of the status's contact rows: all of the
  // state's, or robot-only R's own (the bar's are then a measured force, not contacts).
  const ContactSet& contacts() const noexcept { return coupled_.contacts(); }
  // The scene's contacts in the current state with the compliances of m: the partner's feet,
  // the grasps of the bar, the robot's thighs or soles (and both, seated on m's feet too). The
  // controller's own are those of its config's ContactModel.
  ContactSet scene_contacts(const ContactModel& m) const noexcept;
  // m as the contacts now use it: on the feet, m.on_feet().
  ContactModel contact_model_now(const ContactModel& m) const noexcept {
    return robot_contacts_ == RobotContacts::kFeet ? m.on_feet() : m;
  }

 private:
  void control(const Sensors& s, double dt_s, Commands& cmd) noexcept;

  // Saturation without losing the task: a joint over its limit is held at the limit and the
  // law is solved again for the others (an active set, config_.saturation_resolves rounds), so
  // that when a joint is capped the others make up the momentum rate (seated and leaning; on
  // the feet the QP holds the limits).
  void resolve_saturated(const Eigen::Matrix<double, 6, kNR>& A, const Vector6& b_H,
                         const Vector6& c, bool leaning, const JointsR& limit, JointsR tau_0,
                         JointsR weight_inv, JointsR& tau) noexcept;

  // On the feet, the law as a QP (the authors solved theirs as one; the paper's law alone has
  // no contact or joint limits):
  //   min |Delta tau + bracket|^2 + lambda^2 (tau - tau_0)^T W^-1 (tau - tau_0)
  // whose unconstrained minimizer is the law's damped weighted pseudo-inverse, subject to each
  // sole's wrench in its friction pyramid and CoP box, the torque limits, and each joint's
  // acceleration keeping it inside its range over a short horizon. An end stop's torque is not
  // in the model: every fall before this hit one (ankles, torso, knees) and the model's
  // prediction failed from there.
  void solve_on_feet(const Sensors& s, const JointsR& posture, const JointsR& tau_0,
                     const JointsR& weight_inv, JointsR& tau) noexcept;

  // The pelvis's roll and pitch (rad): its z axis turned about world x and y.
  Eigen::Vector2d base_tilt_rad() const noexcept;

  // The pelvis's roll and pitch against pelvis_reference_ at t_s, and their rates against the
  // reference's: what the base-orientation task acts on.
  struct PelvisError {
    Eigen::Vector2d angle_rad, rate_rad_s;
  };
  PelvisError pelvis_error(double t_s) const noexcept;

  // The pelvis's roll and pitch accelerations (rows of the base's acceleration map, world
  // axes) toward -k e.angle - d e.rate, as a least-squares term |h^T tau + a0 - target|^2 w.
  void add_base_orientation_task(const PelvisError& e, Eigen::Matrix<double, kNR, kNR>& P,
                                 JointsR& q) const noexcept;

  // The torso's and legs' accelerations (rows of the joints' acceleration map) toward the
  // posture's PD, each as |M_jj (h_j^T tau + a0_j - target_j)|^2 w: see StandingPostureTask.
  void add_standing_posture_task(const Sensors& s, const JointsR& posture,
                                 Eigen::Matrix<double, kNR, kNR>& P, JointsR& q) const noexcept;

  // Standing: the final state, once its CoM move has ended.
  double standing_start_s() const noexcept;
  bool standing_after_lift(double t_s) const noexcept;

  // The momentum rate the robot's wrench sensors measure (hands, soles, upper legs) and gravity.
  Vector6 measured_momentum_rate_now(const Sensors& s) const noexcept;

  // Each sole's wrench w = [f; m] (world axes, m about the sole frame's origin) is affine in
  // the torques, w = G tau + w0 (its rows of the torque maps); each row a (sole axes) keeps
  // a . w <= 0, the first keeps the normal force above its minimum.
  void add_sole_limits() noexcept;

  // q + dq h + dds h^2 / 2 inside [lower + margin, upper - margin], with dds = H tau + a0: the
  // joint decelerates before its stop, and one already past a bound stops there. Bounds beyond
  // accel_cap are left out (not near).
  void add_joint_range_limits(const Sensors& s) noexcept;

  bool estimate_ok(const Sensors& s, bool wrenches) noexcept;

  // Both agents' base from kinematics, then their full dynamics.
  bool estimate(const Sensors& s) noexcept;

  template <typename Model>
  static void dynamics_of(typename Model::Data& d) noexcept;

  // World-frame force of a wrench sample measured in the contact frame `frame` of R.
  Eigen::Vector3d world_force(const hal::WrenchSample& w,
                              typename ModelR::FrameId frame) const noexcept;

  // The same wrench in world axes, its moment about the frame's origin, which it also gives.
  WorldWrench world_wrench(const hal::WrenchSample& w,
                           typename ModelR::FrameId frame) const noexcept;

  void step_state_machine(const Sensors& s) noexcept;

  void set_robot_contacts(RobotContacts which) noexcept;

  // The midpoint of the two soles' CoP-box centres, world (the estimate's frame).
  Eigen::Vector3d support_centre_m() const noexcept;

  // sum over the hands of J_hand^T w: the measured pull of the bar as a generalized force on R.
  DofsR measured_hand_force(const Sensors& s) const noexcept;

  void set_postural_gains() noexcept;

  // The next postural reference, reached along a minimum-jerk move from the current one: a step
  // of up to 0.9 rad (the knees from state 2 to 3) would put kp * 0.9 on them at once.
  void set_posture(const PostureReference& p, double t_s) noexcept;

  void safe_commands(Commands& cmd) const noexcept;

  void fill_status(const Sensors& s, const Commands& cmd, TickStatus& st) const noexcept;

  void fill_measured_forces(const Sensors& s, TickStatus& st) const noexcept;

  ControllerConfig config_;
  LawGains<6> lean_law_;  // config_.law with the angular rows weighted by lean_angular_weight
  SitToStand machine_;
  MomentumTask task_;
  PartnerAwareLaw<6, kNR> law_;
  LawTerms<6> terms_;
  Vector6 b_H_ = Vector6::Zero();  // the partner's share of the momentum rate, this tick
  const hal::Clock* solve_clock_ = nullptr;
  std::int64_t qp_solve_ns_ = 0;
  Vector6 chi_rate_model_ = Vector6::Zero();
  MomentumObserver observer_;
  Vector6 observer_bias_ = Vector6::Zero();  // the observer's estimate, as added to c this tick
  bool standing_ = false;                    // standing_after_lift, this tick
  double standing_ramp_ = 0.0;               // standing_task_ramp, this tick
  MinJerk<3> com_reference_;
  BaseEstimator<ModelR> robot_estimator_;
  BaseEstimator<ModelH> partner_estimator_;
  typename ModelR::Data dR_;
  typename ModelH::Data dH_;
  CoupledDynamics<ModelH, ModelR> coupled_;
  typename CoupledDynamics<ModelH, ModelR>::RowsVector wrenches_;
  ContactSet grasps_;    // the mutual contacts and the bar's loop, made at init, rigid
  ContactSet contacts_;  // the scene_contacts of config_.contact_model
  // Whether the robot's IMU reported at init: its gyro then gives the base's rate on the feet.
  bool robot_gyro_ = false;
  bool reads_sensors_ = true;  // contact_model_now(config_.contact_model).from_sensors
  ContactReadings readings_;
  Eigen::Matrix<double, ModelH::kNumDofs, 1> bar_share_;  // bar_share_on_partner, this tick
  RobotContacts robot_contacts_ = RobotContacts::kUpperLegs;
  MinJerk<kNR> posture_reference_;
  MinJerk<2> pelvis_reference_;  // the pelvis's roll and pitch once standing (rad)
  JointsR kp_, torque_limit_;
  std::array<bool, kNR> arm_joint_{};  // shoulders and elbows
  std::uint32_t faults_ = 0;
  std::uint32_t limited_ = 0;
  std::uint64_t tick_count_ = 0;
  // Both soles' 9 limits and two per joint range; the torque limits are the QP's bounds.
  static constexpr int kQpRows = 2 * 9 + 2 * kNR;
  using Qp = DualActiveSetQp<kNR, kQpRows>;
  // The QP rows' keys for its warm start: each sole limit by the sole's frame and its row, each
  // joint-range bound by its joint and side.
  static constexpr int kQpKeySole = 0;
  static constexpr int kQpKeyRange = 9 * ModelR::kNumFrames;
  Qp qp_;
  typename CoupledDynamics<ModelH, ModelR>::template RowsBy<kNR> qp_G2_;  // f* = G2 tau + f_free
  typename CoupledDynamics<ModelH, ModelR>::RowsVector qp_f_free_;
  Eigen::Matrix<double, kNR, kNR> qp_H_;  // dds = H tau + a0
  JointsR qp_a0_;
  Eigen::Matrix<double, 6, kNR> qp_base_H_;  // dnu_base = H_base tau + a0_base
  Vector6 qp_base_a0_;
  typename Qp::Result qp_result_{};  // this tick's, if qp_ran_
  bool qp_ran_ = false;
  double dV_sent_ = 0.0;
  std::uint64_t qp_failures_ = 0;
  JointsR qp_last_tau_ = JointsR::Zero();  // the last optimal solve's torque, held on a failure
  bool qp_last_valid_ = false;
  double last_time_s_ = 0.0;
};

}  // namespace pact::firmware
