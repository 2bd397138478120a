// The composite system of partner H and robot R coupled through their contacts (design note,
// sections 1-4): per tick the constraint Jacobian Q = [Q_H, Q_R], dQ V, Gamma = Q M^-1 Q^T,
// and from them the contact and interaction wrenches f* = G1 tau_H + G2 tau_R + G3 and the
// terms of a robot task dchi = A tau_R + b_H + c.
//
// M is block diagonal, so everything goes through each agent's own sparse factorization of M_a
// (the generated solve), never through a composite 58 x 58 matrix. G1 and G2 are applied in
// factored form in the tick (Gamma^-1 on a handful of vectors); explicit_gains() forms them for
// tests and tools.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

#include "control/contact_set.hpp"

namespace pact::firmware {

template <typename ModelH, typename ModelR>
class CoupledDynamics {
 public:
  static constexpr int kNvH = ModelH::kNumDofs;
  static constexpr int kNvR = ModelR::kNumDofs;
  static constexpr int kNH = ModelH::kNumJoints;
  static constexpr int kNR = ModelR::kNumJoints;
  static constexpr int kMaxRows = kMaxConstraintRows;

  // Fixed capacity, run-time row count: Eigen keeps these on the stack or in the object.
  using RowsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
  using RowsMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>;
  template <int C>
  using RowsBy = Eigen::Matrix<double, Eigen::Dynamic, C, 0, kMaxRows, C>;
  template <int R>
  using ByRows = Eigen::Matrix<double, R, Eigen::Dynamic, 0, R, kMaxRows>;
  using JointsH = Eigen::Matrix<double, kNH, 1>;
  using JointsR = Eigen::Matrix<double, kNR, 1>;
  using DofsR = Eigen::Matrix<double, kNvR, 1>;

  // Gamma loses rank with redundant contacts or singular postures; for this robot seated on
  // both thighs it always does (two 6-D contacts on thighs hung from spherical hips leave the
  // hip-to-hip internal force undetermined). It is factorized by a pivoted L D L^T, and pivots
  // below kRankTolerance times the largest are dropped (their component of f* set to zero):
  // a truncated pseudo-solve, exact on the determined part, finite on the rest, and with the
  // same Q^T f* as any other solution. Tikhonov regularization (Gamma + lambda I) was tried and
  // rejected: a lambda small enough not to bias the determined part (1e-8 of the largest
  // diagonal entry) blows the undetermined part up to r/lambda when the state is not exactly on
  // the constraint manifold. The count of dropped pivots goes into the tick status.
  static constexpr double kRankTolerance = 1e-10;

  // After both agents' update_all (frames, Jacobians, dJ*nu, M factorized, h). A known
  // generalized force on R (e.g. a measured wrench not modelled as a contact) may be given.
  void update(const ContactSet& contacts, const typename ModelH::Data& dH,
              const typename ModelR::Data& dR, const DofsR* robot_known_force = nullptr) noexcept {
    dH_ = &dH;
    dR_ = &dR;
    contacts_ = contacts;
    const int rows = contacts.rows();
    QH_.setZero(rows, kNvH);
    QR_.setZero(rows, kNvR);
    dQV_.setZero(rows);
    for (int i = 0; i < contacts.count(); ++i) fill_rows(contacts[i], 6 * i, dH, dR);

    // X_a = M_a^-1 Q_a^T, one sparse solve per column of the contacts that involve agent a.
    XH_.setZero(kNvH, rows);
    XR_.setZero(kNvR, rows);
    for (int i = 0; i < contacts.count(); ++i) {
      for (int k = 6 * i; k < 6 * i + 6; ++k) {
        if (contacts[i].involves_partner()) {
          XH_.col(k) = QH_.row(k).transpose();
          ModelH::solve_mass_matrix(dH, XH_.col(k).data());
        }
        if (contacts[i].involves_robot()) {
          XR_.col(k) = QR_.row(k).transpose();
          ModelR::solve_mass_matrix(dR, XR_.col(k).data());
        }
      }
    }
    // Gamma = Q_H X_H + Q_R X_R, block by block where both contacts touch the agent.
    Gamma_.setZero(rows, rows);
    for (int i = 0; i < contacts.count(); ++i) {
      for (int j = i; j < contacts.count(); ++j) {
        Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
        if (contacts[i].involves_partner() && contacts[j].involves_partner()) {
          block.noalias() += QH_.template middleRows<6>(6 * i) * XH_.template middleCols<6>(6 * j);
        }
        if (contacts[i].involves_robot() && contacts[j].involves_robot()) {
          block.noalias() += QR_.template middleRows<6>(6 * i) * XR_.template middleCols<6>(6 * j);
        }
        Gamma_.template block<6, 6>(6 * i, 6 * j) = block;
        Gamma_.template block<6, 6>(6 * j, 6 * i) = block.transpose();
      }
    }
    factorize();

    // M_a^-1 h_a (R's h less any known force), then G3 = Gamma^-1 (Q M^-1 h - dQ V).
    uH_ = dH.bias_forces;
    ModelH::solve_mass_matrix(dH, uH_.data());
    uR_ = dR.bias_forces;
    if (robot_known_force != nullptr) uR_ -= *robot_known_force;
    ModelR::solve_mass_matrix(dR, uR_.data());
    G3_ = QH_ * uH_ + QR_ * uR_ - dQV_;
    solve_gamma(G3_);
  }

