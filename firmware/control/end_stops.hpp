// Joints resting on their end stops, held there: a model of the scene the model check
// (`tools/pact validate`) compares with the controller's, which leaves every joint free.
//
// A joint pressed against its stop does not accelerate into it: the stop's reaction torque is
// whatever keeps its acceleration zero, a one-row constraint ddq_j = 0. It is carried as a lock
// inertia added to the joint's diagonal entry of M before the factorization: with M' = M +
// a e_j e_j^T, M' ddq = B tau - h gives ddq_j = O(1/a), and -a ddq_j tends to the stop's
// reaction, so that every other quantity (the contact wrenches, the momentum rate, the other
// joints' accelerations) is the constrained system's to O(1/a) (checked against the KKT solve
// with the joint's row). A joint is held while its reading is within the tolerance of a stop;
// its velocity does not decide, because on the stop it is the stop's own correction, a few
// 0.01 rad/s either way. The stop is one-sided and the hold is not: it is right for a torque
// that presses the joint on, which the model check's torques, sent by a controller that held
// nothing, need not be. Why the controller does not hold the robot's own joints is in
// docs/controller.md ("Joints on their stops").
//
// Header-only; no heap.
#pragma once

#include <cstdint>

namespace pact::firmware {

struct EndStopModel {
  // Within this of a stop, a joint is on it (the bench's stops give a few 1e-4 rad under load).
  double tolerance_rad = 0.005;
  // a: the model's error on the held joint's acceleration is its torque over a, 0.06 rad/s^2
  // for 60 N m at 1e3 kg m^2, against a joint's own inertia (M_jj) of 1e-3 to 1 kg m^2.
  double lock_inertia_kg_m2 = 1e3;
};

// Bit j set: joint j is within the tolerance of a stop of `Model::kJointLimits` (or past it).
// Samples: indexable by joint, each with a .position_rad.
template <typename Model, typename Samples>
std::uint32_t joints_on_stops(const Samples& joints, const EndStopModel& m) noexcept {
  static_assert(Model::kNumJoints <= 32, "one bit per joint");
  std::uint32_t on = 0;
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& limit = Model::kJointLimits[j];
    const double q = joints[j].position_rad;
    if (q <= limit.lower_rad + m.tolerance_rad || q >= limit.upper_rad - m.tolerance_rad) {
      on |= std::uint32_t{1} << j;
    }
  }
  return on;
}

// The lock inertia on the diagonal of `d.mass_matrix` for each joint of `held`: call between
// Model::mass_matrix and Model::factorize_mass_matrix.
template <typename Model>
void hold_joints_on_stops(std::uint32_t held, const EndStopModel& m,
                          typename Model::Data& d) noexcept {
  for (int j = 0; j < Model::kNumJoints; ++j) {
    if (held >> j & 1u) d.mass_matrix(6 + j, 6 + j) += m.lock_inertia_kg_m2;
  }
}

}  // namespace pact::firmware
