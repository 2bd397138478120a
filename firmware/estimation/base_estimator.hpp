// Floating-base estimation from kinematics: the base pose and the mixed base velocity follow from
// the joint positions and velocities and one contact frame, the anchor, that is assumed fixed in
// the world (seated: an upper-leg contact frame; after the contact switch: a sole).
//
// Header-only, templated on a generated model type (`pact::model::<name>::Model`). Real-time safe:
// no heap, no exceptions, no locks; the caller's `Model::Data` is the only workspace.
//
// Math. With the joints s known, forward kinematics with the base at identity gives base_T_anchor,
// so world_T_base = world_T_anchor * inverse(base_T_anchor). The velocity is the one for which the
// anchor has zero twist, J_anchor nu = 0, with nu = [v_B; w_B; ds] (mixed: base origin velocity
// and angular velocity, both in world axes). The anchor Jacobian's base columns are
// [[I, -skew(r)], [0, I]] with r = p_anchor - p_B (world), so
//   angular: w_B + J_ang,s ds = 0                 =>  w_B = -J_ang,s ds
//   linear:  v_B - skew(r) w_B + J_lin,s ds = 0   =>  v_B = r x w_B - J_lin,s ds
// where J_*,s are the joint columns of the anchor Jacobian at the estimated pose (world axes).
// use_gyro replaces w_B by the IMU's measured rate less its joints' share, for an anchor that
// turns on a compliant contact; v_B then follows from the same linear row.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>

namespace pact::firmware {

// How reanchor takes the next anchor's world orientation.
enum class AnchorOrientation : unsigned char {
  kFromEstimate,  // as the current estimate has it: no jump anywhere
  kLevel,         // flat on level ground: z up, the estimate's heading
};

template <typename Model>
class BaseEstimator {
 public:
  using FrameId = typename Model::FrameId;
  using Configuration = typename Model::Configuration;
  using Data = typename Model::Data;
  using JointVector = Eigen::Matrix<double, Model::kNumJoints, 1>;
  using DofVector = Eigen::Matrix<double, Model::kNumDofs, 1>;

  // Anchor: the frame assumed fixed, and its world pose. Call once at init (or on reset).
  // world_R_anchor must be a rotation to 1e-6 (it is re-orthonormalized); returns false, and
  // changes nothing, on a non-finite pose, a matrix that is no rotation or an unknown frame.
  // The current estimate (configuration(), velocity()) is kept until the next successful update.
  bool init(FrameId anchor, const Eigen::Matrix3d& world_R_anchor,
            const Eigen::Vector3d& world_p_anchor) noexcept {
    if (!valid_frame(anchor) || !world_p_anchor.allFinite() || !is_rotation(world_R_anchor)) {
      return false;
    }
    anchor_ = anchor;
    world_R_anchor_ = orthonormalized(world_R_anchor);
    world_p_anchor_ = world_p_anchor;
    initialized_ = true;
    has_estimate_ = false;  // the estimate, if any, belongs to the previous anchor
    return true;
  }

  // Per tick: from joint positions/velocities (rad, rad/s) compute the base pose and the mixed
  // base velocity [dp_B (m/s); omega_B (rad/s)], both in world axes, such that the anchor frame
  // stays at its world pose with zero velocity. Runs forward kinematics twice (base at identity,
  // then at the estimate) and the frame Jacobians; on success `d` holds forward kinematics and
  // frame Jacobians at configuration(), ready for the rest of the tick.
  // Returns false, leaving the previous estimate, before init or on non-finite input (then `d` is
  // untouched); also if the model produced a non-finite pose (then `d` is unspecified).
  bool update(const JointVector& s_rad, const JointVector& ds_rad_s, Data& d) noexcept {
    if (!initialized_ || !s_rad.allFinite() || !ds_rad_s.allFinite()) return false;
    Configuration q;
    q.base_position_m.setZero();
    q.base_rotation.setIdentity();
    q.joint_positions_rad = s_rad;
    Model::forward_kinematics(q, d);  // base at identity: frame poses are base_T_frame
    const Eigen::Matrix3d base_R_anchor = d.frame_rotation[slot(anchor_)];
    const Eigen::Vector3d base_p_anchor_m = d.frame_position_m[slot(anchor_)];
    const Eigen::Matrix3d base_R_imu = d.frame_rotation[kImuSlot];
    if (!base_R_anchor.allFinite() || !base_p_anchor_m.allFinite() || !base_R_imu.allFinite()) {
      return false;
    }
    if (!solve(world_R_anchor_, world_p_anchor_, base_R_anchor, base_p_anchor_m, s_rad, ds_rad_s,
               d)) {
      return false;
    }
    base_R_anchor_ = base_R_anchor;
    base_p_anchor_m_ = base_p_anchor_m;
    base_R_imu_ = base_R_imu;
    has_estimate_ = true;
    return true;
  }

