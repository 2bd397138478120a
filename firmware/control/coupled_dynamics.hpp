// The composite system of partner H and robot R coupled through their contacts (design note,
// sections 1-4): per tick the constraint Jacobian Q = [Q_H, Q_R], dQ V, Gamma = Q M^-1 Q^T,
// and from them the contact and interaction wrenches f* = G1 tau_H + G2 tau_R + G3 and the
// terms of a robot task dchi = A tau_R + b_H + c.
//
// M is block diagonal, so everything goes through each agent's own sparse factorization of M_a
// (the generated solves), never through a composite 58 x 58 matrix. G1 and G2 are applied in
// factored form in the tick (Gamma^-1 on a handful of vectors); explicit_gains() forms them for
// tests and tools.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "control/constraint_factor.hpp"
#include "control/contact_set.hpp"
#include "control/mass_matrix_inverse.hpp"

namespace pact::firmware {

// What the compliant contacts need of a tick: the wrench each contact's sensor measured on the
// robot [force; moment about the contact point], world axes, indexed as the contacts given to
// update(), how old each measurement is, and the tick's length.
struct ContactReadings {
  double period_s = 0.001;
  std::array<Eigen::Matrix<double, 6, 1>, kMaxContacts> wrench_on_robot{};
  std::array<double, kMaxContacts> age_s{};
  std::array<bool, kMaxContacts> valid{};
};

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
  template <int C>
  using RowsBy = Eigen::Matrix<double, Eigen::Dynamic, C, 0, kMaxRows, C>;
  using JointsH = Eigen::Matrix<double, kNH, 1>;
  using JointsR = Eigen::Matrix<double, kNR, 1>;
  using DofsR = Eigen::Matrix<double, kNvR, 1>;

  // Gamma loses rank with redundant contacts or singular postures; for this robot seated on
  // both thighs it always does (two 6-D contacts on thighs hung from spherical hips leave the
  // hip-to-hip internal force undetermined). ConstraintFactor drops pivots below
  // kRankTolerance times the largest diagonal entry (their component of f* set to zero): a
  // truncated pseudo-solve, exact on the determined part, finite on the rest, and with the
  // same Q^T f* as any other solution. Tikhonov regularization (Gamma + lambda I) was tried and
  // rejected: a lambda small enough not to bias the determined part (1e-8 of the largest
  // diagonal entry) blows the undetermined part up to r/lambda when the state is not exactly on
  // the constraint manifold. The count of dropped pivots goes into the tick status.
  static constexpr double kRankTolerance = 1e-10;
  // The give of an axis a compliance leaves free (add_compliance): E at most 1e4.
  static constexpr double kMinGive = 1e-4;  // kg, kg m^2
  // A rigid axis of a measured contact: the give of a damper of 1e6 N s/m over 1 ms. Where
  // the contacts are redundant (two thighs on a seat, welded in the rigid model, squeeze each
  // other along the hips without any motion) Gamma is singular and the rigid model leaves the
  // squeeze undetermined; this give sets it to what the sensors read. Where Gamma is not
  // singular it changes the force by E / (Gamma + E), under 3 % for the robot's heaviest
  // direction (Gamma about 0.03 per kg).
  static constexpr double kRigidGive = 1e3;  // kg, kg m^2

