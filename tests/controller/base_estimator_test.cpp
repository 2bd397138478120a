// Tests of pact::firmware::BaseEstimator on the generated pact_icub model: the estimate against
// a base pose found by an independent route (iterated forward kinematics) and against finite
// differences, the contact switch, the zero anchor twist, bad input, the base rate from the gyro
// and the IMU tilt fusion.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "estimation/base_estimator.hpp"
#include "pact_icub_algorithms.hpp"

namespace {

namespace model = pact::model::pact_icub;
using Model = model::Model;
using Estimator = pact::firmware::BaseEstimator<Model>;
using model::DofVector;
using model::FrameId;
using model::JointVector;
using model::kNumJoints;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTick_s = 1e-3;
constexpr double kFiniteDifferenceStep_s = 1e-5;
constexpr std::size_t kImu = static_cast<std::size_t>(FrameId::imu_frame);

std::size_t slot(FrameId f) {
  return static_cast<std::size_t>(f);
}

double rotation_error_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}
double yaw_rad(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}
// Angle between the world up direction as two orientations of one frame see it.
double tilt_error_rad(const Eigen::Matrix3d& world_R_a, const Eigen::Matrix3d& world_R_b) {
  const Eigen::Vector3d up_a = world_R_a.row(2).transpose();
  const Eigen::Vector3d up_b = world_R_b.row(2).transpose();
  return std::atan2(up_a.cross(up_b).norm(), up_a.dot(up_b));
}

// A smooth joint motion about the seated posture of docs/model.md (hips 1.54, knees -1.74,
// ankles -0.28), arms forward and bent, every joint swinging by 0.2 rad at its own frequency.
struct Trajectory {
  JointVector center = JointVector::Zero();
  Trajectory() {
    center << 0.1, 0.0, 0.0,                       // torso pitch, roll, yaw
        -0.4, 0.4, 0.2, 0.8, -0.4, 0.4, 0.2, 0.8,  // left arm, right arm
        1.54, 0.1, 0.0, -1.74, -0.28, 0.0,         // left leg
        1.54, 0.1, 0.0, -1.74, -0.28, 0.0;         // right leg
  }
  static double amplitude_rad() { return 0.2; }
  static double omega_rad_s(int j) { return 2.0 * kPi * (0.4 + 0.07 * j); }
  static double phase_rad(int j) { return 0.5 * j; }
  JointVector s(double t) const {
    JointVector s = center;
    for (int j = 0; j < kNumJoints; ++j) {
      s(j) += amplitude_rad() * std::sin(omega_rad_s(j) * t + phase_rad(j));
    }
    return s;
  }
  JointVector ds(double t) const {
    JointVector ds;
    for (int j = 0; j < kNumJoints; ++j) {
      ds(j) = amplitude_rad() * omega_rad_s(j) * std::cos(omega_rad_s(j) * t + phase_rad(j));
    }
    return ds;
  }
};

// An independent route to the true base pose: from a far-off guess, run forward kinematics at the
// guess and move the whole robot rigidly so the anchor lands on its pose; repeat until it sits
// there. Never computes base_T_anchor at an identity base as the estimator does.
model::Configuration true_configuration(const JointVector& s, FrameId anchor,
                                        const Eigen::Matrix3d& world_R_anchor,
                                        const Eigen::Vector3d& world_p_anchor, model::Data& d) {
  model::Configuration q;
  q.base_rotation = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, -2, 3).normalized()).matrix();
  q.base_position_m = Eigen::Vector3d(3.0, -1.0, 2.0);
  q.joint_positions_rad = s;
  for (int iteration = 0; iteration < 4; ++iteration) {
    Model::forward_kinematics(q, d);
    const Eigen::Matrix3d turn = world_R_anchor * d.frame_rotation[slot(anchor)].transpose();
    q.base_position_m =
        world_p_anchor + turn * (q.base_position_m - d.frame_position_m[slot(anchor)]);
    q.base_rotation = turn * q.base_rotation;
  }
  Model::forward_kinematics(q, d);
  EXPECT_LT((d.frame_position_m[slot(anchor)] - world_p_anchor).norm(), 1e-13);
  EXPECT_LT(rotation_error_rad(d.frame_rotation[slot(anchor)], world_R_anchor), 1e-13);
  return q;
}