  // Switches to another anchor frame (e.g. at the chair-to-feet contact switch) WITHOUT a jump: the
  // next anchor's world pose is taken from the current estimate (forward kinematics at
  // configuration(), run here into `d`, with the frame Jacobians), so the base estimate is
  // continuous across the switch. configuration() and velocity() are left as they are; the next
  // update holds that anchor still. Returns false, changing nothing (but `d`), without a
  // current estimate (no successful update since init) or for an unknown frame.
  // kLevel: the next anchor is known to lie flat on level ground (a sole on the floor), so its z
  // axis is the world's and only its heading is taken from the estimate; the base then turns
  // by the estimate's tilt error at the switch (the old anchor's unseen roll on the seat edge),
  // its position continuous at the anchor.
  bool reanchor(FrameId new_anchor, Data& d,
                AnchorOrientation orientation = AnchorOrientation::kFromEstimate) noexcept {
    if (!has_estimate_ || !valid_frame(new_anchor)) return false;
    Model::forward_kinematics(configuration_, d);
    Model::frame_jacobians(d);
    const Eigen::Matrix3d& world_R_next = d.frame_rotation[slot(new_anchor)];
    const Eigen::Vector3d& world_p_new_m = d.frame_position_m[slot(new_anchor)];
    if (!world_R_next.allFinite() || !world_p_new_m.allFinite()) return false;
    anchor_ = new_anchor;
    world_R_anchor_ = orientation == AnchorOrientation::kLevel ? levelled(world_R_next)
                                                               : orthonormalized(world_R_next);
    world_p_anchor_ = world_p_new_m;
    // base_T_anchor of the next anchor at the current joints, for fuse_imu before the next update.
    const Eigen::Matrix3d& world_R_base = configuration_.base_rotation;
    base_R_anchor_ = world_R_base.transpose() * world_R_anchor_;
    base_p_anchor_m_ =
        world_R_base.transpose() * (world_p_anchor_ - configuration_.base_position_m);
    return true;
  }

  // IMU fusion of the base orientation's roll and pitch, a complementary filter: each fuse_imu
  // call turns the estimate a fraction gain_per_tick (clamped to [0, 1]; non-finite -> 0) of the
  // way toward the tilt the IMU measures. Off (0) by default: a seated or standing robot with
  // rigid contacts gets a better orientation from kinematics (the anchor's pose is known, joint
  // encoders are exact, an IMU is noisy and its mounting is calibrated only so well); the IMU
  // helps when the contact frame is not level as assumed or slips/rolls.
  void set_imu_fusion(double gain_per_tick) noexcept {
    if (!std::isfinite(gain_per_tick) || gain_per_tick <= 0.0) {
      gain_per_tick_ = 0.0;
    } else {
      gain_per_tick_ = gain_per_tick > 1.0 ? 1.0 : gain_per_tick;
    }
  }

  // Call after update, in the same tick, with world_R_imu of the model frame `imu_frame` (the
  // model must have one) as the IMU reports it. Only the measured gravity direction is used: the
  // IMU's world must have z up (along -gravity), its yaw is arbitrary and ignored. The correction
  // is a rotation about a horizontal world axis that brings the estimated up direction a fraction
  // of the way to the measured one, followed by a turn about world z that restores the base's yaw
  // (atan2(R(1,0), R(0,0)) of world_R_base, the heading of the base x axis; skipped if that axis
  // is within ~0.06 deg of vertical). It is applied to world_R_anchor (the robot turns about the
  // anchor point, which stays put), so the anchor absorbs it and later updates keep it. Then the
  // estimate, `d` (forward kinematics, frame Jacobians) and the velocity are recomputed.
  // With the gain at 0 it returns true and changes nothing (`d` included). Returns false,
  // changing nothing, without a current estimate (no successful update since init) or on a
  // non-finite quaternion or one whose norm is off 1 by more than 0.01.
  bool fuse_imu(const Eigen::Quaterniond& world_R_imu_measured, Data& d) noexcept {
    if (!has_estimate_ || !world_R_imu_measured.coeffs().allFinite()) return false;
    const double norm = world_R_imu_measured.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) return false;
    if (gain_per_tick_ == 0.0) return true;