  // After both agents' kinematics and dynamics (frames, Jacobians, dJ*nu, M factorized, h). A known
  // generalized force on R or on H (a measured wrench not modelled as a contact) may be given.
  // Contacts with a valid sensor reading start from it (add_compliance): their compliant axes
  // give over the tick, E = (K h^2 + C h)^-1 on Gamma's diagonal, and their rigid axes get the
  // slight give kRigidGive, which fixes what the rigid rows leave undetermined to the reading.
  // Without readings every contact is rigid, as in the design note.
  void update(const ContactSet& contacts, const typename ModelH::Data& dH,
              const typename ModelR::Data& dR, const DofsR* robot_known_force = nullptr,
              const ContactReadings* readings = nullptr,
              const Eigen::Matrix<double, kNvH, 1>* partner_known_force = nullptr) noexcept {
    dH_ = &dH;
    dR_ = &dR;
    contacts_ = contacts;
    const int rows = contacts.rows();
    // Every row is written below (the rows of a contact that does not touch an agent are zero
    // in its block), so nothing is cleared first.
    QH_.resize(rows, kNvH);
    QR_.resize(rows, kNvR);
    dQV_.resize(rows);
    for (int i = 0; i < contacts.count(); ++i) {
      if (!contacts[i].involves_partner()) QH_.template middleRows<6>(6 * i).setZero();
      if (!contacts[i].involves_robot()) QR_.template middleRows<6>(6 * i).setZero();
      fill_rows(contacts[i], 6 * i, dH, dR);
      const Contact& c = contacts[i];
      maskH_[i] = support<ModelH>(c.partner_frame);
      maskR_[i] = support<ModelR>(c.robot_frame) | support<ModelR>(c.loop_frame);
    }

    // Gamma_a = Q_a M_a^-1 Q_a^T = Z_a^T D_a^-1 Z_a with Z_a = L_a^-T Q_a^T (M_a = L^T D L).
    // Z keeps the sparsity of the Jacobians (a frame's chain and the base), so each 6 x 6 block
    // of Gamma sums only over the DoFs two contacts share.
    half_solve<ModelH>(dH, QH_, ZH_, [](const Contact& c) { return c.involves_partner(); });
    half_solve<ModelR>(dR, QR_, ZR_, [](const Contact& c) { return c.involves_robot(); });
    // Made in the factor's storage, its lower triangle only: every block (i, j), i >= j, is
    // written (ConstraintFactor::begin).
    factor_.begin(rows);
    for (int i = 0; i < contacts.count(); ++i) {
      for (int j = 0; j <= i; ++j) {
        Block6 block = Block6::Zero();  // the factor's storage order
        add_block(ZH_, dH.mass_factor_inv_diagonal, maskH_[i] & maskH_[j], i, j, block);
        add_block(ZR_, dR.mass_factor_inv_diagonal, maskR_[i] & maskR_[j], i, j, block);
        factor_.lower_block(i, j) = block;
      }
    }
    anchor_ = RowsVector::Zero(rows);
    if (readings != nullptr) add_compliance(*readings, dH, dR);
    factorize();

    // M_a^-1 h_a (R's h less any known force), then G3 = Gamma^-1 (Q M^-1 h - dQ V).
    uH_ = dH.bias_forces;
    if (partner_known_force != nullptr) uH_ -= *partner_known_force;
    ModelH::solve_mass_matrix(dH, uH_.data());
    uR_ = dR.bias_forces;
    if (robot_known_force != nullptr) uR_ -= *robot_known_force;
    ModelR::solve_mass_matrix(dR, uR_.data());
    G3_ = -dQV_;
    add_Q_times(
        QH_, uH_, [](const Contact& c) { return c.involves_partner(); }, G3_);
    add_Q_times(
        QR_, uR_, [](const Contact& c) { return c.involves_robot(); }, G3_);
    // The compliant environment contacts' reading is the robot's own; a mutual contact's is
    // the partner's, so it goes with the partner's push (partner_push), into b_H.
    for (int i = 0; i < contacts.count(); ++i) {
      if (contacts[i].kind == ContactKind::kRobotEnvironment)
        G3_.template segment<6>(6 * i) += anchor_.template segment<6>(6 * i);
    }
    solve_gamma(G3_);
  }

  // f* = G1 tau_H + G2 tau_R + G3: one wrench per contact, [force; torque about the contact
  // point], world axes; for mutual contacts the wrench R applies on H.
  void contact_wrenches(const JointsH& tau_H, const JointsR& tau_R, RowsVector& f) const noexcept {
    wrenches_from_push(scaled_forward(partner_push(tau_H)), tau_R, f);
  }

  // The partner's joint torques are an input of the tick: their push on the constraints,
  // Q_H M_H^-1 B_H tau_H, is formed once here, with the first half of its solve through Gamma
  // (scaled_forward), and used by both overloads below and by robot_torque_maps.
  void set_partner_torques(const JointsH& tau_H) noexcept {
    scaled_forward_push_ = scaled_forward(partner_push(tau_H));
  }
  void contact_wrenches(const JointsR& tau_R, RowsVector& f) const noexcept {
    wrenches_from_push(scaled_forward_push_, tau_R, f);
  }
  void robot_momentum_task(Eigen::Matrix<double, 6, kNR>& A, Eigen::Matrix<double, 6, 1>& b_H,
                           Eigen::Matrix<double, 6, 1>& c) const noexcept {
    momentum_task_with_push(scaled_forward_push_, A, b_H, c);
  }

