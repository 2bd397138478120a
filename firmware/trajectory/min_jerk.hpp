// Point-to-point minimum-jerk trajectory in N dimensions (Flash & Hogan 1985): the CoM reference
// of the sit-to-stand and the partner's joint references. Header-only, allocation-free.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace pact::firmware {

template <int N>
class MinJerk {
  // Fixed size only: Eigen::Dynamic (-1) would allocate on the heap.
  static_assert(N > 0, "MinJerk needs a fixed, positive dimension");

 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  struct Sample {
    Vector position;      // m or rad
    Vector velocity;      // per s
    Vector acceleration;  // per s^2
  };

  MinJerk() noexcept { hold(Vector::Zero()); }
  explicit MinJerk(const Vector& at) noexcept { hold(at); }

  // Starts a move from `from` to `to` beginning at start_s and lasting duration_s. Returns false
  // and holds `to` (an immediate step) when the duration is not positive and finite, or so short
  // that 1/T^2 overflows, or start_s is not finite. Returns false and keeps the current
  // trajectory when `from` or `to` is not finite: a NaN reference must never reach the
  // controller.
  bool start(const Vector& from, const Vector& to, double start_s, double duration_s) noexcept {
    if (!from.allFinite() || !to.allFinite()) return false;
    const double inv_duration_1_s = 1.0 / duration_s;
    if (!(duration_s > 0.0) || !std::isfinite(duration_s) || !std::isfinite(start_s) ||
        !std::isfinite(inv_duration_1_s * inv_duration_1_s)) {
      hold(to);
      return false;
    }
    from_ = from;
    to_ = to;
    delta_ = to - from;
    start_s_ = start_s;
    duration_s_ = duration_s;
    inv_duration_1_s_ = inv_duration_1_s;
    moving_ = true;
    return true;
  }

  // Stationary at `at` for all times.
  void hold(const Vector& at) noexcept {
    from_ = at;
    to_ = at;
    delta_.setZero();
    start_s_ = 0.0;
    duration_s_ = 0.0;
    inv_duration_1_s_ = 0.0;
    moving_ = false;
  }

  // Before the start (and for a NaN time): `from` at rest; from the end on: `to` at rest, exactly.
  Sample sample(double t_s) const noexcept {
    Sample s;
    s.velocity.setZero();
    s.acceleration.setZero();
    if (!moving_) {
      s.position = to_;
      return s;
    }
    const double tau = (t_s - start_s_) * inv_duration_1_s_;
    if (!(tau > 0.0)) {
      s.position = from_;
      return s;
    }
    if (tau >= 1.0) {
      s.position = to_;
      return s;
    }
    const double tau2 = tau * tau;
    const double tau3 = tau2 * tau;
    const double one_minus = 1.0 - tau;
    const double shape = tau3 * (10.0 + tau * (-15.0 + 6.0 * tau));
    const double dshape_dtau = 30.0 * tau2 * one_minus * one_minus;
    const double d2shape_dtau2 = 60.0 * tau * one_minus * (1.0 - 2.0 * tau);
    s.position = from_ + shape * delta_;
    // d/dt = (1/T) d/dtau: the paper authors' code forgot the 1/T and 1/T^2 factors.
    s.velocity = (dshape_dtau * inv_duration_1_s_) * delta_;
    s.acceleration = (d2shape_dtau2 * inv_duration_1_s_ * inv_duration_1_s_) * delta_;
    return s;
  }

  // True from the end time on (always for a hold); false for a NaN time during a move.
  bool finished(double t_s) const noexcept {
    return !moving_ || (t_s - start_s_) * inv_duration_1_s_ >= 1.0;
  }

  const Vector& target() const noexcept { return to_; }
  const Vector& origin() const noexcept { return from_; }
  double start_s() const noexcept { return start_s_; }
  double duration_s() const noexcept { return duration_s_; }  // 0 for a hold

 private:
  Vector from_;
  Vector to_;
  Vector delta_;  // to_ - from_
  double start_s_ = 0.0;
  double duration_s_ = 0.0;
  double inv_duration_1_s_ = 0.0;
  bool moving_ = false;
};

}  // namespace pact::firmware