// [dp_B; omega_B] by central differences of two base poses 2h apart (omega in world axes).
Eigen::Matrix<double, 6, 1> base_rate(const model::Configuration& plus,
                                      const model::Configuration& minus, double h) {
  Eigen::Matrix<double, 6, 1> rate;
  rate.head<3>() = (plus.base_position_m - minus.base_position_m) / (2.0 * h);
  const Eigen::AngleAxisd turn(plus.base_rotation * minus.base_rotation.transpose());
  rate.tail<3>() = turn.angle() * turn.axis() / (2.0 * h);
  return rate;
}

// The seat's contact frame, turned and moved away from the world origin.
const Eigen::Matrix3d kWorldRThigh =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
     Eigen::AngleAxisd(0.15, Eigen::Vector3d(1.0, 0.5, 0.0).normalized()))
        .toRotationMatrix();
const Eigen::Vector3d kWorldPThigh(0.4, -0.25, 0.47);

TEST(BaseEstimator, AgreesWithTrueBasePoseAndFiniteDifferencesAlongAMotion) {
  const Trajectory trajectory;
  const FrameId anchor = FrameId::l_upper_leg_contact;
  Estimator estimator;
  ASSERT_TRUE(estimator.init(anchor, kWorldRThigh, kWorldPThigh));
  model::Data d, scratch;
  double worst_position = 0.0, worst_rotation = 0.0, worst_rate_vs_truth = 0.0,
         worst_rate_vs_estimate = 0.0, largest_rate = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * kTick_s;
    // Evaluated once: two inlined evaluations may round differently where the compiler fuses
    // multiply-adds (aarch64), and the estimator must pass on exactly what it was given.
    const auto s = trajectory.s(t);
    const auto ds = trajectory.ds(t);
    ASSERT_TRUE(estimator.update(s, ds, d));
    const model::Configuration& q = estimator.configuration();
    const DofVector& nu = estimator.velocity();
    EXPECT_EQ(q.joint_positions_rad, s);
    EXPECT_EQ(nu.tail<kNumJoints>(), ds);

    const model::Configuration truth =
        true_configuration(s, anchor, kWorldRThigh, kWorldPThigh, scratch);
    worst_position = std::max(worst_position, (q.base_position_m - truth.base_position_m).norm());
    worst_rotation =
        std::max(worst_rotation, rotation_error_rad(q.base_rotation, truth.base_rotation));

    // Base velocity against central differences of the true base pose along s(t).
    const double h = kFiniteDifferenceStep_s;
    const Eigen::Matrix<double, 6, 1> truth_rate = base_rate(
        true_configuration(trajectory.s(t + h), anchor, kWorldRThigh, kWorldPThigh, scratch),
        true_configuration(trajectory.s(t - h), anchor, kWorldRThigh, kWorldPThigh, scratch), h);
    worst_rate_vs_truth = std::max(worst_rate_vs_truth, (nu.head<6>() - truth_rate).norm());
    largest_rate = std::max(largest_rate, truth_rate.norm());

    // ... and of the estimator's own pose (copies of it, updated at t + h and t - h).
    Estimator plus = estimator, minus = estimator;
    ASSERT_TRUE(plus.update(trajectory.s(t + h), trajectory.ds(t + h), scratch));
    ASSERT_TRUE(minus.update(trajectory.s(t - h), trajectory.ds(t - h), scratch));
    worst_rate_vs_estimate =
        std::max(worst_rate_vs_estimate,
                 (nu.head<6>() - base_rate(plus.configuration(), minus.configuration(), h)).norm());

    // The caller's Data is left at the estimate: the anchor sits at its pose there.
    EXPECT_LT((d.frame_position_m[slot(anchor)] - kWorldPThigh).norm(), 1e-12);
    EXPECT_LT(rotation_error_rad(d.frame_rotation[slot(anchor)], kWorldRThigh), 1e-12);
  }
  std::printf(
      "worst base position error %.3g m, rotation error %.3g rad; velocity vs finite differences "
      "of the true pose %.3g, of the estimate %.3g (largest base rate %.3g)\n",
      worst_position, worst_rotation, worst_rate_vs_truth, worst_rate_vs_estimate, largest_rate);
  EXPECT_LT(worst_position, 1e-10);
  EXPECT_LT(worst_rotation, 1e-10);
  EXPECT_LT(worst_rate_vs_truth, 1e-6);
  EXPECT_LT(worst_rate_vs_estimate, 1e-6);
  EXPECT_GT(largest_rate, 0.1);  // the motion really moves the base
}

