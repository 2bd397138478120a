// The sit-to-stand state machine of the reference experiment: the robot balances on the chair,
// moves its CoM forward once the partner pulls, transfers its weight to the feet, then lifts.
// It only decides the state; the controller reads the state's parameters (CoM delta, contacts,
// posture) and builds the references. Allocation-free, called once per 1 kHz tick.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

namespace pact::firmware {

enum class SitToStandState : std::uint8_t {
  kBalancingSeated = 1,
  kMoveComForward = 2,
  kTransferToFeet = 3,
  kLift = 4,  // final
};
inline constexpr std::size_t kNumSitToStandStates = 4;

// 0-based index of a state into per-state tables.
constexpr std::size_t state_index(SitToStandState s) noexcept {
  return static_cast<std::size_t>(s) - 1;
}

// Which of the robot's links carry its weight (the controller's contact constraints).
enum class RobotContacts : std::uint8_t { kUpperLegs, kFeet };

// Postural reference of one state (rad), the same for the left and right limbs. Mapping it onto
// the model's joints is the controller's job.
struct PostureReference {
  double hip_pitch;
  double hip_roll;
  double knee;
  double ankle_pitch;
  double shoulder_pitch;
  double shoulder_roll;
  double shoulder_yaw;
  double elbow;
  double torso_pitch;
};

// What the controller does while in one state.
struct StateParameters {
  // CoM reference offset (world frame) from the CoM measured on entry. On the feet the
  // controller takes only its z: the horizontal target is the soles' support centre.
  Eigen::Vector3d com_delta_m;
  double com_duration_s;  // min-jerk duration of that CoM move
  RobotContacts contacts;
  PostureReference posture_rad;
};

// Postures of the experiment's design note.
inline constexpr PostureReference kMoveComForwardPosture_rad = {
    1.5402, 0.1594, -1.7365, -0.2814, -1.6455, 0.4363, 0.5862, 0.2473, 0.4363};
inline constexpr PostureReference kTransferToFeetPosture_rad = {
    1.1097, 0.0122, -0.8365, -0.0714, -1.4615, 0.4363, 0.1545, 0.2018, 0.0611};
inline constexpr PostureReference kLiftPosture_rad = {0.2094, 0.1047, -0.1745, -0.0349, -0.38,
                                                      0.37,   0.3315, -0.0872, 0.0};

// Thresholds and minimum times of the transitions, and the per-state parameters. Defaults are the
// design note's (simulation) values; the hardware uses hand_pull_threshold_N = 7.5 and
// foot_loaded_threshold_N = 120.
struct SitToStandConfig {
  // 1 -> 2: run time > seated_min_time_s and each hand's world-x pull force > threshold.
  double seated_min_time_s = 3.0;
  double hand_pull_threshold_N = 10.0;
  // 2 -> 3: sum of the feet's world-z forces > threshold and time in state >= minimum.
  double feet_loaded_threshold_N = 150.0;
  double move_forward_min_time_s = 1.5;
  // 3 -> 4: each foot's world-z force > threshold and time in state >= minimum.
  double foot_loaded_threshold_N = 50.0;
  double transfer_min_time_s = 0.5;
  // The conditions read each force through a first-order low-pass of this time constant (0:
  // single samples), so that one noisy sample of a 6-axis sensor cannot end a state. A step of
  // F over a threshold T is seen after tau ln(F / (F - T)): 5 ms for 100 N over 10 N at 50 ms.
  double force_filter_time_constant_s = 0.05;