  // Everything R's torques do, as affine maps at the partner torques of set_partner_torques:
  // the contact wrenches f* = G2 tau_R + f_free (G2 from the rows of R's first environment
  // contact on, what the QP limits, and zero above them), R's joint accelerations
  // dds = H tau_R + a0 and its base's acceleration dnu_base = H_base tau_R + a0_base (mixed
  // representation: linear, then angular; from M_R dnu = B_R tau_R + Q_R^T f* - h_R). For the
  // QP on the feet.
  //
  // With C = Q_R M_R^-1 (rows x DoFs), G2 = -Gamma^-1 C B_R, and the accelerations' map
  // M_R^-1 (B_R + Q_R^T G2) = M_R^-1 B_R - C^T Gamma^-1 C B_R, because M_R is symmetric:
  // M_R^-1 once, on all its columns (MassMatrixInverse, by its base and joint blocks), and no
  // solve through the contacts' columns. With Gamma = L D L^T and W = L^-1 C,
  // C^T Gamma^-1 C = W^T D^+ W: one forward substitution on C's rows, and G2 = -L^-T D^+ W B_R
  // one backward, from the environment contacts' rows on (the scene's are last).
  void robot_torque_maps(RowsBy<kNR>& G2, RowsVector& f_free, Eigen::Matrix<double, kNR, kNR>& H,
                         JointsR& a0, Eigen::Matrix<double, 6, kNR>& H_base,
                         Eigen::Matrix<double, 6, 1>& a0_base) noexcept {
    Eigen::Matrix<double, kNvR, kNvR> Minv;
    MassMatrixInverse<ModelR>::compute(*dR_, Minv);
    // C = Q_R M_R^-1, row by row: a contact's rows of Q_R are nonzero only on the base and its
    // frame's chain (Q_R's columns in maskR_), and those of contacts without R are zero,
    // in Q_R and in C. M^-1 is symmetric: its row j is its column j, contiguous.
    RowMajorRowsBy<kNvR> C(rows(), kNvR);
    for (int i = 0; i < contacts_.count(); ++i) {
      C.template middleRows<6>(6 * i).setZero();
      if (!contacts_[i].involves_robot()) continue;
      for (Mask m = maskR_[i]; m != 0; m &= m - 1) {
        const int j = lowest_bit(m);
        for (int r = 0; r < 6; ++r) {
          const double q = QR_(6 * i + r, j);
          if (q != 0.0) C.row(6 * i + r).noalias() += q * Minv.col(j).transpose();
        }
      }
    }
    // f_free = -Gamma^-1 push + G3; the push's part alone moves R by C^T (-Gamma^-1 push).
    RowsVector pushed = -scaled_forward_push_;  // its first half, D^+ L^-1, is made
    factor_.transpose_solve_in_place(pushed);
    f_free = pushed + G3_;
    DofsR y = -uR_;
    y.noalias() += C.transpose() * f_free;
    pushed_dnu_.noalias() = C.transpose() * pushed;
    a0 = y.template tail<kNR>();
    a0_base = y.template head<6>();

    // The rows of the contacts before R's first one are zero in C, and so in W.
    const int zero_above = 6 * first_contact([](const Contact& c) { return c.involves_robot(); });
    factor_.forward_in_place(C, zero_above);  // now W
    RowMajorRowsBy<kNR> G(rows(), kNR);
    G = C.template rightCols<kNR>();
    // [H_base; H] = M^-1 B_R - W^T D^+ W B_R, a row of W at a time (fixed-size updates: at
    // these sizes a general product's packing costs more than its arithmetic). W B_R is G, W's
    // joint columns, so H's part is sum d g g^T: symmetric, made in its lower triangle.
    H = Minv.template bottomRightCorner<kNR, kNR>();
    H_base = Minv.template topRightCorner<6, kNR>();
    for (int r = zero_above; r < rows(); ++r) {
      const double d = factor_.pivot_inverse(r);
      if (d == 0.0) continue;
      const JointsR g = G.row(r).transpose();
      H.template selfadjointView<Eigen::Lower>().rankUpdate(g, -d);
      const Eigen::Matrix<double, 6, 1> w = d * C.row(r).template head<6>().transpose();
      H_base.noalias() -= w * g.transpose();
    }
    for (int c = 1; c < kNR; ++c) H.col(c).head(c) = H.row(c).head(c).transpose();
    const int first = 6 * first_contact([](const Contact& c) {
                        return c.kind == ContactKind::kRobotEnvironment;
                      });
    factor_.backward_in_place(G, first);
    G2 = -G;
    G2.topRows(first).setZero();
  }

  // The centroidal momentum task of robot_momentum_task (the same A, b_H, c) from the maps of
  // the last robot_torque_maps, whose M_R^-1 and Gamma^-1 it reuses: the momentum's rate is
  // J_cmm dnu + dJ_cmm nu with dnu = [H_base; H] tau_R + [a0_base; a0], and b_H is the part of
  // it that the partner's push makes, J_cmm C^T (-Gamma^-1 push).
  void momentum_task_from_maps(const Eigen::Matrix<double, kNR, kNR>& H, const JointsR& a0,
                               const Eigen::Matrix<double, 6, kNR>& H_base,
                               const Eigen::Matrix<double, 6, 1>& a0_base,
                               Eigen::Matrix<double, 6, kNR>& A, Eigen::Matrix<double, 6, 1>& b_H,
                               Eigen::Matrix<double, 6, 1>& c) const noexcept {
    const auto& J = dR_->centroidal_matrix;
    A.noalias() = J.template leftCols<6>() * H_base;
    A.noalias() += J.template rightCols<kNR>() * H;
    b_H.noalias() = J * pushed_dnu_;
    c = dR_->centroidal_bias - b_H;
    c.noalias() += J.template leftCols<6>() * a0_base;
    c.noalias() += J.template rightCols<kNR>() * a0;
  }

