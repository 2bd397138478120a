// The binary log: a header, then one fixed-size record per logged tick, little-endian, exactly
// as these structs lie in memory (both are trivially copyable with no padding holes that vary).
// tools/log2csv reads it; the record layout is versioned by kLogVersion and its size.
#pragma once

#include <array>
#include <cstdint>

namespace pact::firmware {

inline constexpr std::array<char, 8> kLogMagic = {'P', 'A', 'C', 'T', 'L', 'O', 'G', '\0'};
inline constexpr std::uint32_t kLogVersion = 2;
inline constexpr int kLogMaxJoints = 32;

struct LogHeader {
  std::array<char, 8> magic = kLogMagic;
  std::uint32_t version = kLogVersion;
  std::uint32_t record_bytes = 0;  // sizeof(LogRecord) of the writer
  std::uint32_t robot_joints = 0;
  std::uint32_t partner_joints = 0;
  double period_s = 0.0;
  std::array<char, 32> model_name{};  // the robot's generated model
};

struct LogRecord {
  std::uint64_t tick = 0;
  double time_s = 0.0;  // the backend's time stamp of the sensor frame
  std::uint32_t state = 0;
  std::uint32_t faults = 0;
  // Timing of this tick (ns).
  std::int64_t wake_latency_ns = 0;
  std::int64_t compute_ns = 0;
  std::int64_t control_ns = 0;
  std::uint32_t overrun = 0;
  std::uint32_t torque_limited_joints = 0;
  // The controller's view (estimates, references, law terms).
  std::array<double, 3> com_m{};
  std::array<double, 3> com_desired_m{};
  std::array<double, 6> momentum{};  // [linear kg m/s; angular kg m^2/s]
  std::array<double, 6> momentum_desired{};
  double alpha = 0.0;
  double V = 0.0;
  std::array<double, 3> left_hand_force_world_N{};
  std::array<double, 3> right_hand_force_world_N{};
  std::array<double, 2> foot_force_z_world_N{};   // left, right
  double seat_force_z_world_N = 0.0;              // both upper legs
  double base_tilt_rad = 0.0;                     // of the estimated base
  double dV_sent = 0.0;                           // for the torque sent (TickStatus)
  std::array<double, 6> partner_momentum_rate{};  // b_H [N; N m]
  // The QP on the feet (zero seated): its solve time, iterations and active constraints.
  std::int64_t qp_solve_ns = 0;
  std::uint32_t qp_iterations = 0;
  std::uint32_t qp_active_constraints = 0;
  std::array<double, kLogMaxJoints> robot_torque_command_Nm{};
  std::array<double, kLogMaxJoints> partner_torque_measured_Nm{};
};

}  // namespace pact::firmware