    const Eigen::Matrix3d world_R_imu_meas = world_R_imu_measured.normalized().toRotationMatrix();
    const Eigen::Matrix3d& world_R_base = configuration_.base_rotation;
    const Eigen::Matrix3d world_R_imu_est = world_R_base * base_R_imu_;
    // World up (+z) as the IMU measures it, in IMU axes, placed in the world by the estimate.
    const Eigen::Vector3d up = world_R_imu_est * world_R_imu_meas.row(2).transpose();
    // The tilt error: the rotation about a horizontal axis that takes `up` onto world z.
    const Eigen::Vector3d axis_times_sin(up.y(), -up.x(), 0.0);  // up x e_z
    const double sin_error = axis_times_sin.norm();
    const double error_rad = std::atan2(sin_error, up.z());
    if (!(error_rad > kNegligibleTilt_rad)) return true;  // already level with the IMU
    const Eigen::Vector3d axis = sin_error > kNegligibleTilt_rad
                                     ? Eigen::Vector3d(axis_times_sin / sin_error)
                                     : Eigen::Vector3d::UnitX();  // upside down: any axis
    Eigen::Matrix3d correction =
        Eigen::AngleAxisd(gain_per_tick_ * error_rad, axis).toRotationMatrix();
    // Keep the base's yaw: the tilt correction alone turns the heading when the base is tilted.
    const Eigen::Matrix3d tilted_base = correction * world_R_base;
    const double heading_before = std::hypot(world_R_base(0, 0), world_R_base(1, 0));
    const double heading_after = std::hypot(tilted_base(0, 0), tilted_base(1, 0));
    if (heading_before > kMinHeading && heading_after > kMinHeading) {
      const double yaw_change_rad = std::atan2(tilted_base(1, 0), tilted_base(0, 0)) -
                                    std::atan2(world_R_base(1, 0), world_R_base(0, 0));
      correction = Eigen::AngleAxisd(-yaw_change_rad, Eigen::Vector3d::UnitZ()) * correction;
    }

    const Eigen::Matrix3d world_R_anchor = orthonormalized(correction * world_R_anchor_);
    const JointVector s_rad = configuration_.joint_positions_rad;
    const JointVector ds_rad_s = velocity_.template tail<Model::kNumJoints>();
    if (!solve(world_R_anchor, world_p_anchor_, base_R_anchor_, base_p_anchor_m_, s_rad, ds_rad_s,
               d)) {
      return false;
    }
    world_R_anchor_ = world_R_anchor;
    return true;
  }

  // The base's angular velocity from the gyro of the model frame `imu_frame` (rad/s, IMU axes,
  // as the IMU reports it) instead of from the anchor held still; the linear velocity then
  // keeps the anchor point still: v_B = r x w_B - J_lin,s ds. Call after update, in the same
  // tick, with `d` as update left it (frame Jacobians at the estimate); d's velocities are not
  // touched (forward_velocities comes after). Why: an anchor held by a compliant contact turns
  // on it (a sole rocks on its contact at about 190 Hz, 4 k r^2 = 3e3 N m/rad against the
  // foot's 2e-3 kg m^2), and held still the anchor makes the whole body above it turn by the
  // ankle's angle: the CoM's velocity estimate gets the ankle's rate times the CoM's height,
  // 0.5 m, where the gyro leaves only the sole origin's offset from the ankle axis, 4.5 cm.
  // Returns false, changing nothing, without a current estimate or on a non-finite reading.
  bool use_gyro(const Eigen::Vector3d& imu_omega_rad_s, const Data& d) noexcept {
    constexpr int n = Model::kNumJoints;
    if (!has_estimate_ || !imu_omega_rad_s.allFinite()) return false;
    const auto ds_rad_s = velocity_.template tail<n>();  // only the base rows are written
    const Eigen::Matrix3d world_R_imu = configuration_.base_rotation * base_R_imu_;
    const Eigen::Vector3d w_rad_s =
        world_R_imu * imu_omega_rad_s -
        d.frame_jacobian[kImuSlot].template block<3, n>(3, 6) * ds_rad_s;
    const auto& jacobian = d.frame_jacobian[slot(anchor_)];
    const Eigen::Vector3d r_m = d.frame_position_m[slot(anchor_)] - configuration_.base_position_m;
    const Eigen::Vector3d v_m_s =
        r_m.cross(w_rad_s) - jacobian.template block<3, n>(0, 6) * ds_rad_s;
    if (!w_rad_s.allFinite() || !v_m_s.allFinite()) return false;
    velocity_.template segment<3>(3) = w_rad_s;
    velocity_.template head<3>() = v_m_s;
    return true;
  }

  // Base pose (base_position_m, base_rotation = world_R_base) and joints, ready for the model.
  const Configuration& configuration() const noexcept { return configuration_; }
  // nu = [dp_B (m/s, world); omega_B (rad/s, world); ds (rad/s)], the mixed representation.
  const DofVector& velocity() const noexcept { return velocity_; }
  FrameId anchor() const noexcept { return anchor_; }
  // The anchor's assumed world pose (moved by fuse_imu, set by init and reanchor).
  const Eigen::Matrix3d& world_R_anchor() const noexcept { return world_R_anchor_; }
  const Eigen::Vector3d& world_p_anchor_m() const noexcept { return world_p_anchor_; }
  double imu_fusion_gain() const noexcept { return gain_per_tick_; }
  bool initialized() const noexcept { return initialized_; }
  // True when an update succeeded since init; configuration() and velocity() hold the last
  // estimate either way (before any update: base at the origin, identity, zero velocity).
  bool has_estimate() const noexcept { return has_estimate_; }