TEST(BaseEstimator, ReanchorAtTheContactSwitchHasNoJumpAndHoldsTheSoleStill) {
  const Trajectory trajectory;
  Estimator estimator;
  ASSERT_TRUE(estimator.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  model::Data d, scratch;
  constexpr int kSwitchTick = 150;
  for (int k = 0; k < kSwitchTick; ++k) {
    ASSERT_TRUE(estimator.update(trajectory.s(k * kTick_s), trajectory.ds(k * kTick_s), d));
  }
  const double t_switch = kSwitchTick * kTick_s;
  ASSERT_TRUE(estimator.update(trajectory.s(t_switch), trajectory.ds(t_switch), d));
  const model::Configuration before = estimator.configuration();
  const DofVector velocity_before = estimator.velocity();
  const Eigen::Matrix3d world_R_sole = d.frame_rotation[slot(FrameId::l_sole)];
  const Eigen::Vector3d world_p_sole = d.frame_position_m[slot(FrameId::l_sole)];
  const Eigen::Vector3d world_p_thigh_at_switch =
      d.frame_position_m[slot(FrameId::l_upper_leg_contact)];

  ASSERT_TRUE(estimator.reanchor(FrameId::l_sole, d));
  EXPECT_EQ(estimator.anchor(), FrameId::l_sole);
  EXPECT_EQ(estimator.configuration().base_position_m, before.base_position_m);
  EXPECT_EQ(estimator.configuration().base_rotation, before.base_rotation);
  EXPECT_EQ(estimator.velocity(), velocity_before);
  EXPECT_LT((estimator.world_p_anchor_m() - world_p_sole).norm(), 1e-15);
  EXPECT_LT(rotation_error_rad(estimator.world_R_anchor(), world_R_sole), 1e-15);

  // Same tick again, now held by the sole: the same base pose.
  ASSERT_TRUE(estimator.update(trajectory.s(t_switch), trajectory.ds(t_switch), d));
  const double jump_position =
      (estimator.configuration().base_position_m - before.base_position_m).norm();
  const double jump_rotation =
      rotation_error_rad(estimator.configuration().base_rotation, before.base_rotation);
  EXPECT_LT(jump_position, 1e-12);
  EXPECT_LT(jump_rotation, 1e-12);

  double worst_sole_position = 0.0, worst_sole_rotation = 0.0, worst_vs_truth = 0.0;
  for (int k = kSwitchTick + 1; k <= kSwitchTick + 200; ++k) {
    const double t = k * kTick_s;
    ASSERT_TRUE(estimator.update(trajectory.s(t), trajectory.ds(t), d));
    Model::forward_kinematics(estimator.configuration(), scratch);
    worst_sole_position =
        std::max(worst_sole_position,
                 (scratch.frame_position_m[slot(FrameId::l_sole)] - world_p_sole).norm());
    worst_sole_rotation =
        std::max(worst_sole_rotation,
                 rotation_error_rad(scratch.frame_rotation[slot(FrameId::l_sole)], world_R_sole));
    const model::Configuration truth =
        true_configuration(trajectory.s(t), FrameId::l_sole, world_R_sole, world_p_sole, scratch);
    worst_vs_truth = std::max(
        worst_vs_truth,
        (estimator.configuration().base_position_m - truth.base_position_m).norm() +
            rotation_error_rad(estimator.configuration().base_rotation, truth.base_rotation));
  }
  // The thigh is no longer held: the leg's motion carries it away from where it was.
  Model::forward_kinematics(estimator.configuration(), scratch);
  const double thigh_moved =
      (scratch.frame_position_m[slot(FrameId::l_upper_leg_contact)] - world_p_thigh_at_switch)
          .norm();
  std::printf(
      "switch jump %.3g m, %.3g rad; sole drift afterwards %.3g m, %.3g rad; vs truth %.3g; "
      "thigh moved %.3g m\n",
      jump_position, jump_rotation, worst_sole_position, worst_sole_rotation, worst_vs_truth,
      thigh_moved);
  EXPECT_LT(worst_sole_position, 1e-12);
  EXPECT_LT(worst_sole_rotation, 1e-12);
  EXPECT_LT(worst_vs_truth, 1e-10);
  EXPECT_GT(thigh_moved, 1e-2);
}

// kLevel: the sole is taken flat on level ground. The seat's frame is tilted (kWorldRThigh), so
// the sole the thigh-anchored estimate gives is tilted too: levelled, its z is the world's, its
// heading and position the estimate's, and the base turns by the tilt it had.
TEST(BaseEstimator, ALevelReanchorTakesTheSoleFlatWithTheEstimatesHeadingAndPosition) {
  const Trajectory trajectory;
  Estimator estimator;
  ASSERT_TRUE(estimator.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  model::Data d, scratch;
  const double t_switch = 0.15;
  ASSERT_TRUE(estimator.update(trajectory.s(t_switch), trajectory.ds(t_switch), d));
  const Eigen::Matrix3d world_R_sole = d.frame_rotation[slot(FrameId::l_sole)];
  const Eigen::Vector3d world_p_sole = d.frame_position_m[slot(FrameId::l_sole)];
  const double tilt_before = std::acos(std::clamp(world_R_sole(2, 2), -1.0, 1.0));
  ASSERT_GT(tilt_before, 0.05) << "the estimate's sole must be tilted for this test to mean much";

  ASSERT_TRUE(estimator.reanchor(FrameId::l_sole, d, pact::firmware::AnchorOrientation::kLevel));
  const Eigen::Matrix3d& R = estimator.world_R_anchor();
  EXPECT_LT((R.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(R(2, 0), 0.0, 1e-15);  // the x axis on the ground
  const double heading = std::atan2(world_R_sole(1, 0), world_R_sole(0, 0));
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), heading, 1e-12);
  EXPECT_LT((estimator.world_p_anchor_m() - world_p_sole).norm(), 1e-15);

  // The next update holds the sole there: level, at the same point, and the base turned.
  const model::Configuration before = estimator.configuration();
  ASSERT_TRUE(estimator.update(trajectory.s(t_switch), trajectory.ds(t_switch), d));
  Model::forward_kinematics(estimator.configuration(), scratch);
  EXPECT_LT((scratch.frame_rotation[slot(FrameId::l_sole)] - R).norm(), 1e-12);
  EXPECT_LT((scratch.frame_position_m[slot(FrameId::l_sole)] - world_p_sole).norm(), 1e-12);
  EXPECT_GT(rotation_error_rad(estimator.configuration().base_rotation, before.base_rotation),
            0.5 * tilt_before);
}

// Joints anywhere within their limits, each moving at up to 2 rad/s either way.
void random_joint_state(std::mt19937& rng, JointVector& s, JointVector& ds) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < kNumJoints; ++j) {
    const model::JointLimits& limits = model::kJointLimits[static_cast<std::size_t>(j)];
    s(j) = limits.lower_rad + (limits.upper_rad - limits.lower_rad) * unit(rng);
    ds(j) = 4.0 * (unit(rng) - 0.5);
  }
}