  // R's accelerations for tau_R at the partner torques of set_partner_torques: dnu =
  // M_R^-1 (B_R tau_R + Q_R^T f* - h_R) (mixed: base linear, base angular, joints), one
  // Gamma solve and two mass matrix solves.
  void robot_accelerations(const JointsR& tau_R, DofsR& dnu) const noexcept {
    RowsVector f;
    contact_wrenches(tau_R, f);
    accelerations_of<ModelR>(*dR_, QR_, uR_, tau_R, f, dnu);
  }

  // H's accelerations for tau_H and tau_R: dnu_H = M_H^-1 (B_H tau_H + Q_H^T f* - h_H) (mixed),
  // with f* at tau_H (not the torques of set_partner_torques).
  void partner_accelerations(const JointsH& tau_H, const JointsR& tau_R,
                             Eigen::Matrix<double, kNvH, 1>& dnu) const noexcept {
    RowsVector f;
    contact_wrenches(tau_H, tau_R, f);
    accelerations_of<ModelH>(*dH_, QH_, uH_, tau_H, f, dnu);
  }

  // G1 = -Gamma^-1 Q_H M_H^-1 B_H and G2 = -Gamma^-1 Q_R M_R^-1 B_R, explicitly: one mass
  // matrix solve per joint and 46 Gamma solves, so for tests and tools, not for the tick.
  void explicit_gains(RowsBy<kNH>& G1, RowsBy<kNR>& G2) const noexcept {
    G1.resize(rows(), kNH);
    G2.resize(rows(), kNR);
    for (int j = 0; j < kNH; ++j) {
      Eigen::Matrix<double, kNvH, 1> x = Eigen::Matrix<double, kNvH, 1>::Unit(6 + j);
      ModelH::solve_mass_matrix(*dH_, x.data());
      G1.col(j) = -(QH_ * x);
    }
    for (int j = 0; j < kNR; ++j) {
      DofsR x = DofsR::Unit(6 + j);
      ModelR::solve_mass_matrix(*dR_, x.data());
      G2.col(j) = -(QR_ * x);
    }
    solve_gamma(G1);
    solve_gamma(G2);
  }

  // For a robot task chi = J nu_R with bias dJ nu_R: dchi = A tau_R + b_H + c, with
  // A = J M_R^-1 (B_R + Q_R^T G2), b_H = J M_R^-1 Q_R^T G1 tau_H,
  // c = J M_R^-1 (Q_R^T G3 - h_R) + dJ nu_R (design note, section 4). With S = T Gamma^-1 and
  // T = J M_R^-1 Q_R^T: A = [M_R^-1 (J^T - Q_R^T S^T)]_joints^T, b_H = -S Q_H M_H^-1 B_H tau_H.
  template <int P>
  void robot_task(const Eigen::Matrix<double, P, kNvR>& J, const Eigen::Matrix<double, P, 1>& dJ_nu,
                  const JointsH& tau_H, Eigen::Matrix<double, P, kNR>& A,
                  Eigen::Matrix<double, P, 1>& b_H, Eigen::Matrix<double, P, 1>& c) const noexcept {
    Eigen::Matrix<double, kNvR, P> K = J.transpose();  // M_R^-1 J^T
    for (int k = 0; k < P; ++k) ModelR::solve_mass_matrix(*dR_, K.col(k).data());
    robot_task_given(J, K, dJ_nu, tau_H, A, b_H, c);
  }

  // The same with K = M_R^-1 J^T given.
  template <int P>
  void robot_task_given(const Eigen::Matrix<double, P, kNvR>& J,
                        const Eigen::Matrix<double, kNvR, P>& K,
                        const Eigen::Matrix<double, P, 1>& dJ_nu, const JointsH& tau_H,
                        Eigen::Matrix<double, P, kNR>& A, Eigen::Matrix<double, P, 1>& b_H,
                        Eigen::Matrix<double, P, 1>& c) const noexcept {
    TaskRows<P> St(rows(), P);
    St.noalias() = QR_.lazyProduct(K);  // T^T
    task_terms(J, K.template bottomRows<kNR>(), dJ_nu, scaled_forward(partner_push(tau_H)), St, A,
               b_H, c);
  }

  // The centroidal momentum task, J = J_cmm: M_R^-1 J_cmm^T = [X_G^T; 0] exactly (J_cmm is the
  // base rows of M moved to the CoM), so T^T = Q_R K needs only Q_R's six base columns and K's
  // joint rows are zero.
  void robot_momentum_task(const JointsH& tau_H, Eigen::Matrix<double, 6, kNR>& A,
                           Eigen::Matrix<double, 6, 1>& b_H,
                           Eigen::Matrix<double, 6, 1>& c) const noexcept {
    momentum_task_with_push(scaled_forward(partner_push(tau_H)), A, b_H, c);
  }

