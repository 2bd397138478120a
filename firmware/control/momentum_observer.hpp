// The coupled model's error on the robot's momentum rate, observed: what the wrench sensors and
// gravity say the rate is, minus what the model predicted for the torques sent the tick before,
// low-passed. Added to the task's drift term c, it removes a steady model error from the law.
//
// Why: standing at the end of the nominal run, the model's mutual wrenches pull the robot's
// hands about 25 N forward where the hands' sensors measure about zero (the bar welds four hands,
// the model two pairs; the partner's measured torques include its sag), so the model predicts
// 30-45 N of forward momentum rate the plant never makes and the CoM stays 2.2 cm behind its
// reference for good (docs/simulation.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross
#include <algorithm>

namespace pact::firmware {

struct MomentumObserverConfig {
  bool enabled = true;
  double time_constant_s = 1.0;  // slower than the task (its CoM loop settles in about 0.3 s)
};

class MomentumObserver {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  explicit MomentumObserver(const MomentumObserverConfig& config = {}) noexcept : config_(config) {}

  // Forgets the estimate and the last prediction (after a reset, or while the observer is off).
  void reset() noexcept {
    bias_.setZero();
    have_prediction_ = false;
  }

  // The rate [linear (N); angular about the CoM (N m)] the model predicts for the torques
  // commanded this tick, without the bias added.
  void set_prediction(const Vector6& predicted_rate) noexcept {
    prediction_ = predicted_rate;
    have_prediction_ = true;
  }

  // The rate the sensors measure one tick later, against the last prediction.
  void update(const Vector6& measured_rate, double dt_s) noexcept {
    if (!config_.enabled || !have_prediction_) return;
    const double a = std::clamp(dt_s / std::max(config_.time_constant_s, 1e-6), 0.0, 1.0);
    bias_ += a * (measured_rate - prediction_ - bias_);
  }

  const Vector6& bias() const noexcept { return bias_; }
  const MomentumObserverConfig& config() const noexcept { return config_; }

 private:
  MomentumObserverConfig config_;
  Vector6 bias_ = Vector6::Zero();
  Vector6 prediction_ = Vector6::Zero();
  bool have_prediction_ = false;
};

// One measured contact wrench in world axes, its moment about the site's origin.
struct WorldWrench {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};

// The centroidal momentum rate [linear; angular about the CoM] the wrench sensors give: every
// contact wrench moved to the CoM, plus gravity (along -z of the world).
inline Eigen::Matrix<double, 6, 1> measured_momentum_rate(const WorldWrench* wrenches, int count,
                                                          const Eigen::Vector3d& com_m,
                                                          double mass_kg,
                                                          double gravity_m_s2) noexcept {
  Eigen::Matrix<double, 6, 1> rate = Eigen::Matrix<double, 6, 1>::Zero();
  rate(2) = -gravity_m_s2 * mass_kg;
  for (int i = 0; i < count; ++i) {
    const WorldWrench& w = wrenches[i];
    rate.head<3>() += w.force_N;
    rate.tail<3>() += w.moment_Nm + (w.position_m - com_m).cross(w.force_N);
  }
  return rate;
}

}  // namespace pact::firmware
