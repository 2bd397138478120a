// Places the experiment: postures from the design note, soles flattened by the ankles, the
// chair under the thighs, the partner's arms brought to the robot's hands by a small
// damped-least-squares inverse kinematics.
#include "pact/sim/sit_to_stand_scene.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "pact/sim/agent_kinematics.hpp"

namespace pact::sim {

namespace {

[[noreturn]] void fail(const AgentModel& m, const std::string& what) {
  throw std::invalid_argument("sit-to-stand scene: model '" + m.name + "': " + what);
}

int joint_index(const AgentModel& m, const std::string& name) {
  for (int j = 0; j < static_cast<int>(m.joints.size()); ++j) {
    if (m.joints[j].name == name) return j;
  }
  fail(m, "has no joint '" + name + "'");
}

int frame_index(const AgentModel& m, const std::string& name) {
  const int f = m.frame(name);
  if (f < 0) fail(m, "has no frame '" + name + "'");
  return f;
}

// Postures stay 0.02 rad inside the joint limits (the design note's seated elbow, 0.2473 rad, is
// beyond this model's 0.2618 rad stop).
void set(const AgentModel& m, AgentPose& p, const std::string& joint, double rad) {
  const int j = joint_index(m, joint);
  p.joints_rad[j] = std::clamp(rad, m.joints[j].lower_rad + 0.02, m.joints[j].upper_rad - 0.02);
}

// Legs and arms get the same values on both sides (the iCub's joint signs mirror).
void set_both(const AgentModel& m, AgentPose& p, const std::string& joint, double rad) {
  set(m, p, "l_" + joint, rad);
  set(m, p, "r_" + joint, rad);
}

Eigen::Isometry3d pose_of(const AgentModel& m, const AgentPose& p, int frame) {
  return frame_pose(m, body_poses(m, p), frame);
}

// Turns ankle pitch and roll until each sole's normal is vertical.
void flatten_soles(const AgentModel& m, AgentPose& p) {
  for (const char* side : {"l_", "r_"}) {
    const int sole = frame_index(m, std::string(side) + "sole");
    const int jp = joint_index(m, std::string(side) + "ankle_pitch");
    const int jr = joint_index(m, std::string(side) + "ankle_roll");
    auto residual = [&]() {
      const Eigen::Vector3d z = pose_of(m, p, sole).linear().col(2);
      return Eigen::Vector2d(z.x(), z.y());
    };
    for (int it = 0; it < 20; ++it) {
      const Eigen::Vector2d r = residual();
      if (r.norm() < 1e-12) break;
      Eigen::Matrix2d J;
      const int js[2] = {jp, jr};
      for (int c = 0; c < 2; ++c) {
        p.joints_rad[js[c]] += 1e-7;
        J.col(c) = (residual() - r) / 1e-7;
        p.joints_rad[js[c]] -= 1e-7;
      }
      const Eigen::Vector2d dx = J.colPivHouseholderQr().solve(-r);
      p.joints_rad[jp] += dx(0);
      p.joints_rad[jr] += dx(1);
    }
    if (residual().norm() > 1e-6) fail(m, "cannot make the sole flat with the ankle");
  }
}

// Raises or lowers the base so the lowest point of the feet touches z = 0.
void stand_on_ground(const AgentModel& m, AgentPose& p) {
  const auto T = body_poses(m, p);
  const int feet[2] = {m.frames[frame_index(m, "l_sole")].body,
                       m.frames[frame_index(m, "r_sole")].body};
  double lowest = 1e9;
  for (const ShapeSpec& s : m.shapes) {
    if (s.body == feet[0] || s.body == feet[1]) {
      lowest = std::min(lowest, lowest_point_z(s, shape_pose(T, s)));
    }
  }
  if (lowest > 1e8) fail(m, "the feet have no collision shape");
  p.base_p_m.z() -= lowest;
}

// Arm joints of one agent that reach the targets with both hand frames (position only).
void reach(const AgentModel& m, AgentPose& p, const int hands[2],
           const Eigen::Vector3d targets[2]) {
  const char* sides[2] = {"l_", "r_"};
  const char* names[4] = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow"};
  int js[8];
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 4; ++k) js[4 * s + k] = joint_index(m, std::string(sides[s]) + names[k]);
  }
  auto residual = [&]() {
    Eigen::Matrix<double, 6, 1> r;
    const auto T = body_poses(m, p);
    for (int s = 0; s < 2; ++s)
      r.segment<3>(3 * s) = frame_pose(m, T, hands[s]).translation() - targets[s];
    return r;
  };
  for (int it = 0; it < 500; ++it) {
    const Eigen::Matrix<double, 6, 1> r = residual();
    if (r.norm() < 1e-9) break;
    Eigen::Matrix<double, 6, 8> J;
    for (int c = 0; c < 8; ++c) {
      p.joints_rad[js[c]] += 1e-7;
      J.col(c) = (residual() - r) / 1e-7;
      p.joints_rad[js[c]] -= 1e-7;
    }
    const double lambda2 = 1e-3;
    Eigen::Matrix<double, 8, 1> dx =
        J.transpose() *
        (J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(-r);
    if (dx.norm() > 0.05) dx *= 0.05 / dx.norm();  // small steps: the map is far from linear
    for (int c = 0; c < 8; ++c) {
      const JointSpec& lim = m.joints[js[c]];
      p.joints_rad[js[c]] =
          std::clamp(p.joints_rad[js[c]] + dx(c), lim.lower_rad + 0.05, lim.upper_rad - 0.05);
    }
  }
}

void scale_masses(AgentModel& m, double error, unsigned seed) {
  if (error == 0.0) return;
  std::vector<int> order(m.bodies.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  for (std::size_t k = 0; k < order.size(); ++k) {
    BodySpec& b = m.bodies[order[k]];
    const double scale = 1.0 + (k % 2 == 0 ? error : -error);
    b.mass_kg *= scale;
    for (double& i : b.inertia_kgm2) i *= scale;
  }
}

SensorSites standard_sites(const AgentModel& m) {
  SensorSites s;
  const char* frames[hal::kNumWrenchSites] = {
      "l_hand_contact", "r_hand_contact",      "l_sole",
      "r_sole",         "l_upper_leg_contact", "r_upper_leg_contact"};
  for (int k = 0; k < hal::kNumWrenchSites; ++k) s.wrench_frame[k] = frame_index(m, frames[k]);
  s.imu_frame = frame_index(m, "imu_frame");
  return s;
}

}  // namespace

Scene make_sit_to_stand_scene(const AgentModel& partner, const AgentModel& robot,
                              const SceneOptions& options) {
  Scene scene;
  scene.friction = options.friction;
  scene.has_bar = options.bar;

  // The robot, seated: the design note's seated posture (state 2), base upright at the origin,
  // with two changes this model needs.
  // - The feet drawn back under the knees (knee -1.95 rad, not -1.7365), as a person does
  //   before standing up. With the note's knee the soles are 9 cm ahead of the seated CoM, and
  //   leaning cannot bring it there: the hips stop at 2.34 rad and the hands stay on the bar,
  //   so the CoM stalled at 4.5 cm behind the soles. Now they are 5 cm ahead of it.
  // - The arms a little off their stops (shoulder pitch -1.61, elbow 0.31 rad): the note's
  //   -1.6455 and 0.2473 put both at or beyond this model's stops, where the stop's torque is
  //   one the controller's model does not have. (Further off, the partner's arms no longer
  //   reach the robot's hands within 1 mm.)
  AgentSetup& r = scene.robot;
  r.model = robot;
  r.sites = standard_sites(robot);
  r.pose.joints_rad.assign(robot.joints.size(), 0.0);
  set_both(robot, r.pose, "hip_pitch", 1.5402);
  set_both(robot, r.pose, "hip_roll", 0.1594);
  set_both(robot, r.pose, "knee", -1.95);
  set_both(robot, r.pose, "ankle_pitch", -0.2814);
  set_both(robot, r.pose, "shoulder_pitch", -1.61);
  set_both(robot, r.pose, "shoulder_roll", 0.4363);
  set_both(robot, r.pose, "shoulder_yaw", 0.5862);
  set_both(robot, r.pose, "elbow", 0.31);
  set(robot, r.pose, "torso_pitch", 0.4363);
  flatten_soles(robot, r.pose);
  stand_on_ground(robot, r.pose);

  // The chair: from behind the hips to short of the knees, its top touching the thighs.
  {
    const auto T = body_poses(robot, r.pose);
    const int thighs[2] = {robot.frames[frame_index(robot, "l_upper_leg_contact")].body,
                           robot.frames[frame_index(robot, "r_upper_leg_contact")].body};
    double knee_x = 1e9;
    for (int thigh : thighs) {
      for (std::size_t k = 0; k < robot.bodies.size(); ++k) {
        if (robot.bodies[k].parent == thigh) knee_x = std::min(knee_x, T[k].translation().x());
      }
    }
    if (knee_x > 1e8) fail(robot, "the thighs have no knee");
    // The top touches the thighs where they are lowest over the chair (an inclined thigh is
    // lowest at the knee, past the front edge). The front edge stops short of the knees and of
    // the shanks, which slope back under the knees: a chair through a shank makes ODE throw the
    // robot off it at the first step.
    const double back = T[0].translation().x() - 0.20;
    auto top_for = [&](double front) {
      double top = INFINITY;
      for (const ShapeSpec& s : robot.shapes) {
        if (s.body == thighs[0] || s.body == thighs[1]) {
          top = std::min(top, lowest_point_z_within_x(s, shape_pose(T, s), back, front));
        }
      }
      return top;
    };
    auto clear_of_others = [&](double front, double top) {
      for (const ShapeSpec& s : robot.shapes) {
        if (s.body == thighs[0] || s.body == thighs[1]) continue;
        if (lowest_point_z_within_x(s, shape_pose(T, s), back, front) < top + 0.01) return false;
      }
      return true;
    };
    double front = knee_x - 0.07;
    while (front > back + 0.10 && !clear_of_others(front, top_for(front))) front -= 0.005;
    const double top = top_for(front);
    if (!std::isfinite(top) || !clear_of_others(front, top)) {
      fail(robot, "no chair fits under the thighs without touching another link");
    }
    scene.chair_size_m = {front - back, 0.40, top};
    scene.chair_center_m = {0.5 * (front + back), 0.0, 0.5 * top};
  }

  // The partner, standing, facing the robot, knees slightly bent, hands on the robot's hands.
  AgentSetup& h = scene.partner;
  h.model = partner;
  h.sites = standard_sites(partner);
  h.pose.joints_rad.assign(partner.joints.size(), 0.0);
  h.pose.base_R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  set_both(partner, h.pose, "hip_pitch", 0.25);
  set_both(partner, h.pose, "knee", -0.45);
  set_both(partner, h.pose, "ankle_pitch", -0.2);
  set_both(partner, h.pose, "shoulder_pitch", -0.8);
  set_both(partner, h.pose, "shoulder_roll", 0.3);
  set_both(partner, h.pose, "elbow", 0.8);
  set(partner, h.pose, "torso_pitch", 0.2);
  flatten_soles(partner, h.pose);
  stand_on_ground(partner, h.pose);

  const auto Tr = body_poses(robot, r.pose);
  const int r_hands[2] = {frame_index(robot, "r_hand_contact"),
                          frame_index(robot, "l_hand_contact")};
  const int h_hands[2] = {frame_index(partner, "l_hand_contact"),
                          frame_index(partner, "r_hand_contact")};
  const Eigen::Vector3d targets[2] = {frame_pose(robot, Tr, r_hands[0]).translation(),
                                      frame_pose(robot, Tr, r_hands[1]).translation()};
  if (options.bar) {
    // Stand the partner where its arms reach the bar comfortably: the nearest distance with
    // the elbows bent by at least 0.5 rad.
    const AgentPose start = h.pose;
    const int elbow = joint_index(partner, "l_elbow");
    double best_error = 1e9;
    AgentPose best = start;
    for (double d = 0.0; d <= 0.60; d += 0.01) {
      AgentPose p = start;
      p.base_p_m.x() = targets[0].x() + d;
      reach(partner, p, h_hands, targets);
      const auto T = body_poses(partner, p);
      double err = 0.0;
      for (int s = 0; s < 2; ++s) {
        err = std::max(err, (frame_pose(partner, T, h_hands[s]).translation() - targets[s]).norm());
      }
      if (err < 1e-4 && p.joints_rad[elbow] >= 0.5) {
        best = p;
        best_error = err;
        break;
      }
      if (err < best_error) {
        best_error = err;
        best = p;
      }
    }
    if (best_error > 0.01) fail(partner, "its hands cannot reach the robot's hands");
    h.pose = best;
    scene.grasps = {{r_hands[0], h_hands[0]}, {r_hands[1], h_hands[1]}};
  } else {
    h.pose.base_p_m.x() = targets[0].x() + 0.6;
  }
  scale_masses(r.model, options.robot_mass_error, options.robot_mass_error_seed);
  return scene;
}

Eigen::Isometry3d start_pose(const Scene& scene, Agent agent, const std::string& frame) {
  const AgentSetup& a = scene.agent(agent);
  return frame_pose(a.model, body_poses(a.model, a.pose), frame_index(a.model, frame));
}

}  // namespace pact::sim