TEST(BaseEstimator, AnchorTwistIsZeroForRandomJointStates) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  model::Data d, check;
  double worst_twist = 0.0, worst_workspace_twist = 0.0, worst_pose = 0.0;
  for (int n = 0; n < 500; ++n) {
    const FrameId anchor = static_cast<FrameId>(n % model::kNumFrames);
    const Eigen::Matrix3d world_R_anchor =
        Eigen::Quaterniond(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5)
            .normalized()
            .toRotationMatrix();
    const Eigen::Vector3d world_p_anchor(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng));
    JointVector s, ds;
    random_joint_state(rng, s, ds);
    Estimator estimator;
    ASSERT_TRUE(estimator.init(anchor, world_R_anchor, world_p_anchor));
    ASSERT_TRUE(estimator.update(s, ds, d));
    // A fresh workspace: forward kinematics and Jacobians at the estimate.
    Model::forward_kinematics(estimator.configuration(), check);
    Model::frame_jacobians(check);
    const auto twist = (check.frame_jacobian[slot(anchor)] * estimator.velocity()).eval();
    worst_twist = std::max(worst_twist, twist.cwiseAbs().maxCoeff());
    worst_workspace_twist =
        std::max(worst_workspace_twist,
                 (d.frame_jacobian[slot(anchor)] * estimator.velocity()).cwiseAbs().maxCoeff());
    worst_pose = std::max(
        worst_pose, (check.frame_position_m[slot(anchor)] - world_p_anchor).norm() +
                        rotation_error_rad(check.frame_rotation[slot(anchor)], world_R_anchor));
  }
  std::printf("worst anchor twist %.3g (workspace %.3g), worst anchor pose error %.3g\n",
              worst_twist, worst_workspace_twist, worst_pose);
  EXPECT_LT(worst_twist, 1e-12);
  EXPECT_LT(worst_workspace_twist, 1e-12);
  EXPECT_LT(worst_pose, 1e-12);
}