  // The momentum task with the partner's push given as its scaled_forward.
  void momentum_task_with_push(const RowsVector& scaled_push, Eigen::Matrix<double, 6, kNR>& A,
                               Eigen::Matrix<double, 6, 1>& b_H,
                               Eigen::Matrix<double, 6, 1>& c) const noexcept {
    const Eigen::Matrix<double, kNvR, 6> K = inverse_mass_times_cmm_transpose(*dR_);
    TaskRows<6> St(rows(), 6);
    const Eigen::Matrix<double, 6, 6> K_base = K.template topRows<6>();
    for (int i = 0; i < contacts_.count(); ++i) {
      if (contacts_[i].involves_robot()) {
        St.template middleRows<6>(6 * i).noalias() = QR_.template block<6, 6>(6 * i, 0) * K_base;
      } else {
        St.template middleRows<6>(6 * i).setZero();
      }
    }
    task_terms<6>(dR_->centroidal_matrix, Eigen::Matrix<double, kNR, 6>::Zero(),
                  dR_->centroidal_bias, scaled_push, St, A, b_H, c);
  }

  // M_R^-1 J_cmm^T in closed form (see robot_momentum_task).
  static Eigen::Matrix<double, kNvR, 6> inverse_mass_times_cmm_transpose(
      const typename ModelR::Data& dR) noexcept {
    const Eigen::Vector3d g = dR.com_position_m - dR.body_position_m[0];
    Eigen::Matrix<double, kNvR, 6> K = Eigen::Matrix<double, kNvR, 6>::Zero();
    K.template block<3, 3>(0, 0).setIdentity();
    K.template block<3, 3>(3, 3).setIdentity();
    // X_G = [1, 0; -g^, 1], so X_G^T = [1, g^; 0, 1].
    K.template block<3, 3>(0, 3) << 0.0, -g.z(), g.y(), g.z(), 0.0, -g.x(), -g.y(), g.x(), 0.0;
    return K;
  }

  const RowsBy<kNvH>& QH() const noexcept { return QH_; }
  const RowsBy<kNvR>& QR() const noexcept { return QR_; }
  const RowsVector& dQV() const noexcept { return dQV_; }
  const RowsVector& G3() const noexcept { return G3_; }
  bool rank_deficient() const noexcept { return dropped_pivots_ > 0; }
  int dropped_pivots() const noexcept { return dropped_pivots_; }
  int rows() const noexcept { return contacts_.rows(); }
  // The contacts of the last update, in the order of the rows of every map above.
  const ContactSet& contacts() const noexcept { return contacts_; }

  // x <- Gamma^-1 x for a vector or a matrix of right-hand sides (the truncated pseudo-solve
  // when rank-deficient).
  template <typename Derived>
  void solve_gamma(Eigen::MatrixBase<Derived>& x) const noexcept {
    if (x.rows() > 0) factor_.solve_in_place(x);
  }

 private:
  // Row-major, so that the factor's half solves run across a row's P entries (one column
  // stays column-major, as Eigen requires of a vector).
  template <int P>
  using TaskRows = Eigen::Matrix<double, Eigen::Dynamic, P,
                                 P == 1 ? Eigen::ColMajor : Eigen::RowMajor, kMaxRows, P>;
  template <int P>
  using RowMajorRowsBy = Eigen::Matrix<double, Eigen::Dynamic, P, Eigen::RowMajor, kMaxRows, P>;

  // D^+ L^-1 v (Gamma = L D L^T), the half of Gamma^-1 v that a product u^T Gamma^-1 v needs
  // when L^-1 u is at hand.
  RowsVector scaled_forward(RowsVector v) const noexcept {
    factor_.scaled_forward_in_place(v);
    return v;
  }

  // f* = -Gamma^-1 (push + Q_R M_R^-1 B_R tau_R) + G3, from the push's first half (its
  // scaled_forward): R's part is zero on the rows before R's first contact, so its forward
  // half starts there, and one backward half takes both.
  void wrenches_from_push(const RowsVector& scaled_push, const JointsR& tau_R,
                          RowsVector& f) const noexcept {
    const auto involves_robot = [](const Contact& c) { return c.involves_robot(); };
    f = RowsVector::Zero(rows());
    add_Q_times(QR_, inverse_mass_times_joint_torque<ModelR>(*dR_, tau_R), involves_robot, f);
    factor_.forward_in_place(f, 6 * first_contact(involves_robot));
    for (int i = 0; i < rows(); ++i) f(i) = f(i) * factor_.pivot_inverse(i) + scaled_push(i);
    factor_.transpose_solve_in_place(f);
    f = G3_ - f;
  }

  // Q_H M_H^-1 B_H tau_H: what the partner's torques do to the constraints; less, on the mutual
  // contacts that are compliant, the grip force the partner holds now (its E a of
  // add_compliance): both are the partner's part of the right-hand side.
  RowsVector partner_push(const JointsH& tau_H) const noexcept {
    RowsVector push = RowsVector::Zero(rows());
    for (int i = 0; i < contacts_.count(); ++i) {
      if (contacts_[i].kind == ContactKind::kMutual)
        push.template segment<6>(6 * i) = -anchor_.template segment<6>(6 * i);
    }
    add_Q_times(
        QH_, inverse_mass_times_joint_torque<ModelH>(*dH_, tau_H),
        [](const Contact& c) { return c.involves_partner(); }, push);
    return push;
  }

