// The partner-aware control law and its two comparison modes (design note, section 4):
//   tau_R = -pinv(Delta) [Lambda + K_D chi~ + max(0, alpha) chi~par] + N_Delta tau_0
// with Delta = K_d A, Lambda = K_d (c - dchi_d) + K_p I, alpha = chi~par^T K_d b_H. Then
// dV = -chi~^T K_D chi~ + min(0, alpha)|chi~| when Delta has full row rank: the partner's push
// along the error is kept when it helps (alpha < 0) and cancelled when it hinders.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>

namespace pact::firmware {

enum class ControlMode : std::uint8_t {
  kPartnerAware = 0,  // the law above
  kCancel = 1,        // feedback linearization: the partner's b_H cancelled like a disturbance
  kRobotOnly = 2,     // partner-agnostic: the caller builds A, c from R's own contacts only
};

template <int P>
struct LawGains {
  Eigen::Matrix<double, P, P> K_d = Eigen::Matrix<double, P, P>::Identity();  // V's weight
  Eigen::Matrix<double, P, P> K_p = Eigen::Matrix<double, P, P>::Identity();  // integral
  Eigen::Matrix<double, P, P> K_D = Eigen::Matrix<double, P, P>::Identity();  // damping
  double pinv_damping = 0.07;    // lambda of the damped pseudo-inverse; 0 = exact
  double min_error_norm = 1e-9;  // below it chi~par = 0 and alpha = 0
};

template <int P>
struct LawTerms {  // what the law reports of one tick
  double alpha = 0.0;
  double V = 0.0;
  double dV_predicted = 0.0;  // -chi~^T K_D chi~ + min(0, alpha)|chi~| (exact, unsaturated)
  double error_norm = 0.0;
  Eigen::Matrix<double, P, 1> bracket = Eigen::Matrix<double, P, 1>::Zero();  // Delta tau target
};

template <int P, int N>
class PartnerAwareLaw {
 public:
  using TaskMatrix = Eigen::Matrix<double, P, N>;
  using TaskVector = Eigen::Matrix<double, P, 1>;
  using JointVector = Eigen::Matrix<double, N, 1>;

  // tau = -pinv(Delta) (bracket + Delta tau_0) + tau_0, which is the law with N_Delta tau_0
  // written without forming the N x N projector.
  //
  // pinv is W^-1 Delta^T (Delta W^-1 Delta^T + lambda^2 I)^-1 with a diagonal W^-1 =
  // `weight_inv` (the controller's: each joint's own inertia M_jj seated, ones on the feet). Any
  // right inverse keeps Delta tau = -bracket, so the Lyapunov equality holds for every W; the
  // unweighted one (the design note's) minimizes |tau| and so drives the lightest links
  // (feet, hands) hardest, because a torque there accelerates them most. Weighting by M_jj
  // makes a joint's cost match its effect and leaves the task to the hips and torso.
  void compute(ControlMode mode, const LawGains<P>& g, const TaskMatrix& A, const TaskVector& b_H,
               const TaskVector& c, const TaskVector& chi_err, const TaskVector& dchi_d,
               const TaskVector& integral, const JointVector& tau_0, JointVector& tau,
               LawTerms<P>& terms) noexcept {
    compute(mode, g, A, b_H, c, chi_err, dchi_d, integral, tau_0, JointVector::Ones(), tau, terms);
  }
  void compute(ControlMode mode, const LawGains<P>& g, const TaskMatrix& A, const TaskVector& b_H,
               const TaskVector& c, const TaskVector& chi_err, const TaskVector& dchi_d,
               const TaskVector& integral, const JointVector& tau_0, const JointVector& weight_inv,
               JointVector& tau, LawTerms<P>& terms) noexcept {
    Delta_.noalias() = g.K_d.lazyProduct(A);
    TaskVector Lambda = g.K_p * integral;
    Lambda.noalias() += g.K_d * (c - dchi_d);
    terms.error_norm = chi_err.norm();
    TaskVector direction = TaskVector::Zero();
    terms.alpha = 0.0;
    if (terms.error_norm > g.min_error_norm) {
      direction = chi_err / terms.error_norm;
      terms.alpha = direction.dot(g.K_d * b_H);
    }
    TaskVector bracket = Lambda + g.K_D * chi_err;
    switch (mode) {
      case ControlMode::kPartnerAware:
        bracket += std::max(0.0, terms.alpha) * direction;
        break;
      case ControlMode::kCancel:
        bracket.noalias() += g.K_d * b_H;
        break;
      case ControlMode::kRobotOnly:
        break;  // b_H is not modelled
    }
    terms.bracket = bracket;
    terms.V = 0.5 * chi_err.dot(g.K_d * chi_err) + 0.5 * integral.dot(g.K_p * integral);
    terms.dV_predicted =
        -chi_err.dot(g.K_D * chi_err) + std::min(0.0, terms.alpha) * terms.error_norm;
    if (mode != ControlMode::kPartnerAware) terms.dV_predicted = -chi_err.dot(g.K_D * chi_err);

    // Damped weighted pseudo-inverse W^-1 Delta^T (Delta W^-1 Delta^T + lambda^2 I)^-1.
    WDt_.noalias() = (Delta_ * weight_inv.asDiagonal()).transpose();
    Eigen::Matrix<double, P, P> DDt;
    DDt.noalias() = Delta_.lazyProduct(WDt_);
    DDt.diagonal().array() += g.pinv_damping * g.pinv_damping;
    ldlt_.compute(DDt);
    TaskVector y = bracket;
    y.noalias() += Delta_ * tau_0;
    y = ldlt_.solve(y);
    tau = tau_0;
    tau.noalias() -= WDt_ * y;
  }

  const TaskMatrix& Delta() const noexcept { return Delta_; }

  // V's rate under a momentum rate dchi, whatever torque gave it: with d(integral)/dt = chi~,
  // dV = chi~^T (K_d (dchi - dchi_d) + K_p integral). For the torque the robot sent (saturated,
  // or the QP's on the feet) this is what the Lyapunov argument gets, not the law's ideal.
  static double V_rate(const LawGains<P>& g, const TaskVector& chi_err, const TaskVector& dchi,
                       const TaskVector& dchi_d, const TaskVector& integral) noexcept {
    return chi_err.dot(g.K_d * (dchi - dchi_d) + g.K_p * integral);
  }

 private:
  TaskMatrix Delta_;
  Eigen::Matrix<double, N, P> WDt_;  // W^-1 Delta^T
  Eigen::LDLT<Eigen::Matrix<double, P, P>> ldlt_;
};

}  // namespace pact::firmware
