// One simulated sit-to-stand: the firmware's controller and the partner's driver on the ODE
// plant through the HAL, tick by tick in lockstep, with a per-tick record and a summary. The
// demo, the comparison table and the `sim` tests all run this.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/partner_aware_law.hpp"
#include "model_check.hpp"
#include "pact/hal/sensor_frame.hpp"
#include "pact/sim/plant.hpp"
#include "pact_icub_algorithms.hpp"
#include "partner/partner_driver.hpp"
#include "sim_experiment.hpp"

namespace pact::demo {

// What an open-loop replay of a run needs (plant_study.hpp): every tick's commands to both
// agents, and the plant's state every snapshot_every_ticks ticks, before that tick's step.
struct ReplayLog {
  int snapshot_every_ticks = 50;
  int joints = 0;                        // per agent
  std::vector<hal::JointCommand> robot;  // tick-major: tick k's at [k * joints, ...)
  std::vector<hal::JointCommand> partner;
  std::vector<sim::PlantState> snapshots;  // snapshot i before tick i * snapshot_every_ticks
};

struct RunOptions {
  ExperimentOptions experiment;  // modes, model error, the bench, bar
  double duration_s = 20.0;
  bool keep_records = true;
  bool progress = false;              // a progress line on stderr
  ReplayLog* replay_log = nullptr;    // if given, filled for replays
  ModelCheck* model_check = nullptr;  // if given, the coupled model against the plant per tick
  // If given, filled with every tick's frame as the robot's controller read it: replayed into a
  // fresh controller of the experiment's configuration, they repeat the run's ticks.
  std::vector<hal::SensorFrame<model::pact_icub::kNumJoints, model::pact_icub::kNumJoints>>*
      controller_inputs = nullptr;
};

// One tick, as logged and plotted.
struct TickRecord {
  double time_s;
  int state;
  std::uint32_t faults;
  std::array<double, 3> com_m, com_desired_m;  // true (plant) and reference
  std::array<double, 3> com_estimated_m;       // as the controller estimates it
  std::array<double, 6> momentum, momentum_desired;
  std::array<double, 6> momentum_rate_model;  // what the controller's model predicts
  double alpha, V;
  std::array<double, 32> robot_torque_Nm;
  std::array<double, 32> partner_torque_Nm;
  std::array<double, 32> robot_position_rad, partner_position_rad;  // encoders
  std::array<double, 2> hand_force_x_N;        // world x-force on each robot hand, as measured
  std::array<double, 2> hand_force_z_N;        // and its world z-force (< 0: pulled down)
  std::array<double, 2> hand_force_x_model_N;  // as the controller's coupled model predicts it
  std::array<double, 2> foot_force_z_N;
  double chair_force_N;            // world z (what the seat carries)
  double chair_force_magnitude_N;  // the magnitude (a leg against the chair's front face too)
  double base_tilt_rad;
  double base_pitch_rad;         // signed (base_lean.hpp): < 0 the pelvis leans back
  double sole_x_m;               // true mean x of the two sole frames: where the support is
  std::array<double, 3> hand_m;  // true mean position of the robot's two hand frames (the bar)
  bool soles_only;               // the ground touches only the soles, the chair only a heel
  double chair_force_feet_N;     // the heels' force against the chair's front face
};

struct StateEntry {
  int state;
  double time_s;
};

// What "stood" means, one definition for the summary, the tables and the tests: over the run's
// final kStandingWindow_s, on every tick, the robot is in state 4 with no fault, its CoM height
// within kStandingComError_m of the reference, its pelvis tilted under kStandingTiltMax_rad,
// only its soles on the ground, and nothing on the chair but a heel against its front face
// under kHeelTouchMax_N (the seated robot's heels start at that face).
inline constexpr double kStandingWindow_s = 2.0;
inline constexpr double kStandingComError_m = 0.02;
inline constexpr double kStandingTiltMax_rad = 10.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kHeelTouchMax_N = 25.0;

struct RunSummary {
  std::vector<StateEntry> states;  // entry times, state 1 at 0
  // Each hand's measured world-x force averaged over the 50 ms before state 2 was entered (0
  // if it never was). Where the state machine compares single samples with its threshold, an
  // average far below it says the plant's force noise, not the partner's pull, ended state 1.
  std::array<double, 2> pull_before_lean_N{};
  double hand_pull_threshold_N = 0.0;         // the state machine's, for comparison
  double force_filter_time_constant_s = 0.0;  // and its forces' filter (0: single samples)
  // Over the final kStandingWindow_s, on every tick: in state 4, no fault, CoM height within
  // kStandingComError_m (at_lift_height); and also upright and on the soles alone (stood_up).
  bool at_lift_height = false;
  bool stood_up = false;
  double stood_from_s = -1.0;  // from this tick on, every tick met the standing bounds
  // Of the final window's ticks, how many broke each bound: not in state 4 or a fault, the CoM
  // height, the tilt, a contact other than the soles (and heels on the chair), the heels' force.
  std::array<int, 5> window_misses{};
  int window_ticks = 0;
  double time_to_stand_s = -1.0;  // entry of state 4 plus its CoM move
  double final_com_height_m = 0.0;
  double final_com_height_ref_m = 0.0;
  double max_base_tilt_rad = 0.0;
  double final_base_tilt_rad = 0.0;
  double final_base_pitch_rad = 0.0;  // signed: < 0 leaning back, toward the chair
  // The robot's posture at the end, from its encoders: the base tilt alone can look upright
  // while the chest is bent back onto the torso's stop or the body twisted at torso and hips.
  double final_torso_pitch_rad = 0.0;       // < 0: the chest bent back over the pelvis
  double final_twist_rad = 0.0;             // the largest |yaw| of torso and hips
  std::uint32_t final_joints_at_stop = 0;   // bit j: joint j within 0.02 rad of a limit
  std::array<double, 4> rms_com_error_m{};  // per state, 3-D
  double peak_torque_Nm = 0.0;
  double torque_effort_Nm2s = 0.0;          // integral of |tau|^2
  double max_torque_over_limit_Nm = 0.0;    // commanded beyond the effort limit (should be 0)
  double alpha_negative_fraction_23 = 0.0;  // of ticks in states 2-3
  double V_decay_rate_23_1_s = 0.0;         // mean of -dV/dt / V over states 2-3
  double peak_hand_force_N = 0.0;
  // At the end only the feet touch the ground, and nothing but a foot the chair: a heel against
  // its front face, under 25 N, is standing, not sitting (the seated robot's heels start there).
  bool final_feet_only = false;
  int final_ground_contacts = 0;
  int final_ground_contacts_feet = 0;  // of those, on a sole
  int final_chair_contacts = 0;
  // Their force's magnitude (a leg against the chair's front face too).
  double final_chair_force_magnitude_N = 0.0;
  int final_chair_contacts_feet = 0;  // of the chair's, on a foot: the heels against its front
  double final_chair_force_feet_N = 0.0;
  double max_foot_slip_m_s = 0.0;  // from state 3 on
  double max_seat_slip_m_s = 0.0;  // thighs on the chair, states 1-2, after 0.5 s
  std::uint32_t faults = 0;        // latched at the end
  std::uint64_t qp_failures = 0;   // ticks on the feet whose QP failed (last torque held)
  double first_fault_s = -1.0;     // when the safe state was entered, -1 if never
  double wall_time_s = 0.0;
  // The controller's tick in each state, wall clock on this host (the plant's step not in it):
  // seated the law alone, on the feet (states 3 and 4) with the QP.
  std::array<double, 4> tick_mean_us{};
  std::array<double, 4> tick_max_us{};
  std::array<long, 4> tick_count{};
  // The QP over the ticks on the feet (TickStatus): its solve on the wall clock, its
  // iterations and the constraints active at its answer.
  double qp_solve_mean_us = 0.0, qp_solve_max_us = 0.0;
  double qp_iterations_mean = 0.0, qp_active_mean = 0.0;
  int qp_iterations_max = 0;
  long qp_ticks = 0;
  double real_time_factor = 0.0;
  sim::PlantCost plant_cost{};  // where the plant's time went
  std::vector<TickRecord> records;
};

RunSummary run_sit_to_stand(const RunOptions& options);

const char* to_string(firmware::ControlMode m);
bool parse_control_mode(const std::string& s, firmware::ControlMode& out);

}  // namespace pact::demo
