// The members of SitToStandController (declared, with what each does, in
// sit_to_stand_controller.hpp). Included by the one file that instantiates a pair of models.
// Declared inline so that the compiler inlines them into each other as it did when they were
// defined in the class: without it the tick took 24.6 us instead of 19.9 (bench_tick).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "control/sit_to_stand_controller.hpp"

namespace pact::firmware {

template <typename ModelH, typename ModelR>
inline SitToStandController<ModelH, ModelR>::SitToStandController(
    const ControllerConfig& config) noexcept
    : config_(config),
      machine_(config.sit_to_stand),
      task_(config.momentum),
      observer_(config.momentum_observer) {
  set_postural_gains();
  // The task as in state 2: the angular-momentum rows (K_d, K_p, K_D) weighted, so that the
  // trunk may lean.
  lean_law_ = config_.law;
  const double w = std::clamp(config_.lean_angular_weight, 0.0, 1.0);
  lean_law_.K_d.template bottomRows<3>() *= w;
  lean_law_.K_p.template bottomRows<3>() *= w;
  lean_law_.K_D.template bottomRows<3>() *= w;
  faults_ = kFaultNotInitialized;
}

template <typename ModelH, typename ModelR>
inline bool SitToStandController<ModelH, ModelR>::init(const Sensors& s) noexcept {
  faults_ = 0;
  using FH = typename ModelH::FrameId;
  using FR = typename ModelR::FrameId;
  if (!estimate_ok(s, true)) return false;
  robot_estimator_ = {};
  partner_estimator_ = {};
  robot_gyro_ = s.robot.imu.valid;
  if (!robot_estimator_.init(FR::l_upper_leg_contact, config_.robot_anchor_R,
                             config_.robot_anchor_p_m) ||
      !partner_estimator_.init(FH::l_sole, config_.partner_anchor_R, config_.partner_anchor_p_m)) {
    faults_ |= kFaultEstimator;
    return false;
  }
  if (!estimate(s)) return false;
  grasps_.clear();
  if (config_.bar_held) {
    // Each robot hand holds the bar where a partner's hand does: one grasp per pair, the
    // partner's point placed at the robot's hand now. And the bar's loop, the robot's right
    // hand's point at its left hand now, for a model that takes it (ContactModel's
    // rigid_bar_loop). With compliant grips each grasp's force starts from the robot's hand
    // sensor, which measures the bar's internal squeeze as it is.
    const FH h_hands[2] = {FH::l_hand_contact, FH::r_hand_contact};
    const FR r_hands[2] = {config_.facing ? FR::r_hand_contact : FR::l_hand_contact,
                           config_.facing ? FR::l_hand_contact : FR::r_hand_contact};
    for (int k = 0; k < 2; ++k) {
      const int hf = static_cast<int>(h_hands[k]);
      const int rf = static_cast<int>(r_hands[k]);
      grasps_.add_mutual(hf, rf, dH_.frame_rotation[hf], dH_.frame_position_m[hf],
                         dR_.frame_position_m[rf]);
    }
    const int left = static_cast<int>(FR::l_hand_contact);
    const int right = static_cast<int>(FR::r_hand_contact);
    grasps_.add_robot_loop(left, right, dR_.frame_rotation[right], dR_.frame_position_m[right],
                           dR_.frame_position_m[left]);
  }
  set_robot_contacts(RobotContacts::kUpperLegs);
  machine_.reset(s.time_s);
  com_reference_.hold(dR_.com_position_m);
  task_.reset(ModelR::kTotalMass_kg, dR_.com_position_m, dR_.com_position_m);
  observer_.reset();
  observer_bias_.setZero();
  JointsR measured;
  for (int j = 0; j < kNR; ++j) measured(j) = s.robot.joints[j].position_rad;
  posture_reference_.hold(measured);  // from where the robot is, so nothing jumps
  set_posture(machine_.parameters().posture_rad, s.time_s);
  last_time_s_ = s.time_s;
  return true;
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::tick(const Sensors& s, Commands& cmd,
                                                       TickStatus& st) noexcept {
  ++tick_count_;
  const double dt_s = std::clamp(s.time_s - last_time_s_, 0.0, 10.0 * config_.period_s);
  last_time_s_ = s.time_s;
  if (faults_ == 0) control(s, dt_s, cmd);
  if (faults_ != 0) safe_commands(cmd);
  fill_status(s, cmd, st);
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::control(const Sensors& s, double dt_s,
                                                          Commands& cmd) noexcept {
  if (!estimate_ok(s, true) || !estimate(s)) return;
  step_state_machine(s);
  const auto ref = com_reference_.sample(s.time_s);
  task_.update(dt_s, dR_.centroidal_momentum, dR_.com_position_m, ref.position, ref.velocity,
               ref.acceleration);

  // The coupled model: all contacts, or in robot-only mode R's own contacts with the
  // measured hand wrenches as a known force.
  JointsH tau_H;
  for (int j = 0; j < kNH; ++j) tau_H(j) = s.partner.joints[j].torque_Nm;
  const bool from_sensors = reads_sensors_;
  if (config_.mode == ControlMode::kRobotOnly) {
    ContactSet own;
    for (int i = 0; i < contacts_.count(); ++i) {
      if (contacts_[i].kind == ContactKind::kRobotEnvironment) own.add(contacts_[i]);
    }
    const DofsR known = measured_hand_force(s);
    read_contacts<ModelR>(own, s.robot, dR_, config_.period_s, readings_);
    coupled_.update(own, dH_, dR_, &known, from_sensors ? &readings_ : nullptr);
  } else {
    read_contacts<ModelR>(contacts_, s.robot, dR_, config_.period_s, readings_);
    // The bar's share of the partner's hand forces (bar_share_on_partner), from both agents'
    // hand readings: with it the partner's arms are carried as the bar carries them.
    if (from_sensors)
      bar_share_ = bar_share_on_partner<ModelH>(contacts_, s.partner, dH_, readings_);
    coupled_.update(contacts_, dH_, dR_, nullptr, from_sensors ? &readings_ : nullptr,
                    from_sensors ? &bar_share_ : nullptr);
  }
  Eigen::Matrix<double, 6, kNR> A;
  Vector6 b_H, c;
  coupled_.set_partner_torques(tau_H);
  if (robot_contacts_ == RobotContacts::kFeet) {
    // The QP's torque maps, and the momentum task from them (one M^-1 and Gamma^-1 for both).
    coupled_.robot_torque_maps(qp_G2_, qp_f_free_, qp_H_, qp_a0_, qp_base_H_, qp_base_a0_);
    coupled_.momentum_task_from_maps(qp_H_, qp_a0_, qp_base_H_, qp_base_a0_, A, b_H, c);
  } else {
    coupled_.robot_momentum_task(A, b_H, c);
  }
  b_H_ = b_H;
  const bool was_standing = standing_;
  standing_ = standing_after_lift(s.time_s);
  if (standing_ && !was_standing) {
    // The pelvis's reference goes from its tilt now to upright along a minimum-jerk path over
    // the tasks' ramp, as every reference here moves: the lift ends with the pelvis still
    // 30-35 degrees forward, and a step to upright righted it faster than the CoM could follow
    // (with 5 % mass error seeds 5, 6 and 16 fell back over their heels).
    pelvis_reference_.start(base_tilt_rad(), Eigen::Vector2d::Zero(), s.time_s,
                            config_.standing_tasks_ramp_s);
  }
  standing_ramp_ =
      standing_ ? standing_task_ramp(s.time_s - standing_start_s(), config_.standing_tasks_ramp_s)
                : 0.0;
  if (standing_ && config_.momentum_observer.enabled) {
    observer_.update(measured_momentum_rate_now(s), dt_s);
    observer_bias_ = observer_.bias();
  } else {
    observer_.reset();
    observer_bias_.setZero();
  }
  c += observer_bias_;

  // Postural torque for the null space: PD toward the state's posture plus gravity.
  const JointsR posture = posture_reference_.sample(s.time_s).position;
  JointsR tau_0;
  for (int j = 0; j < kNR; ++j) {
    const hal::JointSample& x = s.robot.joints[j];
    const double kd =
        2.0 * config_.postural.damping_ratio * std::sqrt(kp_(j) * dR_.mass_matrix(6 + j, 6 + j));
    tau_0(j) =
        dR_.gravity_forces(6 + j) + kp_(j) * (posture(j) - x.position_rad) - kd * x.velocity_rad_s;
  }
  JointsR tau, weight_inv = JointsR::Ones();
  if (robot_contacts_ == RobotContacts::kUpperLegs) {
    // Normalized to a mean of 1, so that the pseudo-inverse's damping keeps the scale it has
    // unweighted (the joints' inertias are 1e-3 to 1 kg m^2: unscaled, lambda would swamp
    // the task and leave a steady CoM error).
    weight_inv = dR_.mass_matrix.diagonal().template tail<kNR>();
    weight_inv *= static_cast<double>(kNR) / weight_inv.sum();
  }
  const bool leaning = machine_.state() == SitToStandState::kMoveComForward;
  law_.compute(config_.mode, leaning ? lean_law_ : config_.law, A, b_H, c, task_.error(),
               task_.desired_rate(), task_.integral(), tau_0, weight_inv, tau, terms_);

  JointsR limit = torque_limit_;
  limited_ = 0;
  qp_result_ = {};
  qp_ran_ = false;
  qp_solve_ns_ = 0;
  if (robot_contacts_ == RobotContacts::kFeet) {
    solve_on_feet(s, posture, tau_0, weight_inv, tau);
  } else {
    resolve_saturated(A, b_H, c, leaning, limit, tau_0, weight_inv, tau);
  }
  for (int j = 0; j < kNR; ++j) {
    if (!std::isfinite(tau(j))) {
      faults_ |= kFaultCommandNonFinite;
      return;
    }
    const double limit_j = limit(j);
    if (std::abs(tau(j)) > limit_j) {
      tau(j) = std::copysign(limit_j, tau(j));
      limited_ |= 1u << j;
    }
    cmd.joints[j] = {hal::JointMode::kTorque, tau(j), 0.0};
  }
  // The wrenches the commanded (saturated) torques produce, for the status.
  coupled_.contact_wrenches(tau, wrenches_);
  chi_rate_model_.noalias() = A * tau;
  chi_rate_model_ += b_H + c;
  dV_sent_ =
      PartnerAwareLaw<6, kNR>::V_rate(leaning ? lean_law_ : config_.law, task_.error(),
                                      chi_rate_model_, task_.desired_rate(), task_.integral());
  observer_.set_prediction(chi_rate_model_ - observer_bias_);
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::resolve_saturated(
    const Eigen::Matrix<double, 6, kNR>& A, const Vector6& b_H, const Vector6& c, bool leaning,
    const JointsR& limit, JointsR tau_0, JointsR weight_inv, JointsR& tau) noexcept {
  for (int round = 0; round < config_.saturation_resolves; ++round) {
    bool over = false;
    for (int j = 0; j < kNR; ++j) {
      if (!std::isfinite(tau(j)) || (limited_ >> j & 1u) || std::abs(tau(j)) <= limit(j)) continue;
      tau_0(j) = std::copysign(limit(j), tau(j));
      weight_inv(j) = 0.0;
      limited_ |= 1u << j;
      over = true;
    }
    if (!over) break;
    law_.compute(config_.mode, leaning ? lean_law_ : config_.law, A, b_H, c, task_.error(),
                 task_.desired_rate(), task_.integral(), tau_0, weight_inv, tau, terms_);
  }
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::solve_on_feet(const Sensors& s,
                                                                const JointsR& posture,
                                                                const JointsR& tau_0,
                                                                const JointsR& weight_inv,
                                                                JointsR& tau) noexcept {
  const auto& D = law_.Delta();
  const double lambda = std::max(config_.law.pinv_damping, 1e-3);
  JointsR w_posture;
  for (int j = 0; j < kNR; ++j) {
    w_posture(j) = lambda * lambda / std::max(weight_inv(j), 1e-6);
    if (standing_ && arm_joint_[j]) w_posture(j) *= config_.standing_arm_posture_weight;
  }
  // The cost's Hessian in its lower triangle only, which is all the QP's Cholesky reads: every
  // term is a sum of w h h^T, so each is a symmetric rank update there.
  Eigen::Matrix<double, kNR, kNR> P = Eigen::Matrix<double, kNR, kNR>::Zero();
  P.template selfadjointView<Eigen::Lower>().rankUpdate(D.transpose());
  P.diagonal() += w_posture;
  JointsR q;
  q.noalias() = D.transpose() * terms_.bracket;
  q -= w_posture.cwiseProduct(tau_0);

  // qp_G2_ ... qp_base_a0_ are this tick's torque maps (control() made them with the task).
  const PelvisError pelvis = standing_ ? pelvis_error(s.time_s) : PelvisError{};
  if (standing_ && config_.base_orientation.enabled) add_base_orientation_task(pelvis, P, q);
  if (standing_ && config_.standing_posture.enabled) add_standing_posture_task(s, posture, P, q);
  qp_.clear();
  add_sole_limits();
  qp_.set_bounds(-torque_limit_, torque_limit_);
  add_joint_range_limits(s);
  const std::int64_t solve_start_ns = solve_clock_ != nullptr ? solve_clock_->now_ns() : 0;
  qp_result_ = qp_.solve(P, q, tau, config_.qp.max_iterations);
  if (solve_clock_ != nullptr) qp_solve_ns_ = solve_clock_->now_ns() - solve_start_ns;
  qp_ran_ = true;
  const auto& result = qp_result_;
  // An infeasible or unfinished QP leaves its last iterate, which is dual feasible but can be
  // far outside every bound (10^5 N m, seen with the plant at 100 solver iterations):
  // clipped, it is a bang-bang command that throws the robot off its feet. The last optimal
  // torque is held instead. Counted, not a fault: contact limits can be briefly infeasible
  // while a foot loads.
  if (result.status == Qp::Status::kOptimal) {
    qp_last_tau_ = tau;
    qp_last_valid_ = true;
  } else {
    ++qp_failures_;
    if (qp_last_valid_) tau = qp_last_tau_;
  }
  for (int j = 0; j < kNR; ++j) {
    if (std::abs(tau(j)) >= torque_limit_(j) - 1e-9) limited_ |= 1u << j;  // at a bound
  }
}

template <typename ModelH, typename ModelR>
inline auto SitToStandController<ModelH, ModelR>::pelvis_error(double t_s) const noexcept
    -> PelvisError {
  const auto ref = pelvis_reference_.sample(t_s);
  const Eigen::Vector3d omega = robot_estimator_.velocity().template segment<3>(3);
  return {base_tilt_rad() - ref.position, omega.template head<2>() - ref.velocity};
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::add_base_orientation_task(
    const PelvisError& e, Eigen::Matrix<double, kNR, kNR>& P, JointsR& q) const noexcept {
  const BaseOrientationTask& g = config_.base_orientation;
  for (int k = 0; k < 2; ++k) {
    const JointsR h = qp_base_H_.row(3 + k).transpose();
    const double target = -g.stiffness_1_s2 * e.angle_rad(k) - g.damping_1_s() * e.rate_rad_s(k);
    const double w = standing_ramp_ * g.weight;
    P.template selfadjointView<Eigen::Lower>().rankUpdate(h, w);
    q.noalias() += w * (qp_base_a0_(3 + k) - target) * h;
  }
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::add_standing_posture_task(
    const Sensors& s, const JointsR& posture, Eigen::Matrix<double, kNR, kNR>& P,
    JointsR& q) const noexcept {
  const StandingPostureTask& g = config_.standing_posture;
  for (int j = 0; j < kNR; ++j) {
    if (arm_joint_[j]) continue;  // the arms have their own standing weight
    const hal::JointSample& x = s.robot.joints[j];
    const double inertia = dR_.mass_matrix(6 + j, 6 + j);
    const double w = standing_ramp_ * g.weight * inertia * inertia;
    const double k = g.stiffness_1_s2_for(inertia);
    const double target = k * (posture(j) - x.position_rad) - 2.0 * std::sqrt(k) * x.velocity_rad_s;
    const JointsR h = qp_H_.row(j).transpose();
    P.template selfadjointView<Eigen::Lower>().rankUpdate(h, w);
    q.noalias() += w * (qp_a0_(j) - target) * h;
  }
}

template <typename ModelH, typename ModelR>
inline double SitToStandController<ModelH, ModelR>::standing_start_s() const noexcept {
  return machine_.state_entry_time_s() + machine_.parameters().com_duration_s;
}

template <typename ModelH, typename ModelR>
inline Eigen::Vector2d SitToStandController<ModelH, ModelR>::base_tilt_rad() const noexcept {
  const Eigen::Matrix3d& R = robot_estimator_.configuration().base_rotation;
  // The base's z axis in the world, (R02, R12, R22): turned about world x by the roll and
  // about world y by the pitch.
  return Eigen::Vector2d(std::atan2(-R(1, 2), R(2, 2)), std::atan2(R(0, 2), R(2, 2)));
}

template <typename ModelH, typename ModelR>
inline bool SitToStandController<ModelH, ModelR>::standing_after_lift(double t_s) const noexcept {
  return machine_.state() == SitToStandState::kLift && t_s >= standing_start_s();
}

template <typename ModelH, typename ModelR>
inline auto SitToStandController<ModelH, ModelR>::measured_momentum_rate_now(
    const Sensors& s) const noexcept -> Vector6 {
  using FR = typename ModelR::FrameId;
  using hal::WrenchSite;
  const std::pair<WrenchSite, FR> sites[hal::kNumWrenchSites] = {
      {WrenchSite::kLeftHand, FR::l_hand_contact},
      {WrenchSite::kRightHand, FR::r_hand_contact},
      {WrenchSite::kLeftFoot, FR::l_sole},
      {WrenchSite::kRightFoot, FR::r_sole},
      {WrenchSite::kLeftUpperLeg, FR::l_upper_leg_contact},
      {WrenchSite::kRightUpperLeg, FR::r_upper_leg_contact}};
  std::array<WorldWrench, hal::kNumWrenchSites> w;
  for (int i = 0; i < hal::kNumWrenchSites; ++i) {
    w[i] = world_wrench(s.robot.wrench(sites[i].first), sites[i].second);
  }
  return measured_momentum_rate(w.data(), hal::kNumWrenchSites, dR_.com_position_m,
                                ModelR::kTotalMass_kg, ModelR::kGravity_m_s2);
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::add_sole_limits() noexcept {
  const CopBox& box = config_.cop_box_m;
  const double mu = config_.qp.friction_coefficient;
  const double rows[9][6] = {{0, 0, -1, 0, 0, 0},           // f_z >= f_min
                             {1, 0, -mu, 0, 0, 0},          // f_x <= mu f_z
                             {-1, 0, -mu, 0, 0, 0},         // -f_x <= mu f_z
                             {0, 1, -mu, 0, 0, 0},          // f_y <= mu f_z
                             {0, -1, -mu, 0, 0, 0},         // -f_y <= mu f_z
                             {0, 0, -box.x_max, 0, -1, 0},  // x_cop = -m_y / f_z <= x_max
                             {0, 0, box.x_min, 0, 1, 0},    // x_cop >= x_min
                             {0, 0, -box.y_max, 1, 0, 0},   // y_cop = m_x / f_z <= y_max
                             {0, 0, box.y_min, -1, 0, 0}};  // y_cop >= y_min
  // The model's rows, not contacts_'s: robot-only, the model has R's own contacts alone.
  const ContactSet& modelled = coupled_.contacts();
  for (int i = 0; i < modelled.count(); ++i) {
    if (modelled[i].kind != ContactKind::kRobotEnvironment) continue;
    const auto G = qp_G2_.template middleRows<6>(6 * i);
    const Vector6 w0 = qp_f_free_.template segment<6>(6 * i);
    const Eigen::Matrix3d& R = dR_.frame_rotation[modelled[i].robot_frame];
    for (int k = 0; k < 9; ++k) {
      Vector6 a;
      a.template head<3>() = R * Eigen::Vector3d(rows[k][0], rows[k][1], rows[k][2]);
      a.template tail<3>() = R * Eigen::Vector3d(rows[k][3], rows[k][4], rows[k][5]);
      // a . (G tau + w0) <= bound, as the solver's n . tau >= b.
      const double bound = k == 0 ? -config_.qp.min_normal_force_N : 0.0;
      qp_.add(-(G.transpose() * a), a.dot(w0) - bound,
              kQpKeySole + 9 * modelled[i].robot_frame + k);
    }
  }
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::add_joint_range_limits(
    const Sensors& s) noexcept {
  const QpSettings& g = config_.qp;
  const auto& H = qp_H_;
  const JointsR& a0 = qp_a0_;
  const double h = g.range_horizon_s;
  for (int j = 0; j < kNR; ++j) {
    const double q = s.robot.joints[j].position_rad, dq = s.robot.joints[j].velocity_rad_s;
    const double hi = ModelR::kJointLimits[j].upper_rad - g.range_margin_rad;
    const double lo = ModelR::kJointLimits[j].lower_rad + g.range_margin_rad;
    const AccelerationBounds a = joint_range_acceleration_bounds(q, dq, lo, hi, h);
    const double amax = a.upper_rad_s2, amin = a.lower_rad_s2;
    if (amax < g.range_accel_cap_rad_s2)
      qp_.add(-H.row(j).transpose(), a0(j) - std::max(amax, -g.range_accel_cap_rad_s2),
              kQpKeyRange + 2 * j);
    if (amin > -g.range_accel_cap_rad_s2)
      qp_.add(H.row(j).transpose(), std::min(amin, g.range_accel_cap_rad_s2) - a0(j),
              kQpKeyRange + 2 * j + 1);
  }
}

template <typename ModelH, typename ModelR>
inline bool SitToStandController<ModelH, ModelR>::estimate_ok(const Sensors& s,
                                                              bool wrenches) noexcept {
  const std::uint32_t f =
      check_sensors<ModelR>(s.robot, config_.sensor_limits,
                            wrenches ? WrenchUse::kAll : WrenchUse::kNone) |
      // The partner's hand readings give the bar's share (bar_share_on_partner).
      check_sensors<ModelH>(s.partner, config_.sensor_limits, WrenchUse::kValidOnes) |
      (std::isfinite(s.time_s) ? 0u : static_cast<std::uint32_t>(kFaultSensorNonFinite));
  faults_ |= f;
  return f == 0;
}

template <typename ModelH, typename ModelR>
inline bool SitToStandController<ModelH, ModelR>::estimate(const Sensors& s) noexcept {
  JointsR sR, dsR;
  for (int j = 0; j < kNR; ++j) {
    sR(j) = s.robot.joints[j].position_rad;
    dsR(j) = s.robot.joints[j].velocity_rad_s;
  }
  JointsH sH, dsH;
  for (int j = 0; j < kNH; ++j) {
    sH(j) = s.partner.joints[j].position_rad;
    dsH(j) = s.partner.joints[j].velocity_rad_s;
  }
  if (!robot_estimator_.update(sR, dsR, dR_) || !partner_estimator_.update(sH, dsH, dH_)) {
    faults_ |= kFaultEstimator;
    return false;
  }
  // On the feet the robot's base angular velocity is its gyro's (BaseEstimator::use_gyro says
  // why). Seated it stays the thigh anchor's: the thigh rolls on the seat's edge by degrees
  // (docs/controller.md, "Base estimation"), which the kinematic pose does not see, and the
  // gyro's rate would not be the derivative of the pose the controller uses; a sole's rocking
  // is a few millidegrees, and there the two agree. The partner's rate stays kinematic: it
  // enters only the model's bias terms, not a feedback, and its gyro measurably changed
  // nothing but the lean. An IMU that reported at init and stops is a fault, as a joint's
  // sample is.
  if (robot_gyro_) {
    const hal::ImuSample& imu = s.robot.imu;
    if (!imu.valid) {
      faults_ |= kFaultSensorInvalid;
      return false;
    }
    const Eigen::Vector3d w(imu.angular_velocity_rad_s[0], imu.angular_velocity_rad_s[1],
                            imu.angular_velocity_rad_s[2]);
    if (robot_contacts_ == RobotContacts::kFeet && !robot_estimator_.use_gyro(w, dR_)) {
      faults_ |= kFaultEstimator;
      return false;
    }
  }
  // The estimators leave forward kinematics and frame Jacobians at the estimate in the Data;
  // the rest is what this tick uses of each agent (the partner needs no centroidal terms).
  ModelR::forward_velocities(robot_estimator_.velocity(), dR_);
  ModelH::forward_velocities(partner_estimator_.velocity(), dH_);
  dynamics_of<ModelR>(dR_);
  dynamics_of<ModelH>(dH_);
  ModelR::gravity_forces(dR_);
  ModelR::center_of_mass(dR_);
  ModelR::centroidal_matrix(dR_);
  ModelR::centroidal_bias(dR_);
  ModelR::centroidal_momentum(dR_);
  return true;
}

template <typename ModelH, typename ModelR>
template <typename Model>
inline void SitToStandController<ModelH, ModelR>::dynamics_of(typename Model::Data& d) noexcept {
  Model::frame_biases(d);
  Model::spatial_inertias(d);
  Model::mass_matrix(d);
  Model::factorize_mass_matrix(d);
  Model::bias_forces(d);
}

template <typename ModelH, typename ModelR>
inline Eigen::Vector3d SitToStandController<ModelH, ModelR>::world_force(
    const hal::WrenchSample& w, typename ModelR::FrameId frame) const noexcept {
  return dR_.frame_rotation[static_cast<int>(frame)] *
         Eigen::Vector3d(w.wrench[0], w.wrench[1], w.wrench[2]);
}

template <typename ModelH, typename ModelR>
inline WorldWrench SitToStandController<ModelH, ModelR>::world_wrench(
    const hal::WrenchSample& w, typename ModelR::FrameId frame) const noexcept {
  const int f = static_cast<int>(frame);
  const Eigen::Matrix3d& R = dR_.frame_rotation[f];
  WorldWrench out;
  out.position_m = dR_.frame_position_m[f];
  out.force_N = R * Eigen::Vector3d(w.wrench[0], w.wrench[1], w.wrench[2]);
  out.moment_Nm = R * Eigen::Vector3d(w.wrench[3], w.wrench[4], w.wrench[5]);
  return out;
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::step_state_machine(const Sensors& s) noexcept {
  using FR = typename ModelR::FrameId;
  using hal::WrenchSite;
  SitToStandInputs in;
  in.time_s = s.time_s;
  in.left_hand_force_x_N =
      world_force(s.robot.wrench(WrenchSite::kLeftHand), FR::l_hand_contact).x();
  in.right_hand_force_x_N =
      world_force(s.robot.wrench(WrenchSite::kRightHand), FR::r_hand_contact).x();
  in.left_foot_force_z_N = world_force(s.robot.wrench(WrenchSite::kLeftFoot), FR::l_sole).z();
  in.right_foot_force_z_N = world_force(s.robot.wrench(WrenchSite::kRightFoot), FR::r_sole).z();
  if (!machine_.step(in)) return;
  // Entering a state: its contacts, its posture, and a CoM move from where the reference is
  // now to the measured CoM plus the state's delta (as the authors' implementation does).
  const StateParameters& p = machine_.parameters();
  if (p.contacts == RobotContacts::kFeet && robot_contacts_ != RobotContacts::kFeet) {
    set_robot_contacts(RobotContacts::kFeet);
    // The soles are flat on level ground: the sole anchor's roll and pitch are zero, not what
    // the thigh-anchored estimate accumulated (the thighs roll on the seat's edge, which the
    // thigh anchor cannot see: 3.7 degrees of sole pitch at the transfer, 2.2 cm of CoM).
    robot_estimator_.reanchor(FR::l_sole, dR_, AnchorOrientation::kLevel);
    // The angular momentum was free in state 2: its integral starts again on the feet.
    task_.clear_angular_integral();
  }
  set_posture(p.posture_rad, s.time_s);
  const auto now = com_reference_.sample(s.time_s);
  // On the feet the CoM's horizontal target is the centre of the support, where the CoP has
  // the most room on every side; its height is the state's move. The design note's x and y
  // moves are from the CoM measured at the transition, which depends on the seating: on this
  // scene's (the feet drawn back under the knees) they put the lift's target 4 cm ahead of the
  // soles' centre, 1 cm inside the CoP box's front edge, and the robot held it there by leaning
  // on the bar, 45 N a hand against a yielding partner, until its ankles' torque chattered.
  Eigen::Vector3d target = dR_.com_position_m + p.com_delta_m;
  if (p.contacts == RobotContacts::kFeet) {
    const Eigen::Vector3d support = support_centre_m();
    target.x() = support.x();
    target.y() = support.y();
  }
  com_reference_.start(now.position, target, s.time_s, p.com_duration_s);
}

template <typename ModelH, typename ModelR>
inline Eigen::Vector3d SitToStandController<ModelH, ModelR>::support_centre_m() const noexcept {
  using FR = typename ModelR::FrameId;
  const CopBox& b = config_.cop_box_m;
  const Eigen::Vector3d centre(0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (FR f : {FR::l_sole, FR::r_sole}) {
    const int i = static_cast<int>(f);
    sum += dR_.frame_position_m[i] + dR_.frame_rotation[i] * centre;
  }
  return 0.5 * sum;
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::set_robot_contacts(RobotContacts which) noexcept {
  robot_contacts_ = which;
  contacts_ = scene_contacts(config_.contact_model);
  reads_sensors_ = contact_model_now(config_.contact_model).from_sensors;
  qp_last_valid_ = false;   // a torque held from other contacts would be stale
  qp_.forget_warm_start();  // and an active set of other rows
}

template <typename ModelH, typename ModelR>
inline ContactSet SitToStandController<ModelH, ModelR>::scene_contacts(
    const ContactModel& m) const noexcept {
  using FH = typename ModelH::FrameId;
  using FR = typename ModelR::FrameId;
  ContactSet set;
  set.add_partner_environment(static_cast<int>(FH::l_sole));
  set.add_partner_environment(static_cast<int>(FH::r_sole));
  const bool feet = robot_contacts_ == RobotContacts::kFeet;
  const ContactModel model = contact_model_now(m);
  const bool loop = model.rigid_bar_loop && model.rigid_grips();
  for (int i = 0; i < grasps_.count(); ++i) {
    if (grasps_[i].kind == ContactKind::kRobotLoop && !loop) continue;
    set.add(with_contact_model<ModelR>(grasps_[i], model));
  }
  auto add_robot = [&](FR f) {
    Contact c;
    c.robot_frame = static_cast<int>(f);
    set.add(with_contact_model<ModelR>(c, model));
  };
  if (!feet) {
    add_robot(FR::l_upper_leg_contact);
    add_robot(FR::r_upper_leg_contact);
  }
  if (feet || m.seated_on_feet_too) {
    add_robot(FR::l_sole);
    add_robot(FR::r_sole);
  }
  return set;
}

template <typename ModelH, typename ModelR>
inline auto SitToStandController<ModelH, ModelR>::measured_hand_force(
    const Sensors& s) const noexcept -> DofsR {
  using FR = typename ModelR::FrameId;
  DofsR f = DofsR::Zero();
  const std::pair<hal::WrenchSite, FR> hands[2] = {
      {hal::WrenchSite::kLeftHand, FR::l_hand_contact},
      {hal::WrenchSite::kRightHand, FR::r_hand_contact}};
  for (const auto& [site, frame] : hands) {
    const WorldWrench w = world_wrench(s.robot.wrench(site), frame);
    Vector6 world;
    world << w.force_N, w.moment_Nm;
    f.noalias() += dR_.frame_jacobian[static_cast<int>(frame)].transpose() * world;
  }
  return f;
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::set_postural_gains() noexcept {
  using J = typename ModelR::Joint;
  const PosturalGains& g = config_.postural;
  kp_.setZero();
  auto set = [&](J j, double k) { kp_(static_cast<int>(j)) = k; };
  set(J::torso_pitch, g.torso_Nm_rad[0]);
  set(J::torso_roll, g.torso_Nm_rad[1]);
  set(J::torso_yaw, g.torso_Nm_rad[2]);
  const J arms[2][4] = {{J::l_shoulder_pitch, J::l_shoulder_roll, J::l_shoulder_yaw, J::l_elbow},
                        {J::r_shoulder_pitch, J::r_shoulder_roll, J::r_shoulder_yaw, J::r_elbow}};
  const J legs[2][6] = {
      {J::l_hip_pitch, J::l_hip_roll, J::l_hip_yaw, J::l_knee, J::l_ankle_pitch, J::l_ankle_roll},
      {J::r_hip_pitch, J::r_hip_roll, J::r_hip_yaw, J::r_knee, J::r_ankle_pitch, J::r_ankle_roll}};
  arm_joint_.fill(false);
  for (const auto& arm : arms) {
    for (int k = 0; k < 4; ++k) {
      set(arm[k], g.arm_Nm_rad[k]);
      arm_joint_[static_cast<int>(arm[k])] = true;
    }
  }
  for (const auto& leg : legs) {
    for (int k = 0; k < 6; ++k) set(leg[k], g.leg_Nm_rad[k]);
  }
  for (int j = 0; j < kNR; ++j) {
    torque_limit_(j) = std::min(config_.torque_limit_Nm, ModelR::kJointLimits[j].effort_Nm);
  }
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::set_posture(const PostureReference& p,
                                                              double t_s) noexcept {
  using J = typename ModelR::Joint;
  JointsR target = JointsR::Zero();
  auto set = [&](J j, double v) { target(static_cast<int>(j)) = v; };
  set(J::torso_pitch, p.torso_pitch);
  for (const auto& [sp, sr, sy, el] :
       {std::array<J, 4>{J::l_shoulder_pitch, J::l_shoulder_roll, J::l_shoulder_yaw, J::l_elbow},
        std::array<J, 4>{J::r_shoulder_pitch, J::r_shoulder_roll, J::r_shoulder_yaw, J::r_elbow}}) {
    set(sp, p.shoulder_pitch);
    set(sr, p.shoulder_roll);
    set(sy, p.shoulder_yaw);
    set(el, p.elbow);
  }
  for (const auto& [hp, hr, kn, ap] :
       {std::array<J, 4>{J::l_hip_pitch, J::l_hip_roll, J::l_knee, J::l_ankle_pitch},
        std::array<J, 4>{J::r_hip_pitch, J::r_hip_roll, J::r_knee, J::r_ankle_pitch}}) {
    set(hp, p.hip_pitch);
    set(hr, p.hip_roll);
    set(kn, p.knee);
    set(ap, p.ankle_pitch);
  }
  // Some of the design note's postures lie beyond this model's stops (the state-3 elbow):
  // a reference there only pushes the joint into its stop and past the QP's range margin,
  // which then asks for the opposite. So the references stay posture_limit_margin_rad inside.
  const double m = config_.posture_limit_margin_rad;
  for (int j = 0; j < kNR; ++j) {
    const auto& l = ModelR::kJointLimits[j];
    target(j) = l.upper_rad - l.lower_rad > 2.0 * m
                    ? std::clamp(target(j), l.lower_rad + m, l.upper_rad - m)
                    : 0.5 * (l.lower_rad + l.upper_rad);
  }
  const JointsR from = posture_reference_.sample(t_s).position;
  posture_reference_.start(from, target, t_s, config_.posture_transition_s);
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::safe_commands(Commands& cmd) const noexcept {
  for (int j = 0; j < kNR; ++j) {
    cmd.joints[j] = {hal::JointMode::kDamping, 0.0, config_.safe_damping_Nm_s_rad};
  }
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::fill_status(const Sensors& s, const Commands& cmd,
                                                              TickStatus& st) const noexcept {
  st.tick = tick_count_;
  st.time_s = s.time_s;
  st.state = machine_.state();
  st.mode = config_.mode;
  st.faults = faults_;
  st.safe_state = faults_ != 0;
  st.torque_limited_joints = limited_;
  st.alpha = terms_.alpha;
  st.V = terms_.V;
  st.dV_predicted = terms_.dV_predicted;
  st.dV_sent = dV_sent_;
  st.qp_iterations = qp_result_.iterations;
  st.qp_active_constraints = qp_result_.active;
  st.qp_warm_constraints = qp_result_.warm;
  st.qp_optimal = qp_ran_ && qp_result_.status == Qp::Status::kOptimal;
  st.qp_solve_time_s = 1e-9 * static_cast<double>(qp_solve_ns_);
  for (int k = 0; k < 6; ++k) {
    st.chi[k] = dR_.centroidal_momentum(k);
    st.chi_desired[k] = task_.desired()(k);
    st.chi_error[k] = task_.error()(k);
    st.chi_rate_model[k] = chi_rate_model_(k);
    st.momentum_rate_bias[k] = observer_bias_(k);
    st.partner_momentum_rate[k] = b_H_(k);
  }
  const auto ref = com_reference_.sample(s.time_s);
  for (int k = 0; k < 3; ++k) {
    st.com_m[k] = dR_.com_position_m(k);
    st.com_desired_m[k] = ref.position(k);
  }
  const ContactSet& modelled = coupled_.contacts();  // the rows of wrenches_
  st.contact_count = modelled.count();
  for (int i = 0; i < kMaxContacts; ++i) {
    st.contact_kinds[i] = i < modelled.count() ? modelled[i].kind : ContactKind::kRobotEnvironment;
  }
  for (int k = 0; k < kMaxConstraintRows; ++k) {
    st.contact_wrenches[k] = k < wrenches_.size() ? wrenches_(k) : 0.0;
  }
  st.dropped_pivots = coupled_.dropped_pivots();
  fill_measured_forces(s, st);
  st.num_joints = kNR;
  for (int j = 0; j < kNR; ++j) {
    st.torque_command_Nm[j] =
        cmd.joints[j].mode == hal::JointMode::kTorque ? cmd.joints[j].setpoint : 0.0;
  }
  st.transitions = static_cast<std::uint32_t>(machine_.log().count());
}

template <typename ModelH, typename ModelR>
inline void SitToStandController<ModelH, ModelR>::fill_measured_forces(
    const Sensors& s, TickStatus& st) const noexcept {
  using FR = typename ModelR::FrameId;
  using hal::WrenchSite;
  const Eigen::Vector3d hands[2] = {
      world_force(s.robot.wrench(WrenchSite::kLeftHand), FR::l_hand_contact),
      world_force(s.robot.wrench(WrenchSite::kRightHand), FR::r_hand_contact)};
  for (int h = 0; h < 2; ++h) {
    for (int k = 0; k < 3; ++k) st.hand_force_world_N[h][k] = hands[h](k);
  }
  st.foot_force_z_world_N = {world_force(s.robot.wrench(WrenchSite::kLeftFoot), FR::l_sole).z(),
                             world_force(s.robot.wrench(WrenchSite::kRightFoot), FR::r_sole).z()};
  st.seat_force_z_world_N =
      world_force(s.robot.wrench(WrenchSite::kLeftUpperLeg), FR::l_upper_leg_contact).z() +
      world_force(s.robot.wrench(WrenchSite::kRightUpperLeg), FR::r_upper_leg_contact).z();
  const double cos_tilt = robot_estimator_.configuration().base_rotation(2, 2);
  st.base_tilt_rad = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
}

}  // namespace pact::firmware