  // f* = G1 tau_H + G2 tau_R + G3: one wrench per contact, [force; torque about the contact
  // point], world axes; for mutual contacts the wrench R applies on H.
  void contact_wrenches(const JointsH& tau_H, const JointsR& tau_R, RowsVector& f) const noexcept {
    f = -(XH_.template bottomRows<kNH>().transpose() * tau_H +
          XR_.template bottomRows<kNR>().transpose() * tau_R);
    solve_gamma(f);
    f += G3_;
  }

  // G1 = -Gamma^-1 Q_H M_H^-1 B_H and G2 = -Gamma^-1 Q_R M_R^-1 B_R, explicitly (46 solves with
  // Gamma: not for the tick).
  void explicit_gains(RowsBy<kNH>& G1, RowsBy<kNR>& G2) const noexcept {
    G1 = -XH_.template bottomRows<kNH>().transpose();
    G2 = -XR_.template bottomRows<kNR>().transpose();
    for (int j = 0; j < kNH; ++j) solve_gamma_column(G1.col(j));
    for (int j = 0; j < kNR; ++j) solve_gamma_column(G2.col(j));
  }

  // For a robot task chi = J nu_R with bias dJ nu_R: dchi = A tau_R + b_H + c, with
  // A = J M_R^-1 (B_R + Q_R^T G2), b_H = J M_R^-1 Q_R^T G1 tau_H,
  // c = J M_R^-1 (Q_R^T G3 - h_R) + dJ nu_R (design note, section 4).
  template <int P>
  void robot_task(const Eigen::Matrix<double, P, kNvR>& J, const Eigen::Matrix<double, P, 1>& dJ_nu,
                  const JointsH& tau_H, Eigen::Matrix<double, P, kNR>& A,
                  Eigen::Matrix<double, P, 1>& b_H, Eigen::Matrix<double, P, 1>& c) const noexcept {
    Eigen::Matrix<double, kNvR, P> K = J.transpose();  // M_R^-1 J^T
    for (int k = 0; k < P; ++k) ModelR::solve_mass_matrix(*dR_, K.col(k).data());
    const int rows = contacts_.rows();
    Eigen::Matrix<double, Eigen::Dynamic, P, 0, kMaxRows, P> S(rows, P);  // Gamma^-1 Q_R K
    S.noalias() = QR_ * K;
    const ByRows<P> T = S.transpose();  // J M_R^-1 Q_R^T
    for (int k = 0; k < P; ++k) solve_gamma_column(S.col(k));
    A = K.template bottomRows<kNR>().transpose();
    A.noalias() -= S.transpose() * XR_.template bottomRows<kNR>().transpose();
    const RowsVector partner_push = XH_.template bottomRows<kNH>().transpose() * tau_H;
    b_H.noalias() = -S.transpose() * partner_push;
    c = dJ_nu;
    c.noalias() += T * G3_;
    c.noalias() -= J * uR_;
  }

  const RowsBy<kNvH>& QH() const noexcept { return QH_; }
  const RowsBy<kNvR>& QR() const noexcept { return QR_; }
  const RowsVector& dQV() const noexcept { return dQV_; }
  const RowsMatrix& Gamma() const noexcept { return Gamma_; }
  const RowsVector& G3() const noexcept { return G3_; }
  bool rank_deficient() const noexcept { return dropped_pivots_ > 0; }
  int dropped_pivots() const noexcept { return dropped_pivots_; }
  int rows() const noexcept { return contacts_.rows(); }

