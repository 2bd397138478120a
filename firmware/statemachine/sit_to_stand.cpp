// Exit conditions of the sit-to-stand states (see the header).
#include "statemachine/sit_to_stand.hpp"

#include <cmath>
#include <limits>

namespace pact::firmware {

namespace {

// NaN already fails every comparison, but +inf passes `>` (an infinite force or time would meet
// its condition), so every value a condition reads is checked explicitly.
bool finite(double a) noexcept {
  return std::isfinite(a);
}
bool finite(double a, double b) noexcept {
  return std::isfinite(a) && std::isfinite(b);
}

SitToStandState next(SitToStandState s) noexcept {
  switch (s) {
    case SitToStandState::kBalancingSeated:
      return SitToStandState::kMoveComForward;
    case SitToStandState::kMoveComForward:
      return SitToStandState::kTransferToFeet;
    case SitToStandState::kTransferToFeet:
    case SitToStandState::kLift:
      return SitToStandState::kLift;
  }
  return SitToStandState::kLift;  // unreachable; keeps -Wreturn-type quiet
}

}  // namespace

Transition TransitionLog::at(std::size_t i) const noexcept {
  if (i >= count_) {
    return {SitToStandState::kBalancingSeated, SitToStandState::kBalancingSeated,
            std::numeric_limits<double>::quiet_NaN()};
  }
  return entries_[i];
}

void TransitionLog::push(const Transition& t) noexcept {
  if (count_ < kCapacity) entries_[count_++] = t;
}

SitToStand::SitToStand(const SitToStandConfig& config) noexcept : config_(config) {
  reset(0.0);
}

void SitToStand::reset(double time_s) noexcept {
  state_ = SitToStandState::kBalancingSeated;
  start_time_s_ = time_s;
  state_entry_time_s_ = time_s;
  log_.clear();
  filtered_ = {time_s, 0.0, 0.0, 0.0, 0.0};
  filter_state_.fill(0.0);
  filter_primed_.fill(false);
  filter_time_s_ = time_s;
}

void SitToStand::filter(const SitToStandInputs& in) noexcept {
  const double tau_s = config_.force_filter_time_constant_s;
  const double dt_s = finite(in.time_s, filter_time_s_) ? in.time_s - filter_time_s_ : 0.0;
  // Exact for an input held over the step, so any tick length is stable.
  const double a = tau_s > 0.0 ? (dt_s > 0.0 ? 1.0 - std::exp(-dt_s / tau_s) : 0.0) : 1.0;
  const double raw[4] = {in.left_hand_force_x_N, in.right_hand_force_x_N, in.left_foot_force_z_N,
                         in.right_foot_force_z_N};
  for (std::size_t k = 0; k < 4; ++k) {
    if (!finite(raw[k])) continue;  // left out: the average goes on from the finite samples
    // Unfiltered (a = 1) the sample itself, bit for bit, as before the filter existed.
    filter_state_[k] =
        filter_primed_[k] && a < 1.0 ? filter_state_[k] + a * (raw[k] - filter_state_[k]) : raw[k];
    filter_primed_[k] = true;
  }
  if (finite(in.time_s)) filter_time_s_ = in.time_s;
  // A non-finite sample reaches its condition as it came, and fails it.
  auto out = [&](std::size_t k) { return finite(raw[k]) ? filter_state_[k] : raw[k]; };
  filtered_ = {in.time_s, out(0), out(1), out(2), out(3)};
}

bool SitToStand::exit_condition_met(const SitToStandInputs& in) const noexcept {
  if (!finite(in.time_s)) return false;
  const double time_in_state_s = in.time_s - state_entry_time_s_;
  switch (state_) {
    case SitToStandState::kBalancingSeated: {
      // Both hands: one hand alone may be the partner still grasping, not yet pulling.
      const double run_time_s = in.time_s - start_time_s_;
      return finite(in.left_hand_force_x_N, in.right_hand_force_x_N) &&
             run_time_s > config_.seated_min_time_s &&
             in.left_hand_force_x_N > config_.hand_pull_threshold_N &&
             in.right_hand_force_x_N > config_.hand_pull_threshold_N;
    }
    case SitToStandState::kMoveComForward:
      // The sum: it measures how much weight has left the chair; its split between the feet
      // does not matter while the upper legs still carry the robot.
      return finite(in.left_foot_force_z_N, in.right_foot_force_z_N) &&
             time_in_state_s >= config_.move_forward_min_time_s &&
             in.left_foot_force_z_N + in.right_foot_force_z_N > config_.feet_loaded_threshold_N;
    case SitToStandState::kTransferToFeet:
      // Each foot: lifting with one foot unloaded would tip the robot sideways.
      return finite(in.left_foot_force_z_N, in.right_foot_force_z_N) &&
             time_in_state_s >= config_.transfer_min_time_s &&
             in.left_foot_force_z_N > config_.foot_loaded_threshold_N &&
             in.right_foot_force_z_N > config_.foot_loaded_threshold_N;
    case SitToStandState::kLift:
      break;  // final
  }
  return false;
}

bool SitToStand::step(const SitToStandInputs& raw) noexcept {
  filter(raw);
  const SitToStandInputs& in = filtered_;
  if (!exit_condition_met(in)) return false;
  const SitToStandState from = state_;
  state_ = next(from);
  state_entry_time_s_ = in.time_s;
  log_.push({from, state_, in.time_s});
  return true;
}

}  // namespace pact::firmware