// With the gyro the base's velocity is the one that gives the IMU frame the measured angular
// velocity and keeps the anchor's origin still, the anchor turning as the two make it (a sole
// rocking on its contact): checked through the full frame Jacobians at a fresh workspace, for
// random joint states, anchors and base rates.
TEST(BaseEstimator, TheGyroGivesTheBaseRateAndTheAnchorOriginStaysStill) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  model::Data d, check;
  double worst_gyro = 0.0, worst_anchor = 0.0, worst_joints = 0.0;
  for (int n = 0; n < 200; ++n) {
    const FrameId anchor = static_cast<FrameId>(n % model::kNumFrames);
    JointVector s, ds;
    random_joint_state(rng, s, ds);
    Estimator estimator;
    ASSERT_TRUE(estimator.init(anchor, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0.1)));
    ASSERT_TRUE(estimator.update(s, ds, d));
    const Eigen::Vector3d gyro(4.0 * (unit(rng) - 0.5), 4.0 * (unit(rng) - 0.5),
                               4.0 * (unit(rng) - 0.5));
    ASSERT_TRUE(estimator.use_gyro(gyro, d));
    Model::forward_kinematics(estimator.configuration(), check);
    Model::frame_jacobians(check);
    const DofVector& nu = estimator.velocity();
    const Eigen::Vector3d imu_omega = (check.frame_jacobian[kImu] * nu).tail<3>();
    worst_gyro = std::max(worst_gyro, (imu_omega - check.frame_rotation[kImu] * gyro).norm());
    worst_anchor =
        std::max(worst_anchor, (check.frame_jacobian[slot(anchor)] * nu).head<3>().norm());
    worst_joints = std::max(worst_joints, (nu.tail<kNumJoints>() - ds).norm());
  }
  EXPECT_LT(worst_gyro, 1e-12);
  EXPECT_LT(worst_anchor, 1e-12);
  EXPECT_EQ(worst_joints, 0.0);
}

TEST(BaseEstimator, ANonFiniteGyroChangesNothing) {
  const Trajectory trajectory;
  model::Data d;
  Estimator estimator;
  EXPECT_FALSE(estimator.use_gyro(Eigen::Vector3d::Zero(), d)) << "no estimate yet";
  ASSERT_TRUE(
      estimator.init(FrameId::l_sole, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()));
  ASSERT_TRUE(estimator.update(trajectory.s(0.3), trajectory.ds(0.3), d));
  const DofVector before = estimator.velocity();
  EXPECT_FALSE(
      estimator.use_gyro(Eigen::Vector3d(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0), d));
  EXPECT_EQ(estimator.velocity(), before);
}