  // Given St = T^T = Q_R M_R^-1 J^T and the joint rows of M_R^-1 J^T (scaled_push the
  // scaled_forward of push = Q_H M_H^-1 B tau_H):
  // with S = T Gamma^-1,
  // A = [M_R^-1 (J^T - Q_R^T S^T)]_joints^T, b_H = -S Q_H M_H^-1 B_H tau_H,
  // c = dJ nu + T G3 - J M_R^-1 h_R.
  template <int P, typename KJoints>
  void task_terms(const Eigen::Matrix<double, P, kNvR>& J, const KJoints& K_joints,
                  const Eigen::Matrix<double, P, 1>& dJ_nu, const RowsVector& scaled_push,
                  TaskRows<P>& St, Eigen::Matrix<double, P, kNR>& A,
                  Eigen::Matrix<double, P, 1>& b_H, Eigen::Matrix<double, P, 1>& c) const noexcept {
    c = dJ_nu;
    c.noalias() += St.transpose() * G3_;
    c.noalias() -= J * uR_;
    // With Gamma = L D L^T and W = L^-1 St: b_H = -St^T Gamma^-1 push = -W^T D^+ L^-1 push,
    // and Y below reads S^T = L^-T D^+ W only on the rows of R's contacts. St is zero on the
    // rows before R's first contact, so W is too, and the backward half from that row on
    // needs no other: both halves skip the partner's contacts.
    const int from = 6 * first_contact([](const Contact& c) { return c.involves_robot(); });
    factor_.forward_in_place(St, from);  // now W
    b_H.noalias() = -St.transpose() * scaled_push;
    factor_.backward_in_place(St, from);  // now S^T, on those rows
    // Y = Q_R^T S^T, contact by contact, on the DoFs where the contact's rows of Q_R are not
    // zero (the base and its frame's chain: maskR_), then M^-1 Y.
    Eigen::Matrix<double, kNvR, P, P == 1 ? Eigen::ColMajor : Eigen::RowMajor> Y;
    Y.setZero();
    for (int i = 0; i < contacts_.count(); ++i) {
      if (!contacts_[i].involves_robot()) continue;
      const Eigen::Matrix<double, 6, P> S_i = St.template middleRows<6>(6 * i);
      for (Mask m = maskR_[i]; m != 0; m &= m - 1) {
        const int j = lowest_bit(m);
        Y.row(j).noalias() += QR_.col(j).template segment<6>(6 * i).transpose() * S_i;
      }
    }
    if constexpr (P == 6) {
      ModelR::solve_mass_matrix6(*dR_, Y.data());
    } else {
      for (int k = 0; k < P; ++k) {
        DofsR y = Y.col(k);
        ModelR::solve_mass_matrix(*dR_, y.data());
        Y.col(k) = y;
      }
    }
    A = (K_joints - Y.template bottomRows<kNR>()).transpose();
  }

  // The index of the first contact that `is` holds for (count() when none).
  template <typename Predicate>
  int first_contact(Predicate is) const noexcept {
    int i = 0;
    while (i < contacts_.count() && !is(contacts_[i])) ++i;
    return i;
  }

  // out += Q_a x over the contacts that touch agent a, one fixed-size 6-row block at a time.
  template <typename Q, typename X, typename Involves>
  void add_Q_times(const Q& Qa, const X& x, Involves involves, RowsVector& out) const noexcept {
    for (int i = 0; i < contacts_.count(); ++i) {
      if (involves(contacts_[i])) {
        out.template segment<6>(6 * i).noalias() += Qa.template middleRows<6>(6 * i) * x;
      }
    }
  }

  using Mask = std::uint64_t;  // one bit per DoF of an agent
  static_assert(kNvH <= 64 && kNvR <= 64, "support masks hold 64 DoFs");
  static int lowest_bit(Mask m) noexcept { return __builtin_ctzll(m); }

  // The DoFs a frame's Jacobian can move (the base's six and the joints from the frame's body
  // up to the base); none for no frame (-1). A contact's rows of Q_a are zero elsewhere, and
  // so are its columns of Z_a = L_a^-T Q_a^T: M_a's factor follows the tree (L_a(i, k) is zero
  // unless k is an ancestor of i), so L_a^-T carries a DoF's entry only to its ancestors.
  template <typename Model>
  static Mask support(int frame) noexcept {
    static constexpr std::array<Mask, Model::kNumFrames> kSupport = [] {
      std::array<Mask, Model::kNumFrames> m{};
      for (int f = 0; f < Model::kNumFrames; ++f) {
        m[f] = (Mask{1} << 6) - 1;
        // Body b > 0 turns by joint b - 1, DoF 6 + b - 1 (the generated tables' convention).
        for (int b = Model::kFrames[f].body; b > 0; b = Model::kBodies[b].parent)
          m[f] |= Mask{1} << (5 + b);
      }
      return m;
    }();
    return frame < 0 ? Mask{0} : kSupport[frame];
  }