  // Indexed by state_index(). State 1 holds the CoM (zero delta; its 1 s duration is the
  // reference implementation's, the design note gives none) and uses state 2's posture.
  std::array<StateParameters, kNumSitToStandStates> states = {{
      {Eigen::Vector3d(0.0, 0.0, 0.0), 1.0, RobotContacts::kUpperLegs, kMoveComForwardPosture_rad},
      // 1.5 s, not the note's 0.5 s: the seat's friction (1/3) cannot give the 90 N a 0.5 s move
      // of 11.7 cm needs at its peak; the state lasts at least 1.5 s anyway.
      {Eigen::Vector3d(0.1167, 0.0, 0.0), 1.5, RobotContacts::kUpperLegs,
       kMoveComForwardPosture_rad},
      {Eigen::Vector3d(0.005, 0.0, 0.0), 0.5, RobotContacts::kFeet, kTransferToFeetPosture_rad},
      {Eigen::Vector3d(0.03, -0.01, 0.22), 2.0, RobotContacts::kFeet, kLiftPosture_rad},
  }};
};

// Sensor values of one tick. Forces are those the environment (partner, ground) applies on the
// robot, expressed in the world frame.
struct SitToStandInputs {
  double time_s;
  double left_hand_force_x_N;
  double right_hand_force_x_N;
  double left_foot_force_z_N;
  double right_foot_force_z_N;
};

struct Transition {
  SitToStandState from;
  SitToStandState to;
  double time_s;  // the input time of the step that made it
};

// Fixed-capacity record of the transitions since the last reset, for the logger. A run makes at
// most kNumSitToStandStates - 1 transitions, so it never fills up.
class TransitionLog {
 public:
  static constexpr std::size_t kCapacity = 8;
  static_assert(kCapacity >= kNumSitToStandStates - 1, "a run's transitions must fit");

  std::size_t count() const noexcept { return count_; }
  // i < count(); out of range gives a self-transition 1 -> 1 at NaN time (never a real entry).
  Transition at(std::size_t i) const noexcept;
  void clear() noexcept { count_ = 0; }
  void push(const Transition& t) noexcept;  // drops the entry when full

 private:
  std::array<Transition, kCapacity> entries_{};
  std::size_t count_ = 0;
};

// The machine. Transitions go 1 -> 2 -> 3 -> 4 only, at most one per step() call, so a state's
// parameters are seen for at least one tick even when several conditions hold at once.
// A condition that reads a non-finite input (NaN, inf; the time included) counts as not met, so
// a failed sensor holds the current state instead of advancing it; a non-finite force sample
// is also left out of its filter, which goes on from the last finite ones.
class SitToStand {
 public:
  // Starts in state 1 with the clock origin at 0 s; call reset() with the real start time.
  explicit SitToStand(const SitToStandConfig& config) noexcept;

  // Back to state 1, log cleared, run clock origin (and state entry time) = time_s.
  void reset(double time_s) noexcept;
  // Evaluates the current state's exit condition; true when this call made a transition.
  bool step(const SitToStandInputs& in) noexcept;

  SitToStandState state() const noexcept { return state_; }
  double state_entry_time_s() const noexcept { return state_entry_time_s_; }
  double start_time_s() const noexcept { return start_time_s_; }
  // Parameters of the current state, or of any state.
  const StateParameters& parameters() const noexcept { return parameters(state_); }
  const StateParameters& parameters(SitToStandState s) const noexcept {
    return config_.states[state_index(s)];
  }
  const SitToStandConfig& config() const noexcept { return config_; }
  const TransitionLog& log() const noexcept { return log_; }
  // The forces the last step() compared with the thresholds, at that step's time.
  const SitToStandInputs& filtered_inputs() const noexcept { return filtered_; }

 private:
  void filter(const SitToStandInputs& in) noexcept;
  bool exit_condition_met(const SitToStandInputs& in) const noexcept;

  SitToStandConfig config_;
  SitToStandInputs filtered_{};
  std::array<double, 4> filter_state_{};  // the low-passed forces (N), in the inputs' order
  std::array<bool, 4> filter_primed_{};   // per force: a finite sample has been seen since reset
  double filter_time_s_ = 0.0;            // the last finite input time (s)
  SitToStandState state_ = SitToStandState::kBalancingSeated;
  double start_time_s_ = 0.0;
  double state_entry_time_s_ = 0.0;
  TransitionLog log_;
};

}  // namespace pact::firmware
