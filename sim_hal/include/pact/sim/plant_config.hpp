// How the simulated plant steps and how its devices behave: physics, the simulated joint
// boards, sensor imperfections. Defaults are the demo's.
#pragma once

#include <cstdint>

namespace pact::sim {

struct SensorNoise {
  bool enabled = false;
  std::uint64_t seed = 1;  // same seed, same run
  // Standard deviations of white noise, and of a constant bias drawn once at start.
  double position_rad = 2e-4;
  double velocity_rad_s = 5e-3;
  double torque_Nm = 0.1;
  double force_N = 0.5;
  double moment_Nm = 0.02;
  double gyro_rad_s = 2e-3;
  double accel_m_s2 = 0.02;
  double position_bias_rad = 2e-4;
  double torque_bias_Nm = 0.05;
  double force_bias_N = 0.5;
};

// A simulated joint board: the mode and setpoint it is sent, turned into a motor torque.
struct BoardConfig {
  // Position mode (the partner's boards): PD in the board, per joint group.
  double position_kp_Nm_rad = 200.0;
  double position_kd_Nm_s_rad = 4.0;
  double arm_position_kp_Nm_rad = 60.0;  // shoulders and elbows
  double arm_position_kd_Nm_s_rad = 1.5;
  // Viscous friction of every gearbox, unmodelled by the controller.
  double viscous_friction_Nm_s_rad = 0.05;
};

struct PlantConfig {
  double period_s = 0.001;  // one firmware tick
  int substeps = 2;         // physics steps per tick
  int solver_iterations = 40;
  double contact_erp = 0.2;
  double contact_cfm = 1e-6;
  double joint_erp = 0.2;
  double joint_cfm = 1e-9;
  BoardConfig boards{};
  SensorNoise noise{};
  bool one_tick_delay = false;  // samples read at tick k are those of tick k - 1
};

}  // namespace pact::sim