  template <typename Model, typename Q, typename Z, typename Involves>
  void half_solve(const typename Model::Data& d, const Q& Qa, Z& Za, Involves involves) noexcept {
    // Contacts not touching the agent keep stale columns, never read (their mask is empty).
    for (int i = 0; i < contacts_.count(); ++i) {
      if (!involves(contacts_[i])) continue;
      // The contact's six columns of Q_a^T, row-major, solved together.
      auto& block = Za[i];
      block = Qa.template middleRows<6>(6 * i).transpose();
      Model::solve_lower_transpose6(d, block.data());
    }
  }

  // block += Z_i^T D^-1 Z_j over the DoFs in `common`.
  using Block6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
  template <typename Z, typename Dinv>
  static void add_block(const Z& Za, const Dinv& dinv, Mask common, int i, int j,
                        Block6& block) noexcept {
    for (; common != 0; common &= common - 1) {
      const int r = lowest_bit(common);
      const Eigen::Matrix<double, 6, 1> zi = Za[i].row(r).transpose();
      const Eigen::Matrix<double, 1, 6> zj = dinv(r) * Za[j].row(r);
      block.noalias() += zi * zj;
    }
  }

  // One agent's dnu = M^-1 (B tau + Q^T f) - u, u = M^-1 (h - any known force).
  template <typename Model, typename Q, typename U, typename Tau, typename Dnu>
  static void accelerations_of(const typename Model::Data& d, const Q& rows, const U& u,
                               const Tau& tau, const RowsVector& f, Dnu& dnu) noexcept {
    dnu.noalias() = rows.transpose() * f;
    dnu.template tail<Model::kNumJoints>() += tau;
    Model::solve_mass_matrix(d, dnu.data());
    dnu -= u;
  }

  // M^-1 B tau for joint torques tau.
  template <typename Model, typename Tau>
  static Eigen::Matrix<double, Model::kNumDofs, 1> inverse_mass_times_joint_torque(
      const typename Model::Data& d, const Tau& tau) noexcept {
    Eigen::Matrix<double, Model::kNumDofs, 1> x;
    x.template head<6>().setZero();
    x.template tail<Model::kNumJoints>() = tau;
    Model::solve_mass_matrix(d, x.data());
    return x;
  }