  // x <- Gamma^-1 x (the truncated pseudo-solve when rank-deficient).
  void solve_gamma(RowsVector& x) const noexcept {
    if (x.size() == 0) return;
    x = ldlt_.transpositionsP() * x;
    ldlt_.matrixL().solveInPlace(x);
    const auto D = ldlt_.vectorD();
    for (int i = 0; i < x.size(); ++i) x(i) = std::abs(D(i)) > pivot_floor_ ? x(i) / D(i) : 0.0;
    ldlt_.matrixU().solveInPlace(x);
    x = ldlt_.transpositionsP().transpose() * x;
  }

 private:
  template <typename Column>
  void solve_gamma_column(Column&& x) const noexcept {
    RowsVector v = x;
    solve_gamma(v);
    x = v;
  }

  // Rows of one contact: environment [J_c], mutual [J_H,point, -J_R,c]; and dQ V likewise.
  void fill_rows(const Contact& c, int row, const typename ModelH::Data& dH,
                 const typename ModelR::Data& dR) noexcept {
    switch (c.kind) {
      case ContactKind::kPartnerEnvironment:
        QH_.template middleRows<6>(row) = dH.frame_jacobian[c.partner_frame];
        dQV_.template segment<6>(row) = dH.frame_bias[c.partner_frame];
        break;
      case ContactKind::kRobotEnvironment:
        QR_.template middleRows<6>(row) = dR.frame_jacobian[c.robot_frame];
        dQV_.template segment<6>(row) = dR.frame_bias[c.robot_frame];
        break;
      case ContactKind::kMutual: {
        // H's point at R's frame origin: v_p = v_f + w x r, a_p = a_f + dw x r + w x (w x r).
        const auto& J = dH.frame_jacobian[c.partner_frame];
        const Eigen::Vector3d r = dH.frame_rotation[c.partner_frame] * c.partner_offset_m;
        Eigen::Matrix3d r_hat;
        r_hat << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
        QH_.template middleRows<3>(row) = J.template topRows<3>();
        QH_.template middleRows<3>(row).noalias() -= r_hat * J.template bottomRows<3>();
        QH_.template middleRows<3>(row + 3) = J.template bottomRows<3>();
        const Eigen::Vector3d w = J.template bottomRows<3>() * dH.nu;
        const auto& bias = dH.frame_bias[c.partner_frame];
        dQV_.template segment<3>(row) =
            bias.template head<3>() + bias.template tail<3>().cross(r) + w.cross(w.cross(r));
        dQV_.template segment<3>(row + 3) = bias.template tail<3>();
        QR_.template middleRows<6>(row) = -dR.frame_jacobian[c.robot_frame];
        dQV_.template segment<6>(row) -= dR.frame_bias[c.robot_frame];
        break;
      }
    }
  }

  void factorize() noexcept {
    dropped_pivots_ = 0;
    if (Gamma_.rows() == 0) return;
    ldlt_.compute(Gamma_);
    const auto D = ldlt_.vectorD();
    pivot_floor_ = kRankTolerance * D.cwiseAbs().maxCoeff();
    for (int i = 0; i < D.size(); ++i) dropped_pivots_ += std::abs(D(i)) > pivot_floor_ ? 0 : 1;
  }

  ContactSet contacts_;
  const typename ModelH::Data* dH_ = nullptr;
  const typename ModelR::Data* dR_ = nullptr;
  RowsBy<kNvH> QH_;
  RowsBy<kNvR> QR_;
  RowsVector dQV_;
  Eigen::Matrix<double, kNvH, Eigen::Dynamic, 0, kNvH, kMaxRows> XH_;  // M_H^-1 Q_H^T
  Eigen::Matrix<double, kNvR, Eigen::Dynamic, 0, kNvR, kMaxRows> XR_;  // M_R^-1 Q_R^T
  RowsMatrix Gamma_;
  Eigen::LDLT<RowsMatrix> ldlt_;
  double pivot_floor_ = 0.0;
  Eigen::Matrix<double, kNvH, 1> uH_;  // M_H^-1 h_H
  DofsR uR_;                           // M_R^-1 (h_R - known force)
  RowsVector G3_;
  int dropped_pivots_ = 0;
};

}  // namespace pact::firmware