 private:
  static constexpr double kRotationTolerance = 1e-6;        // |R^T R - I| entries, init
  static constexpr double kQuaternionNormTolerance = 1e-2;  // |norm - 1|, fuse_imu
  static constexpr double kNegligibleTilt_rad = 1e-12;
  static constexpr double kMinHeading = 1e-3;  // |xy of base x axis|: below, yaw is undefined
  static constexpr std::size_t kImuSlot = static_cast<std::size_t>(Model::FrameId::imu_frame);

  static bool valid_frame(FrameId f) noexcept {
    const int i = static_cast<int>(f);
    return i >= 0 && i < Model::kNumFrames;
  }
  static std::size_t slot(FrameId f) noexcept { return static_cast<std::size_t>(f); }

  // The rotation with the same heading as r (its x axis projected on the ground) and z up; r's
  // own for an x axis within kMinHeading of vertical, whose heading is undefined.
  static Eigen::Matrix3d levelled(const Eigen::Matrix3d& r) noexcept {
    Eigen::Vector3d x(r(0, 0), r(1, 0), 0.0);
    if (x.norm() < kMinHeading) return orthonormalized(r);
    x.normalize();
    Eigen::Matrix3d out;
    out.col(0) = x;
    out.col(2) = Eigen::Vector3d::UnitZ();
    out.col(1) = out.col(2).cross(out.col(0));
    return out;
  }

  static bool is_rotation(const Eigen::Matrix3d& r) noexcept {
    if (!r.allFinite()) return false;
    const Eigen::Matrix3d defect = r.transpose() * r - Eigen::Matrix3d::Identity();
    return defect.cwiseAbs().maxCoeff() < kRotationTolerance && r.determinant() > 0.0;
  }
  // The nearest rotation, for a matrix that is one up to rounding.
  static Eigen::Matrix3d orthonormalized(const Eigen::Matrix3d& r) noexcept {
    return Eigen::Quaterniond(r).normalized().toRotationMatrix();
  }

  // The estimate for the anchor at world_T_anchor, given base_T_anchor at joints s: base pose,
  // forward kinematics and frame Jacobians into d, velocity. Commits only if all is finite.
  bool solve(const Eigen::Matrix3d& world_R_anchor, const Eigen::Vector3d& world_p_anchor_m,
             const Eigen::Matrix3d& base_R_anchor, const Eigen::Vector3d& base_p_anchor_m,
             const JointVector& s_rad, const JointVector& ds_rad_s, Data& d) noexcept {
    constexpr int n = Model::kNumJoints;
    Configuration q;
    q.base_rotation = world_R_anchor * base_R_anchor.transpose();
    q.base_position_m = world_p_anchor_m - q.base_rotation * base_p_anchor_m;
    q.joint_positions_rad = s_rad;
    Model::forward_kinematics(q, d);
    Model::frame_jacobians(d);

    const auto& jacobian = d.frame_jacobian[slot(anchor_)];
    const Eigen::Vector3d r_m = d.frame_position_m[slot(anchor_)] - q.base_position_m;
    DofVector nu;
    const Eigen::Vector3d w_rad_s = -(jacobian.template block<3, n>(3, 6) * ds_rad_s);
    nu.template segment<3>(3) = w_rad_s;
    nu.template head<3>() = r_m.cross(w_rad_s) - jacobian.template block<3, n>(0, 6) * ds_rad_s;
    nu.template tail<n>() = ds_rad_s;
    if (!nu.allFinite() || !q.base_rotation.allFinite() || !q.base_position_m.allFinite()) {
      return false;
    }
    configuration_ = q;
    velocity_ = nu;
    return true;
  }

  FrameId anchor_ = static_cast<FrameId>(0);
  Eigen::Matrix3d world_R_anchor_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d world_p_anchor_ = Eigen::Vector3d::Zero();
  // From the last successful update (joints of configuration_), for fuse_imu.
  Eigen::Matrix3d base_R_anchor_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d base_p_anchor_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d base_R_imu_ = Eigen::Matrix3d::Identity();
  Configuration configuration_{};
  DofVector velocity_ = DofVector::Zero();
  double gain_per_tick_ = 0.0;  // IMU fusion off by default, see set_imu_fusion
  bool initialized_ = false;
  bool has_estimate_ = false;
};

}  // namespace pact::firmware
