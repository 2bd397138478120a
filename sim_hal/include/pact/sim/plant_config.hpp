// How the simulated plant steps and how its devices behave: physics, the simulated joint
// boards, sensor imperfections. The defaults are the converged bench of docs/simulation.md
// ("The plant's convergence"); every number's source is given there.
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

// A simulated joint board: the mode and setpoint it is sent, turned into a motor torque, and
// the gearbox between the motor and the link. None of this is in the controller's model.
struct BoardConfig {
  // Position mode (the partner's boards): PD in the board, per joint group.
  double position_kp_Nm_rad = 200.0;
  double position_kd_Nm_s_rad = 4.0;
  double arm_position_kp_Nm_rad = 60.0;  // shoulders and elbows
  double arm_position_kd_Nm_s_rad = 1.5;
  // The torque loop: the link torque follows the motor's command with a first-order lag.
  double torque_lag_time_constant_s = 2e-3;
  // Gearbox friction, applied as a torque: viscous, and Coulomb regularized below
  // coulomb_velocity_rad_s (tanh). The regularization's slope, coulomb / velocity, stays under
  // the lightest link's inertia over the step (a foot about its ankle, about 1.5e-3 kg m^2, at
  // 1 ms), so that the explicit torque cannot ring; exact dry friction as ODE motor rows made
  // the exact stepper 2.3 times slower.
  double viscous_friction_Nm_s_rad = 0.05;
  double coulomb_friction_Nm = 0.3;
  double coulomb_velocity_rad_s = 0.2;
};

// ODE's two steppers: the iterative projected Gauss-Seidel one (dWorldQuickStep) and the
// exact one (dWorldStep: a dense LCP, Dantzig's pivoting).
enum class Stepper : int { kQuick, kExact };

struct SolverConfig {
  Stepper stepper = Stepper::kExact;
  int substeps = 1;     // physics steps per firmware tick
  int iterations = 40;  // QuickStep only: Gauss-Seidel sweeps per step
  double sor_w = 1.3;   // QuickStep only: over-relaxation factor
  // Islands stepped in parallel; 1: on the calling thread. More than 1 gains about 10 % and
  // gives up bit-for-bit repeatable runs (ODE's threads share its memory arenas).
  int threads = 1;
};

// Every contact point as a spring and a damper along its normal. ODE's ERP and CFM are
// derived from them for the step length h, erp = h k / (h k + c), cfm = 1 / (h k + c), so the
// contact's physics does not change when the step does.
struct ContactMaterial {
  double stiffness_N_m = 1.6e5;
  double damping_N_s_m = 1.6e3;
};

// The joints' constraint rows: rigid, their drift corrected with a time constant (erp = h /
// tau), and a small regularization.
struct JointConstraints {
  double drift_time_constant_s = 2.5e-3;
  double cfm = 1e-9;
};

// Each hand's grip on the bar, as a spring and a damper between the hand and the bar: a hand
// gives about a millimetre under 30 N, and turns on the bar against its fingers' friction.
// - The partner's hands: ODE weld rows softened to this stiffness (ERP and CFM as for
//   contacts), so that the redundant rows of the loop through its two arms have a determinate
//   internal force, the same at every step.
// - The robot's hands: the same spring, applied as forces between the hand and the bar, so
//   that ODE steps the two agents as two islands (two dense problems of half the rows, in
//   parallel) rather than one; stable while (k / m) h^2 and c h / m stay well under 1 for the
//   hand's body (about 0.04 and 0.2 at 1 ms).
// stiffness <= 0: rigid welds on both sides (one island).
struct GripCompliance {
  double stiffness_N_m = 3e4;
  double damping_N_s_m = 150.0;
  double rotational_stiffness_Nm_rad = 30.0;
  double rotational_damping_Nm_s_rad = 0.3;
};

struct PlantConfig {
  double period_s = 0.001;  // one firmware tick
  SolverConfig solver{};
  ContactMaterial contact{};
  JointConstraints joints{};
  GripCompliance grip{};
  BoardConfig boards{};
  SensorNoise noise{};
  bool one_tick_delay = true;  // samples read at tick k are those of tick k - 1, as over CAN

  // The bench the stand-up was first tuned on: QuickStep at 40 iterations, two substeps, hard
  // contacts (ERP 0.2 and CFM 1e-6 at 0.5 ms), no Coulomb friction or torque lag, fresh
  // samples. Its wrenches are mostly solver error (docs/simulation.md): kept only so that the
  // controller's existing stand-up tests run where they were made, until the controller is
  // made for the converged bench.
  static PlantConfig unconverged_quickstep40() {
    PlantConfig c;
    c.solver = {Stepper::kQuick, 2, 40, 1.3, 1};
    c.contact = {4e8, 8e5};
    c.joints = {2.5e-3, 1e-9};
    c.grip.stiffness_N_m = 0.0;
    c.boards.torque_lag_time_constant_s = 0.0;
    c.boards.coulomb_friction_Nm = 0.0;
    c.one_tick_delay = false;
    return c;
  }
};

}  // namespace pact::sim
