// What one controller tick reports: plain data a logger or telemetry copies out as it is.
#pragma once

#include <array>
#include <cstdint>

#include "control/contact_set.hpp"
#include "control/partner_aware_law.hpp"
#include "statemachine/sit_to_stand.hpp"

namespace pact::firmware {

// Fault bits: stable numbers. Any fault latches the safe state until an explicit reset.
enum Fault : std::uint32_t {
  kFaultNotInitialized = 1u << 0,
  kFaultSensorNonFinite = 1u << 1,   // NaN or infinity in a sensor value
  kFaultSensorInvalid = 1u << 2,     // a device flagged its sample invalid
  kFaultSensorOutOfRange = 1u << 3,  // finite but impossible (beyond limits, too fast, too big)
  kFaultCommandNonFinite = 1u << 4,  // the law produced NaN: never sent
  kFaultEstimator = 1u << 5,         // the base estimate could not be formed
  kFaultExternal = 1u << 6,          // set by the caller (e-stop, a lost device, a missed deadline)
  kFaultDevice = 1u << 7,            // a device reported a nonzero fault word
  kFaultOverrun = 1u << 8,           // the loop missed its deadline too many ticks in a row
  kFaultStopped = 1u << 9,           // the operator stopped control (start re-enables)
  kFaultEStop = 1u << 10,            // the operator's emergency stop (only reset re-enables)
};

inline constexpr int kStatusMaxJoints = 32;

struct TickStatus {
  std::uint64_t tick = 0;
  double time_s = 0.0;
  SitToStandState state = SitToStandState::kBalancingSeated;
  ControlMode mode = ControlMode::kPartnerAware;
  std::uint32_t faults = 0;                 // latched fault bits
  std::uint32_t torque_limited_joints = 0;  // bit j: joint j saturated this tick (not a fault)
  bool safe_state = true;                   // commands are zero torque plus damping

  double alpha = 0.0;           // partner's contribution along the task error (< 0: it helps)
  double V = 0.0;               // Lyapunov function
  double dV_predicted = 0.0;    // the law's, for its own unsaturated torque
  double dV_sent = 0.0;         // the model's, for the torque sent (PartnerAwareLaw::V_rate)
  std::array<double, 6> chi{};  // centroidal momentum [linear; angular]
  std::array<double, 6> chi_desired{};
  std::array<double, 6> chi_error{};
  // The momentum rate the coupled model predicts for the commanded (saturated) torques,
  // A tau + b_H + c: against the measured rate it shows how far the model is from the plant.
  std::array<double, 6> chi_rate_model{};
  // The momentum observer's estimate of the model's error on that rate, included in it (zero
  // when the observer is off or not yet acting).
  std::array<double, 6> momentum_rate_bias{};
  // b_H: the partner's share of that rate, what its measured torques do to the robot's
  // momentum through the coupled model (N, N m); alpha is it along the task error.
  std::array<double, 6> partner_momentum_rate{};
  std::array<double, 3> com_m{};
  std::array<double, 3> com_desired_m{};

  int contact_count = 0;
  std::array<ContactKind, kMaxContacts> contact_kinds{};
  std::array<double, kMaxConstraintRows> contact_wrenches{};  // f*, 6 per contact, world axes
  int dropped_pivots = 0;                                     // rank lost by Gamma this tick

  // Measured contact forces in world axes (the estimated frames), for logs and operators.
  std::array<std::array<double, 3>, 2> hand_force_world_N{};  // left, right hand
  std::array<double, 2> foot_force_z_world_N{};               // left, right sole
  double seat_force_z_world_N = 0.0;                          // both upper legs
  double base_tilt_rad = 0.0;  // angle between the estimated base z axis and the world's

  int num_joints = 0;
  std::array<double, kStatusMaxJoints> torque_command_Nm{};
  std::uint32_t transitions = 0;  // count so far
  // The QP on the feet this tick (zero when it did not run): its iterations, the constraints
  // active at its answer and those of the last tick's it began from, and whether that answer
  // was optimal (else the last optimal torque was held).
  int qp_iterations = 0;
  int qp_active_constraints = 0;
  int qp_warm_constraints = 0;
  bool qp_optimal = false;
  // The QP's solve on the clock given to SitToStandController::time_solves_on (0 without one).
  double qp_solve_time_s = 0.0;
  double compute_time_s = 0.0;  // filled by the loop that times the tick
};

}  // namespace pact::firmware