TEST(BaseEstimator, RejectsNonFiniteInputAndKeepsThePreviousEstimate) {
  const Trajectory trajectory;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  model::Data d;
  Estimator estimator;
  EXPECT_FALSE(estimator.update(trajectory.s(0.0), trajectory.ds(0.0), d));  // before init
  EXPECT_FALSE(estimator.reanchor(FrameId::l_sole, d));
  EXPECT_FALSE(estimator.fuse_imu(Eigen::Quaterniond::Identity(), d));
  EXPECT_FALSE(
      estimator.init(FrameId::l_upper_leg_contact, kWorldRThigh, Eigen::Vector3d(0.0, nan, 0.0)));
  Eigen::Matrix3d bad_rotation = kWorldRThigh;
  bad_rotation(1, 2) = inf;
  EXPECT_FALSE(estimator.init(FrameId::l_upper_leg_contact, bad_rotation, kWorldPThigh));
  EXPECT_FALSE(estimator.init(FrameId::l_upper_leg_contact, 1.01 * kWorldRThigh, kWorldPThigh));
  EXPECT_FALSE(estimator.init(FrameId::l_upper_leg_contact, -kWorldRThigh, kWorldPThigh));
  EXPECT_FALSE(estimator.init(static_cast<FrameId>(model::kNumFrames), kWorldRThigh, kWorldPThigh));
  EXPECT_FALSE(estimator.initialized());

  ASSERT_TRUE(estimator.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  ASSERT_TRUE(estimator.update(trajectory.s(0.01), trajectory.ds(0.01), d));
  const model::Configuration q = estimator.configuration();
  const DofVector nu = estimator.velocity();
  const auto positions = d.frame_position_m;
  const auto jacobians = d.frame_jacobian;
  auto unchanged = [&] {
    EXPECT_EQ(estimator.configuration().base_position_m, q.base_position_m);
    EXPECT_EQ(estimator.configuration().base_rotation, q.base_rotation);
    EXPECT_EQ(estimator.configuration().joint_positions_rad, q.joint_positions_rad);
    EXPECT_EQ(estimator.velocity(), nu);
    EXPECT_EQ(estimator.anchor(), FrameId::l_upper_leg_contact);
    for (std::size_t f = 0; f < positions.size(); ++f) {
      EXPECT_EQ(d.frame_position_m[f], positions[f]);
      EXPECT_EQ(d.frame_jacobian[f], jacobians[f]);
    }
  };
  const JointVector s = trajectory.s(0.02), ds = trajectory.ds(0.02);
  for (const double bad : {nan, inf, -inf}) {
    for (const int j : {0, 14, kNumJoints - 1}) {
      JointVector bad_s = s, bad_ds = ds;
      bad_s(j) = bad;
      bad_ds(j) = bad;
      EXPECT_FALSE(estimator.update(bad_s, ds, d));
      unchanged();
      EXPECT_FALSE(estimator.update(s, bad_ds, d));
      unchanged();
    }
  }
  estimator.set_imu_fusion(0.1);
  EXPECT_FALSE(estimator.fuse_imu(Eigen::Quaterniond(nan, 0.0, 0.0, 0.0), d));
  EXPECT_FALSE(estimator.fuse_imu(Eigen::Quaterniond(1.0, inf, 0.0, 0.0), d));
  EXPECT_FALSE(estimator.fuse_imu(Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0), d));
  EXPECT_FALSE(estimator.fuse_imu(Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0), d));
  unchanged();
  EXPECT_FALSE(estimator.reanchor(static_cast<FrameId>(-1), d));
  unchanged();
  // A bad init leaves the anchor and the estimate alone too.
  EXPECT_FALSE(estimator.init(FrameId::r_sole, 0.5 * kWorldRThigh, kWorldPThigh));
  unchanged();
  // And the estimator goes on once the input is good again.
  EXPECT_TRUE(estimator.update(s, ds, d));
  EXPECT_NE(estimator.configuration().joint_positions_rad, q.joint_positions_rad);
}

