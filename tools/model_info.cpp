// Prints what the generated model computes in the seated posture of the sit-to-stand
// experiment: mass, CoM and both soles' poses. Stands in for the demo until the simulation.
#include <cmath>
#include <cstdio>

#include "pact_icub_algorithms.hpp"

namespace m = pact::model::pact_icub;

int main() {
  m::Configuration q;
  // Seated posture of the design note (rad): legs, torso pitch and arms.
  const double hip_pitch = 1.5402, hip_roll = 0.1594, knee = -1.7365, ankle_pitch = -0.2814;
  const double shoulder_pitch = -1.6455, shoulder_roll = 0.4363, shoulder_yaw = 0.5862,
               elbow = 0.2473, torso_pitch = 0.4363;
  auto set = [&](m::Joint j, double v) { q.joint_positions_rad(static_cast<int>(j)) = v; };
  set(m::Joint::torso_pitch, torso_pitch);
  for (auto [p, r, y, e] :
       {std::array<m::Joint, 4>{m::Joint::l_shoulder_pitch, m::Joint::l_shoulder_roll,
                                m::Joint::l_shoulder_yaw, m::Joint::l_elbow},
        std::array<m::Joint, 4>{m::Joint::r_shoulder_pitch, m::Joint::r_shoulder_roll,
                                m::Joint::r_shoulder_yaw, m::Joint::r_elbow}}) {
    set(p, shoulder_pitch);
    set(r, shoulder_roll);
    set(y, shoulder_yaw);
    set(e, elbow);
  }
  for (auto [hp, hr, k, ap] :
       {std::array<m::Joint, 4>{m::Joint::l_hip_pitch, m::Joint::l_hip_roll, m::Joint::l_knee,
                                m::Joint::l_ankle_pitch},
        std::array<m::Joint, 4>{m::Joint::r_hip_pitch, m::Joint::r_hip_roll, m::Joint::r_knee,
                                m::Joint::r_ankle_pitch}}) {
    set(hp, hip_pitch);
    set(hr, hip_roll);
    set(k, knee);
    set(ap, ankle_pitch);
  }
  static m::Data d;
  m::update_all(q, m::DofVector::Zero(), d);
  std::printf("model %s: %d joints, %d bodies, %d frames, %d collision shapes\n", m::kModelName,
              m::kNumJoints, m::kNumBodies, m::kNumFrames, m::kNumCollisions);
  std::printf("total mass: %.3f kg\n", m::kTotalMass_kg);
  std::printf("seated posture, base at the origin:\n");
  std::printf("  CoM: (%.4f, %.4f, %.4f) m\n", d.com_position_m.x(), d.com_position_m.y(),
              d.com_position_m.z());
  for (m::FrameId f : {m::FrameId::l_sole, m::FrameId::r_sole, m::FrameId::l_upper_leg_contact,
                       m::FrameId::r_upper_leg_contact}) {
    const int i = static_cast<int>(f);
    const Eigen::Vector3d p = d.frame_position_m[i];
    const Eigen::Matrix3d& R = d.frame_rotation[i];  // roll-pitch-yaw as in URDF (Z-Y-X)
    const Eigen::Vector3d rpy(std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)),
                              std::atan2(R(1, 0), R(0, 0)));
    std::printf("  %-20s position (%.4f, %.4f, %.4f) m, roll-pitch-yaw (%.3f, %.3f, %.3f) rad\n",
                m::kFrameNames[i], p.x(), p.y(), p.z(), rpy.x(), rpy.y(), rpy.z());
  }
  std::printf("  gravity torque at the knees: %.2f / %.2f N m\n",
              d.gravity_forces(6 + static_cast<int>(m::Joint::l_knee)),
              d.gravity_forces(6 + static_cast<int>(m::Joint::r_knee)));
  return 0;
}
