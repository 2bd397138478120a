// A plausible sensor frame of the experiment for tests and benchmarks: the robot seated
// (hips 1.54, knees -1.74, ankles -0.28 rad), both agents with their arms forward, every sample
// valid, small joint velocities and partner torques so that nothing is trivially zero.
#pragma once

#include <array>
#include <cmath>

#include "pact/hal/sensor_frame.hpp"

namespace pact::test {

template <typename Model>
hal::SensorFrame<Model::kNumJoints, Model::kNumJoints> seated_sensor_frame(double t_s,
                                                                           bool moving = false) {
  using J = typename Model::Joint;
  hal::SensorFrame<Model::kNumJoints, Model::kNumJoints> s;
  s.time_s = t_s;
  for (auto* a : {&s.robot, &s.partner}) {
    for (auto& j : a->joints) j = {0.0, 0.0, 0.0, 0, true};
    for (auto& w : a->wrenches) w.valid = true;
    a->imu.valid = true;
  }
  auto set = [](auto& a, J j, double rad) { a.joints[static_cast<int>(j)].position_rad = rad; };
  for (auto [hp, kn, ap] : {std::array<J, 3>{J::l_hip_pitch, J::l_knee, J::l_ankle_pitch},
                            std::array<J, 3>{J::r_hip_pitch, J::r_knee, J::r_ankle_pitch}}) {
    set(s.robot, hp, 1.54);
    set(s.robot, kn, -1.74);
    set(s.robot, ap, -0.28);
  }
  for (auto* a : {&s.robot, &s.partner}) {
    for (auto [sp, el] : {std::array<J, 2>{J::l_shoulder_pitch, J::l_elbow},
                          std::array<J, 2>{J::r_shoulder_pitch, J::r_elbow}}) {
      set(*a, sp, -1.3);
      set(*a, el, 0.5);
    }
  }
  if (moving) {
    for (int j = 0; j < Model::kNumJoints; ++j) {
      s.robot.joints[j].velocity_rad_s = 0.05 * std::sin(j);
      s.partner.joints[j].velocity_rad_s = 0.05 * std::cos(j);
      s.partner.joints[j].torque_Nm = 2.0 * std::sin(3.0 * j);
    }
  }
  return s;
}

}  // namespace pact::test