// The IMU test scene: the chair's seat is not level as assumed (the true thigh contact is tilted
// by 0.1 rad against the assumed one), and the IMU reports the true world_R_imu in a world of its
// own, turned about z by `imu_yaw_offset_rad`.
struct ImuScene {
  Trajectory trajectory;
  Eigen::Matrix3d world_R_thigh_true =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 1.0, 0.0).normalized()).toRotationMatrix() *
      kWorldRThigh;
  model::Data scratch;
  Eigen::Quaterniond imu(double t, double imu_yaw_offset_rad) {
    const model::Configuration truth = true_configuration(
        trajectory.s(t), FrameId::l_upper_leg_contact, world_R_thigh_true, kWorldPThigh, scratch);
    Model::forward_kinematics(truth, scratch);
    return Eigen::Quaterniond(
        Eigen::AngleAxisd(imu_yaw_offset_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        scratch.frame_rotation[kImu]);
  }
};

TEST(BaseEstimator, ImuFusionIsOffByDefaultAndChangesNothingAtGainZero) {
  ImuScene scene;
  Estimator fused, plain;
  EXPECT_EQ(fused.imu_fusion_gain(), 0.0);
  ASSERT_TRUE(fused.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  ASSERT_TRUE(plain.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  // Bit for bit, each tick against the same estimator just before the call: two estimators
  // fed alike need not agree to the last bit where the compiler fuses multiply-adds
  // differently at their call sites (aarch64). The anchor, never computed, is compared with a
  // plain estimator's.
  model::Data d;
  for (int k = 0; k < 50; ++k) {
    const double t = k * kTick_s;
    ASSERT_TRUE(fused.update(scene.trajectory.s(t), scene.trajectory.ds(t), d));
    const Eigen::Vector3d imu_before = d.frame_position_m[kImu];
    const model::Configuration configuration_before = fused.configuration();
    const DofVector velocity_before = fused.velocity();
    ASSERT_TRUE(fused.fuse_imu(scene.imu(t, 0.4), d));
    EXPECT_EQ(d.frame_position_m[kImu], imu_before);
    EXPECT_EQ(fused.configuration().base_position_m, configuration_before.base_position_m);
    EXPECT_EQ(fused.configuration().base_rotation, configuration_before.base_rotation);
    EXPECT_EQ(fused.configuration().joint_positions_rad, configuration_before.joint_positions_rad);
    EXPECT_EQ(fused.velocity(), velocity_before);
    EXPECT_EQ(fused.world_R_anchor(), plain.world_R_anchor());
  }
  // Bad gains switch it off rather than misbehave; large ones are clamped.
  fused.set_imu_fusion(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(fused.imu_fusion_gain(), 0.0);
  fused.set_imu_fusion(-0.5);
  EXPECT_EQ(fused.imu_fusion_gain(), 0.0);
  fused.set_imu_fusion(3.0);
  EXPECT_EQ(fused.imu_fusion_gain(), 1.0);
}

TEST(BaseEstimator, ImuFusionShrinksTheTiltErrorTickByTickAndLeavesYawAlone) {
  ImuScene scene;
  constexpr double kGain = 0.05;
  constexpr double kImuYawOffset_rad = 2.0;  // the IMU's own yaw: must not matter
  Estimator estimator, other_yaw;
  ASSERT_TRUE(estimator.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  ASSERT_TRUE(other_yaw.init(FrameId::l_upper_leg_contact, kWorldRThigh, kWorldPThigh));
  estimator.set_imu_fusion(kGain);
  other_yaw.set_imu_fusion(kGain);
  model::Data d, e, check;
  double previous_error = -1.0, first_error = 0.0, worst_ratio = 0.0, worst_yaw = 0.0,
         worst_anchor_shift = 0.0, worst_twist = 0.0, worst_yaw_independence = 0.0;
  constexpr int kTicks = 200;
  for (int k = 0; k < kTicks; ++k) {
    const double t = k * kTick_s;
    ASSERT_TRUE(estimator.update(scene.trajectory.s(t), scene.trajectory.ds(t), d));
    ASSERT_TRUE(other_yaw.update(scene.trajectory.s(t), scene.trajectory.ds(t), e));
    const double yaw_kinematic = yaw_rad(estimator.configuration().base_rotation);
    const Eigen::Quaterniond measured = scene.imu(t, kImuYawOffset_rad);
    if (k == 0) {
      first_error = tilt_error_rad(d.frame_rotation[kImu], measured.toRotationMatrix());
      EXPECT_NEAR(first_error, 0.1, 1e-12);
    }
    ASSERT_TRUE(estimator.fuse_imu(measured, d));
    ASSERT_TRUE(other_yaw.fuse_imu(scene.imu(t, -1.0), e));

    // Tilt error of the fused estimate's IMU frame against the measurement.
    Model::forward_kinematics(estimator.configuration(), check);
    Model::frame_jacobians(check);
    const double error = tilt_error_rad(check.frame_rotation[kImu], measured.toRotationMatrix());
    const double expected_previous = previous_error < 0.0 ? first_error : previous_error;
    EXPECT_LT(error, expected_previous) << "tick " << k;
    worst_ratio = std::max(worst_ratio, std::abs(error / expected_previous - (1.0 - kGain)));
    previous_error = error;

    worst_yaw = std::max(
        worst_yaw, std::abs(yaw_rad(estimator.configuration().base_rotation) - yaw_kinematic));
    // The robot turns about the anchor point, which stays put; the anchor still has zero twist.
    worst_anchor_shift = std::max(
        worst_anchor_shift,
        (check.frame_position_m[slot(FrameId::l_upper_leg_contact)] - kWorldPThigh).norm());
    worst_twist = std::max(worst_twist, (check.frame_jacobian[slot(FrameId::l_upper_leg_contact)] *
                                         estimator.velocity())
                                            .cwiseAbs()
                                            .maxCoeff());
    // The caller's Data follows the fused estimate.
    EXPECT_LT((d.frame_position_m[kImu] - check.frame_position_m[kImu]).norm(), 1e-15);
    worst_yaw_independence = std::max(
        worst_yaw_independence,
        (estimator.configuration().base_position_m - other_yaw.configuration().base_position_m)
                .norm() +
            rotation_error_rad(estimator.configuration().base_rotation,
                               other_yaw.configuration().base_rotation));
  }
  std::printf(
      "tilt error %.3g -> %.3g rad in %d ticks (per-tick ratio off 1 - gain by %.3g); yaw "
      "change %.3g rad; anchor shift %.3g m; anchor twist %.3g; IMU yaw offset effect %.3g\n",
      first_error, previous_error, kTicks, worst_ratio, worst_yaw, worst_anchor_shift, worst_twist,
      worst_yaw_independence);
  EXPECT_LT(worst_ratio, 1e-7);
  EXPECT_LT(previous_error, 0.1 * std::pow(1.0 - kGain, kTicks) * 1.001);
  EXPECT_LT(worst_yaw, 1e-12);
  EXPECT_LT(worst_anchor_shift, 1e-12);
  EXPECT_LT(worst_twist, 1e-12);
  EXPECT_LT(worst_yaw_independence, 1e-12);

  // Once converged, the estimated tilt of the base is the true one.
  const double t = kTicks * kTick_s;
  estimator.set_imu_fusion(1.0);
  ASSERT_TRUE(estimator.update(scene.trajectory.s(t), scene.trajectory.ds(t), d));
  ASSERT_TRUE(estimator.fuse_imu(scene.imu(t, kImuYawOffset_rad), d));
  const model::Configuration truth =
      true_configuration(scene.trajectory.s(t), FrameId::l_upper_leg_contact,
                         scene.world_R_thigh_true, kWorldPThigh, check);
  EXPECT_LT(tilt_error_rad(estimator.configuration().base_rotation, truth.base_rotation), 1e-12);
}

}  // namespace