  // Rows of one contact: environment [J_c], mutual [J_H,point, -J_R,c], loop [J_R,a - J_R,b,point];
  // and dQ V likewise.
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
      case ContactKind::kMutual:
        point_rows<ModelH>(dH, c.partner_frame, c.partner_offset_m, row, QH_);
        QR_.template middleRows<6>(row) = -dR.frame_jacobian[c.robot_frame];
        dQV_.template segment<6>(row) -= dR.frame_bias[c.robot_frame];
        break;
      case ContactKind::kRobotLoop:
        // [J_a - J_b,point]: f acts on frame a, -f on b's point at a's origin.
        point_rows<ModelR>(dR, c.loop_frame, c.loop_offset_m, row, QR_);
        QR_.template middleRows<6>(row) *= -1.0;
        dQV_.template segment<6>(row) *= -1.0;
        QR_.template middleRows<6>(row) += dR.frame_jacobian[c.robot_frame];
        dQV_.template segment<6>(row) += dR.frame_bias[c.robot_frame];
        break;
    }
  }

  // The rows of a point fixed in `frame` at `offset` (frame coordinates) into Qa's six rows from
  // `row`, and its bias into dQV_'s: v_p = v_f + w x r, a_p = a_f + dw x r + w x (w x r).
  template <typename Model, typename Q>
  void point_rows(const typename Model::Data& d, int frame, const Eigen::Vector3d& offset, int row,
                  Q& Qa) noexcept {
    const auto& J = d.frame_jacobian[frame];
    const Eigen::Vector3d r = d.frame_rotation[frame] * offset;
    Eigen::Matrix3d r_hat;
    r_hat << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
    Qa.template middleRows<3>(row) = J.template topRows<3>();
    Qa.template middleRows<3>(row).noalias() -= r_hat * J.template bottomRows<3>();
    Qa.template middleRows<3>(row + 3) = J.template bottomRows<3>();
    const Eigen::Vector3d w = J.template bottomRows<3>() * d.nu;
    const auto& bias = d.frame_bias[frame];
    dQV_.template segment<3>(row) =
        bias.template head<3>() + bias.template tail<3>().cross(r) + w.cross(w.cross(r));
    dQV_.template segment<3>(row + 3) = bias.template tail<3>();
  }

  // A compliant contact over the tick h, in its frame's axes: a spring K and a damper C on the
  // constraint's violation e, f = -K e - C de. Stepped implicitly (e+ = e + h de+, de+ = de +
  // h dde), f+ = f0 - K h de - (K h^2 + C h) dde with f0 the force now and dde = Gamma f+ +
  // (the rest of the constraint's acceleration). So (Gamma + E) f+ = (the rigid right-hand
  // side) + E a with E = (K h^2 + C h)^-1 on the compliant axes, a = f0 - K h de: ODE's soft
  // constraint (CFM E), with the reading as f0. A reading aged t_a is brought to now along the
  // spring, f0 = f_read - K t_a de. Rigid axes keep E = 0 and the rigid row. An axis the
  // compliance leaves free (no K, no C) gets the give kMinGive: its force stays at the reading.

  void add_compliance(const ContactReadings& r, const typename ModelH::Data& dH,
                      const typename ModelR::Data& dR) noexcept {
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    const double h = r.period_s;
    for (int i = 0; i < contacts_.count(); ++i) {
      const Contact& c = contacts_[i];
      if (!r.valid[i] || c.robot_frame < 0) continue;
      Vector6 de = QR_.template middleRows<6>(6 * i) * dR.nu;
      if (c.involves_partner()) de.noalias() += QH_.template middleRows<6>(6 * i) * dH.nu;
      // The model's wrench of a mutual contact is the one R applies on H.
      const Vector6 f_read =
          c.kind == ContactKind::kMutual ? Vector6(-r.wrench_on_robot[i]) : r.wrench_on_robot[i];
      const Eigen::Matrix3d& R = dR.frame_rotation[c.robot_frame];
      Matrix6 W = Matrix6::Zero();  // contact frame to world, force and moment
      W.template topLeftCorner<3, 3>() = R;
      W.template bottomRightCorner<3, 3>() = R;
      const Vector6 de_local = W.transpose() * de;
      const Vector6 f_local = W.transpose() * f_read;
      Matrix6 give = h * h * c.compliance.stiffness + h * c.compliance.damping;
      for (int k = 0; k < 6; ++k) {
        if (c.compliance.rigid_axis[k]) {
          give.row(k).setZero();
          give.col(k).setZero();
          give(k, k) = kRigidGive;
        } else {
          give(k, k) += kMinGive;
        }
      }
      const Vector6 a = f_local - (h + r.age_s[i]) * (c.compliance.stiffness * de_local);
      if (give.isDiagonal(0.0)) {
        // A grip's and a thigh's compliance is diagonal in its frame: then so is E, without
        // the 6 x 6 inverse, and W E one scaling of W's columns (the same numbers as the
        // dense product, to the bit).
        const Vector6 e = give.diagonal().cwiseInverse();
        const Matrix6 WE = W * e.asDiagonal();
        factor_.lower_block(i, i).noalias() += WE * W.transpose();
        anchor_.template segment<6>(6 * i).noalias() = W * e.cwiseProduct(a);
      } else {
        const Matrix6 E = give.inverse();  // fixed 6 x 6: no heap
        factor_.lower_block(i, i).noalias() += W * E * W.transpose();
        anchor_.template segment<6>(6 * i).noalias() = W * (E * a);
      }
    }
  }

  void factorize() noexcept {
    factor_.compute(kRankTolerance);
    dropped_pivots_ = factor_.dropped_pivots();
  }

  ContactSet contacts_;
  const typename ModelH::Data* dH_ = nullptr;
  const typename ModelR::Data* dR_ = nullptr;
  RowsBy<kNvH> QH_;
  RowsBy<kNvR> QR_;
  RowsVector dQV_;
  // L_a^-T Q_a^T, a contact's six columns at a time, row-major: add_block reads a DoF's six.
  template <int kNv>
  using ContactColumns = std::array<Eigen::Matrix<double, kNv, 6, Eigen::RowMajor>, kMaxContacts>;
  ContactColumns<kNvH> ZH_;
  ContactColumns<kNvR> ZR_;
  // Each contact's support (support()): the DoFs of H and of R where its rows of Q_a and its
  // columns of Z_a may be non-zero.
  std::array<Mask, kMaxContacts> maskH_{}, maskR_{};
  ConstraintFactor<kMaxRows> factor_;
  Eigen::Matrix<double, kNvH, 1> uH_;  // M_H^-1 h_H
  DofsR uR_;                           // M_R^-1 (h_R - known force)
  RowsVector G3_;
  // D^+ L^-1 (Gamma = L D L^T) of the partner_push of set_partner_torques.
  RowsVector scaled_forward_push_;
  DofsR pushed_dnu_ = DofsR::Zero();  // R's acceleration from that push (robot_torque_maps)
  RowsVector anchor_;  // E a of the compliant contacts (add_compliance), zero elsewhere
  int dropped_pivots_ = 0;
};

}  // namespace pact::firmware
