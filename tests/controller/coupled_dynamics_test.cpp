// The coupled wrenches against a dense KKT solve of the composite system (test-only code), and
// the partner-aware law against its Lyapunov inequality, computed from the composite forward
// dynamics under the commanded torque.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <random>

#include "control/coupled_dynamics.hpp"
#include "control/end_stops.hpp"
#include "control/momentum_task.hpp"
#include "control/partner_aware_law.hpp"
#include "pact_icub_algorithms.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using Frame = pact::model::pact_icub::FrameId;
using pact::firmware::ContactSet;
using pact::firmware::ControlMode;
using Coupled = pact::firmware::CoupledDynamics<Model, Model>;
constexpr int kN = Model::kNumJoints;
constexpr int kNv = Model::kNumDofs;
using Joints = Eigen::Matrix<double, kN, 1>;
using Dofs = Eigen::Matrix<double, kNv, 1>;

int id(Frame frame) {
  return static_cast<int>(frame);
}

struct Agent {
  Model::Configuration q;
  Dofs nu;
  Model::Data d;
};

// The dense KKT system [[M, -Q^T], [Q, 0]] [dV; f] = [B tau - h; -dQ V], solved by a complete
// orthogonal decomposition: with redundant contacts f is not unique and this gives the
// minimum-norm one; dV and Q^T f are unique either way.
struct KktSolution {
  Eigen::VectorXd dV, f;
};

// With E and E a given: the soft system [[M, -Q^T], [Q, E]] [dV; f] = [B tau - h; -dQ V + E a].
KktSolution kkt(const Agent& H, const Agent& R, const Coupled& c, const Joints& tau_H,
                const Joints& tau_R, const Eigen::MatrixXd* E = nullptr,
                const Eigen::VectorXd* Ea = nullptr) {
  const int n = 2 * kNv, m = c.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.block(0, 0, kNv, kNv) = H.d.mass_matrix;
  K.block(kNv, kNv, kNv, kNv) = R.d.mass_matrix;
  Eigen::MatrixXd Q(m, n);
  Q << c.QH(), c.QR();
  K.block(0, n, n, m) = -Q.transpose();
  K.block(n, 0, m, n) = Q;
  Eigen::VectorXd rhs(n + m);
  rhs.head(kNv) = -H.d.bias_forces;
  rhs.segment(6, kN) += tau_H;
  rhs.segment(kNv, kNv) = -R.d.bias_forces;
  rhs.segment(kNv + 6, kN) += tau_R;
  rhs.tail(m) = -c.dQV();
  if (E != nullptr) {
    K.block(n, n, m, m) = *E;
    rhs.tail(m) += *Ea;
  }
  const Eigen::VectorXd x = K.completeOrthogonalDecomposition().solve(rhs);
  return {x.head(n), x.tail(m)};
}

class CoupledDynamicsTest : public ::testing::Test {
 protected:
  void randomize(Agent& a) {
    a.q.base_position_m = Eigen::Vector3d::Random();
    a.q.base_rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    for (int j = 0; j < kN; ++j) a.q.joint_positions_rad(j) = uniform_(rng_);
    for (int i = 0; i < kNv; ++i) a.nu(i) = uniform_(rng_);
    Model::update_all(a.q, a.nu, a.d);
  }
  // Velocities consistent with the contacts, Q V = 0, as on the real system. With redundant
  // contacts only such states have a dQ V in the range of Q (a solution of Q dV = -dQ V).
  void make_consistent(const ContactSet& contacts) {
    coupled_.update(contacts, H_.d, R_.d);
    Eigen::MatrixXd Q(coupled_.rows(), 2 * kNv);
    Q << coupled_.QH(), coupled_.QR();
    Eigen::VectorXd V(2 * kNv);
    V << H_.nu, R_.nu;
    V -= Q.completeOrthogonalDecomposition().solve(Q * V);
    H_.nu = V.head(kNv);
    R_.nu = V.tail(kNv);
    Model::update_all(H_.q, H_.nu, H_.d);
    Model::update_all(R_.q, R_.nu, R_.d);
  }
  Joints random_torque(double scale) {
    Joints t;
    for (int j = 0; j < kN; ++j) t(j) = scale * uniform_(rng_);
    return t;
  }
  // The experiment's three contact sets, one without the bar, and (4) on the feet with the
  // bar's loop between R's hands.
  ContactSet contact_set(int which) {
    ContactSet s;
    s.add_partner_environment(id(Frame::l_sole));
    s.add_partner_environment(id(Frame::r_sole));
    if (which == 0 || which == 2) {
      s.add_robot_environment(id(Frame::l_upper_leg_contact));
      s.add_robot_environment(id(Frame::r_upper_leg_contact));
    } else {
      s.add_robot_environment(id(Frame::l_sole));
      s.add_robot_environment(id(Frame::r_sole));
    }
    if (which == 4) {  // on the feet, the bar's loop too
      s.add_robot_loop(id(Frame::l_hand_contact), id(Frame::r_hand_contact),
                       R_.d.frame_rotation[id(Frame::r_hand_contact)],
                       R_.d.frame_position_m[id(Frame::r_hand_contact)],
                       R_.d.frame_position_m[id(Frame::l_hand_contact)]);
    }
    if (which != 2) {
      for (Frame hand : {Frame::l_hand_contact, Frame::r_hand_contact}) {
        s.add_mutual(
            id(hand),
            id(hand == Frame::l_hand_contact ? Frame::r_hand_contact : Frame::l_hand_contact),
            H_.d.frame_rotation[id(hand)], H_.d.frame_position_m[id(hand)],
            R_.d.frame_position_m[id(hand == Frame::l_hand_contact ? Frame::r_hand_contact
                                                                   : Frame::l_hand_contact)]);
      }
    }
    return s;
  }
  std::mt19937 rng_{42};
  std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
  Agent H_, R_;
  Coupled coupled_;
};

TEST_F(CoupledDynamicsTest, WrenchesEqualTheKktMultiplierAndKeepTheConstraints) {
  for (int n = 0; n < 60; ++n) {
    randomize(H_);
    randomize(R_);
    const ContactSet contacts = contact_set(n % 4);
    make_consistent(contacts);
    coupled_.update(contacts, H_.d, R_.d);
    // Seated on both thighs (sets 0 and 2) Gamma has rank 6 n - 1 for this robot, always.
    const bool seated = n % 4 == 0 || n % 4 == 2;
    EXPECT_EQ(coupled_.dropped_pivots(), seated ? 1 : 0) << "contact set " << n % 4;
    const Joints tau_H = random_torque(20.0), tau_R = random_torque(20.0);
    Coupled::RowsVector f;
    coupled_.contact_wrenches(tau_H, tau_R, f);
    const KktSolution ref = kkt(H_, R_, coupled_, tau_H, tau_R);
    if (!seated) {
      EXPECT_LT((f - ref.f).norm(), 1e-9 * ref.f.norm()) << "contact set " << n % 4;
    }
    // The generalized contact force Q^T f* is unique: it must agree in every case.
    Eigen::VectorXd Qtf(2 * kNv), Qtf_ref(2 * kNv);
    Qtf << coupled_.QH().transpose() * f, coupled_.QR().transpose() * f;
    Qtf_ref << coupled_.QH().transpose() * ref.f, coupled_.QR().transpose() * ref.f;
    EXPECT_LT((Qtf - Qtf_ref).norm(), 1e-9 * Qtf_ref.norm()) << "contact set " << n % 4;
    // The same f* with the partner's torques set once for the tick.
    coupled_.set_partner_torques(tau_H);
    Coupled::RowsVector f_set;
    coupled_.contact_wrenches(tau_R, f_set);
    EXPECT_LT((f_set - f).norm(), 1e-12 * f.norm());
    // The same f* from the explicit gains G1, G2, G3.
    Coupled::RowsBy<kN> G1;
    Coupled::RowsBy<kN> G2;
    coupled_.explicit_gains(G1, G2);
    const Eigen::VectorXd f_gains = G1 * tau_H + G2 * tau_R + coupled_.G3();
    EXPECT_LT((f_gains - f).norm(), 1e-9 * f.norm());
    // Q dV + dQ V = 0 for the accelerations that f* produces.
    Dofs dnu_H = -H_.d.bias_forces, dnu_R = -R_.d.bias_forces;
    dnu_H.tail<kN>() += tau_H;
    dnu_R.tail<kN>() += tau_R;
    dnu_H += coupled_.QH().transpose() * f;
    dnu_R += coupled_.QR().transpose() * f;
    Model::solve_mass_matrix(H_.d, dnu_H.data());
    Model::solve_mass_matrix(R_.d, dnu_R.data());
    const Eigen::VectorXd residual = coupled_.QH() * dnu_H + coupled_.QR() * dnu_R + coupled_.dQV();
    const double scale = coupled_.dQV().norm() + coupled_.QH().norm() * dnu_H.norm() +
                         coupled_.QR().norm() * dnu_R.norm();
    EXPECT_LT(residual.norm(), 1e-10 * scale);
    EXPECT_LT((dnu_H - ref.dV.head(kNv)).norm(), 1e-9 * ref.dV.norm());
    EXPECT_LT((dnu_R - ref.dV.tail(kNv)).norm(), 1e-9 * ref.dV.norm());
  }
}

// What the QP on the feet is built from: the contact wrenches and R's joint and base accelerations
// as affine functions of R's torques, against the dense KKT solve; and the momentum task formed
// from them, against the one formed on its own.
TEST_F(CoupledDynamicsTest, RobotTorqueMapsMatchTheKktSolve) {
  for (int n = 0; n < 21; ++n) {
    randomize(H_);
    randomize(R_);
    const int which[3] = {1, 3, 4};  // on the feet
    const ContactSet contacts = contact_set(which[n % 3]);
    make_consistent(contacts);
    coupled_.update(contacts, H_.d, R_.d);
    const Joints tau_H = random_torque(20.0), tau_R = random_torque(20.0);
    coupled_.set_partner_torques(tau_H);
    const KktSolution ref = kkt(H_, R_, coupled_, tau_H, tau_R);
    Coupled::RowsBy<kN> G2;
    Coupled::RowsVector f_free;
    Eigen::Matrix<double, kN, kN> Hmap;
    Joints a0;
    Eigen::Matrix<double, 6, kN> Hbase;
    Eigen::Matrix<double, 6, 1> a0_base;
    coupled_.robot_torque_maps(G2, f_free, Hmap, a0, Hbase, a0_base);
    // G2 from R's first environment contact's rows on (the QP's), and zero above; f_free on
    // every row.
    int first = 0;
    while (contacts[first].kind != pact::firmware::ContactKind::kRobotEnvironment) ++first;
    const int from = 6 * first, below = G2.rows() - from;
    const Eigen::VectorXd f = G2 * tau_R + f_free;
    EXPECT_LT((f - ref.f).tail(below).norm(), 1e-9 * (1.0 + ref.f.norm()));
    EXPECT_TRUE(G2.topRows(from).isZero(0.0));
    Coupled::RowsBy<kN> G1_ref, G2_ref;
    coupled_.explicit_gains(G1_ref, G2_ref);
    EXPECT_LT((f_free - (ref.f - G2_ref * tau_R)).norm(), 1e-9 * (1.0 + ref.f.norm()));
    const Joints dds = Hmap * tau_R + a0;
    const Joints dds_ref = ref.dV.segment<kN>(kNv + 6);
    EXPECT_LT((dds - dds_ref).norm(), 1e-9 * (1.0 + dds_ref.norm()));
    const Eigen::Matrix<double, 6, 1> dnu_base = Hbase * tau_R + a0_base;
    const Eigen::Matrix<double, 6, 1> dnu_base_ref = ref.dV.segment<6>(kNv);
    EXPECT_LT((dnu_base - dnu_base_ref).norm(), 1e-9 * (1.0 + dnu_base_ref.norm()));
    // The momentum task from these maps is the one robot_momentum_task forms on its own.
    Eigen::Matrix<double, 6, kN> A, A_ref;
    Eigen::Matrix<double, 6, 1> b_H, c, b_H_ref, c_ref;
    coupled_.momentum_task_from_maps(Hmap, a0, Hbase, a0_base, A, b_H, c);
    coupled_.robot_momentum_task(A_ref, b_H_ref, c_ref);
    EXPECT_LT((A - A_ref).norm(), 1e-9 * (1.0 + A_ref.norm()));
    EXPECT_LT((b_H - b_H_ref).norm(), 1e-9 * (1.0 + b_H_ref.norm()));
    EXPECT_GT(b_H_ref.norm(), 1e-3) << "the partner's torques push R: b_H is tested";
    EXPECT_LT((c - c_ref).norm(), 1e-9 * (1.0 + c_ref.norm()));
  }
}

// The bar's loop (ContactKind::kRobotLoop) against R's own kinematics, by finite differences
// along nu: its rows are the velocity of R's left hand less that of the right hand's point at
// it, and their angular velocities' difference; dQ V is that velocity's rate at constant nu; and
// its wrench acts as robot_sides says, +f on the left hand, -f on the right hand's point.
TEST_F(CoupledDynamicsTest, TheBarsLoopRowsAreTheHandsRelativeMotion) {
  const int left = id(Frame::l_hand_contact), right = id(Frame::r_hand_contact);
  for (int n = 0; n < 5; ++n) {
    randomize(H_);
    randomize(R_);
    ContactSet set;
    // The loop made a little off the current pose, as after the grips gave since the grasp.
    const Eigen::Vector3d made_at = R_.d.frame_position_m[left] + 0.01 * Eigen::Vector3d::Random();
    set.add_robot_loop(left, right, R_.d.frame_rotation[right], R_.d.frame_position_m[right],
                       made_at);
    const Eigen::Vector3d offset = set[0].loop_offset_m;
    coupled_.update(set, H_.d, R_.d);
    ASSERT_EQ(coupled_.rows(), 6);
    EXPECT_TRUE(coupled_.QH().isZero(0.0)) << "the loop does not touch the partner";

    // The configuration moved along nu for dt (base linear velocity and angular velocity in
    // world axes: the mixed convention), and what the loop's rows measure there.
    auto moved = [&](double dt) {
      Agent a = R_;
      a.q.base_position_m += dt * R_.nu.head<3>();
      const Eigen::Vector3d w = R_.nu.segment<3>(3);
      a.q.base_rotation =
          Eigen::AngleAxisd(dt * w.norm(), w.normalized()).toRotationMatrix() * R_.q.base_rotation;
      a.q.joint_positions_rad += dt * R_.nu.tail<kN>();
      Model::update_all(a.q, R_.nu, a.d);
      return a;
    };
    auto gap = [&](const Agent& a) {  // left hand's origin less the right hand's point
      return Eigen::Vector3d(a.d.frame_position_m[left] - a.d.frame_position_m[right] -
                             a.d.frame_rotation[right] * offset);
    };
    auto turn = [](const Eigen::Matrix3d& to, const Eigen::Matrix3d& from) {  // world axes
      const Eigen::AngleAxisd aa(to * from.transpose());
      return Eigen::Vector3d(aa.angle() * aa.axis());
    };
    const double dt = 1e-6;
    const Agent ahead = moved(dt), behind = moved(-dt);
    Eigen::Matrix<double, 6, 1> rate;
    rate.head<3>() = (gap(ahead) - gap(behind)) / (2.0 * dt);
    rate.tail<3>() = (turn(ahead.d.frame_rotation[left], behind.d.frame_rotation[left]) -
                      turn(ahead.d.frame_rotation[right], behind.d.frame_rotation[right])) /
                     (2.0 * dt);
    const Eigen::Matrix<double, 6, 1> Qnu = coupled_.QR() * R_.nu;
    EXPECT_LT((Qnu - rate).norm(), 1e-6 * (1.0 + rate.norm())) << "Q nu\n" << Qnu << "\n" << rate;

    // dQ V: the rate of Q nu at constant nu.
    Coupled ahead_c, behind_c;
    ahead_c.update(set, H_.d, ahead.d);
    behind_c.update(set, H_.d, behind.d);
    const Eigen::Matrix<double, 6, 1> dQV_fd =
        (ahead_c.QR() * R_.nu - behind_c.QR() * R_.nu) / (2.0 * dt);
    EXPECT_LT((coupled_.dQV() - dQV_fd).norm(), 1e-5 * (1.0 + dQV_fd.norm()))
        << "dQ V\n"
        << coupled_.dQV() << "\n"
        << dQV_fd;

    // Q^T f: +f on the left hand at its origin, -f on the right hand's point there.
    std::array<pact::firmware::RobotSide, 2> sides;
    ASSERT_EQ(pact::firmware::robot_sides(set[0], sides), 2);
    EXPECT_EQ(sides[0].frame, left);
    EXPECT_EQ(sides[1].frame, right);
    Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Random();
    const Eigen::Vector3d r = R_.d.frame_rotation[right] * offset;  // right origin to the point
    Eigen::Matrix<double, 6, 1> f_right;  // -f moved to the right hand's origin
    f_right.head<3>() = sides[1].sign * f.head<3>();
    f_right.tail<3>() = sides[1].sign * (f.tail<3>() + r.cross(f.head<3>()));
    const Dofs expected = sides[0].sign * R_.d.frame_jacobian[left].transpose() * f +
                          R_.d.frame_jacobian[right].transpose() * f_right;
    EXPECT_LT((coupled_.QR().transpose() * f - expected).norm(), 1e-12 * (1.0 + expected.norm()));
  }
}

// Contacts that start from their sensors' readings (CoupledDynamics::add_compliance): the
// wrenches against the dense soft KKT system [[M, -Q^T], [Q, E]] [dV; f] = [B tau - h; -dQ V +
// E a], with E and a formed here from each contact's compliance in world axes.
class CompliantContactsTest : public CoupledDynamicsTest {
 protected:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  // Seated on thighs and feet, both grips compliant; soles and thighs rigid (seated) or
  // resting on their points (feet), as the controller's ContactModel can make them.
  ContactSet compliant_set(bool seated) {
    const Eigen::Vector3d sole_points[4] = {
        {0.085, 0.035, 0.0}, {0.085, -0.035, 0.0}, {-0.055, 0.035, 0.0}, {-0.055, -0.035, 0.0}};
    const auto grip = pact::firmware::ContactCompliance::isotropic(3e4, 150.0, 30.0, 0.3);
    const auto sole =
        pact::firmware::ContactCompliance::resting_on_points(sole_points, 4, 1.6e5, 1.6e3);
    ContactSet base = contact_set(seated ? 0 : 1), s;
    for (int i = 0; i < base.count(); ++i) {
      pact::firmware::Contact c = base[i];
      if (c.kind == pact::firmware::ContactKind::kMutual) c.compliance = grip;
      if (!seated && c.kind == pact::firmware::ContactKind::kRobotEnvironment) c.compliance = sole;
      s.add(c);
    }
    if (seated) {
      s.add_robot_environment(id(Frame::l_sole));
      s.add_robot_environment(id(Frame::r_sole));
    }
    return s;
  }
  pact::firmware::ContactReadings random_readings(const ContactSet& s) {
    pact::firmware::ContactReadings r;
    r.period_s = 1e-3;
    for (int i = 0; i < s.count(); ++i) {
      r.valid[i] = s[i].involves_robot();
      for (int k = 0; k < 6; ++k) r.wrench_on_robot[i](k) = 30.0 * uniform_(rng_);
      r.age_s[i] = 1e-3;
    }
    return r;
  }
  // E and E a of each contact, world axes, as the soft KKT system takes them.
  void soft_terms(const ContactSet& s, const pact::firmware::ContactReadings& r, Eigen::MatrixXd& E,
                  Eigen::VectorXd& Ea) {
    const int m = 6 * s.count();
    E = Eigen::MatrixXd::Zero(m, m);
    Ea = Eigen::VectorXd::Zero(m);
    Eigen::MatrixXd Q(m, 2 * kNv);
    Q << coupled_.QH(), coupled_.QR();
    Eigen::VectorXd V(2 * kNv);
    V << H_.nu, R_.nu;
    const double h = r.period_s;
    for (int i = 0; i < s.count(); ++i) {
      if (!r.valid[i]) continue;
      const auto& c = s[i].compliance;
      Matrix6 W = Matrix6::Zero();
      W.topLeftCorner<3, 3>() = R_.d.frame_rotation[s[i].robot_frame];
      W.bottomRightCorner<3, 3>() = W.topLeftCorner<3, 3>();
      Matrix6 give = h * h * c.stiffness + h * c.damping;
      for (int k = 0; k < 6; ++k) {
        if (c.rigid_axis[k]) {
          give.row(k).setZero();
          give.col(k).setZero();
          give(k, k) = Coupled::kRigidGive;
        } else {
          give(k, k) += Coupled::kMinGive;
        }
      }
      const Matrix6 E_local = give.inverse();
      const Vector6 de = W.transpose() * (Q.middleRows<6>(6 * i) * V);
      const Vector6 f_read = s[i].kind == pact::firmware::ContactKind::kMutual
                                 ? Vector6(-r.wrench_on_robot[i])
                                 : r.wrench_on_robot[i];
      const Vector6 a = W.transpose() * f_read - (h + r.age_s[i]) * c.stiffness * de;
      E.block<6, 6>(6 * i, 6 * i) = W * E_local * W.transpose();
      Ea.segment<6>(6 * i) = W * E_local * a;
    }
  }
};

TEST_F(CompliantContactsTest, WrenchesEqualTheSoftKktSolve) {
  for (int n = 0; n < 20; ++n) {
    randomize(H_);
    randomize(R_);
    const bool seated = n % 2 == 0;
    const ContactSet s = compliant_set(seated);
    const pact::firmware::ContactReadings r = random_readings(s);
    coupled_.update(s, H_.d, R_.d, nullptr, &r);
    EXPECT_EQ(coupled_.dropped_pivots(), 0) << "readings fix what the rigid rows leave open";
    const Joints tau_H = random_torque(20.0), tau_R = random_torque(20.0);
    Coupled::RowsVector f;
    coupled_.contact_wrenches(tau_H, tau_R, f);

    Eigen::MatrixXd E;
    Eigen::VectorXd Ea;
    soft_terms(s, r, E, Ea);
    const KktSolution sol = kkt(H_, R_, coupled_, tau_H, tau_R, &E, &Ea);
    const Eigen::VectorXd& ref = sol.f;
    EXPECT_LT((f - ref).norm(), 1e-8 * ref.norm()) << (seated ? "seated" : "on the feet");

    // The model check's accelerations of R are the soft KKT's.
    coupled_.set_partner_torques(tau_H);
    Dofs dnu;
    coupled_.robot_accelerations(tau_R, dnu);
    const Dofs dnu_ref = sol.dV.segment<kNv>(kNv);
    EXPECT_LT((dnu - dnu_ref).norm(), 1e-8 * (1.0 + dnu_ref.norm()))
        << (seated ? "seated" : "on the feet");
    Dofs dnu_H;
    coupled_.partner_accelerations(tau_H, tau_R, dnu_H);
    const Dofs dnu_H_ref = sol.dV.head<kNv>();
    EXPECT_LT((dnu_H - dnu_H_ref).norm(), 1e-8 * (1.0 + dnu_H_ref.norm()))
        << (seated ? "seated" : "on the feet");

    // The momentum task sees the same wrenches: its rate is the wrenches' plus gravity.
    Eigen::Matrix<double, 6, kN> A;
    Vector6 b_H, c;
    coupled_.robot_momentum_task(A, b_H, c);
    Dofs dnu_R = -R_.d.bias_forces + coupled_.QR().transpose() * f;
    dnu_R.tail<kN>() += tau_R;
    Model::solve_mass_matrix(R_.d, dnu_R.data());
    const Vector6 rate = R_.d.centroidal_matrix * dnu_R + R_.d.centroidal_bias;
    EXPECT_LT((A * tau_R + b_H + c - rate).norm(), 1e-8 * (1.0 + rate.norm()));
  }
}

// Which joints are on a stop: within the tolerance of either, or past it.
TEST(EndStops, AJointWithinTheToleranceOfAStopIsOnIt) {
  struct Sample {
    double position_rad;
  };
  std::array<Sample, kN> joints{};
  for (int j = 0; j < kN; ++j) {
    const auto& l = Model::kJointLimits[j];
    joints[j].position_rad = 0.5 * (l.lower_rad + l.upper_rad);
  }
  const pact::firmware::EndStopModel stops{};
  const int lo = static_cast<int>(Model::Joint::r_elbow),
            hi = static_cast<int>(Model::Joint::l_knee);
  const int past = static_cast<int>(Model::Joint::torso_yaw),
            near = static_cast<int>(Model::Joint::l_elbow);
  joints[lo].position_rad = Model::kJointLimits[lo].lower_rad + 0.9 * stops.tolerance_rad;
  joints[hi].position_rad = Model::kJointLimits[hi].upper_rad - 0.9 * stops.tolerance_rad;
  joints[past].position_rad = Model::kJointLimits[past].upper_rad + 0.01;
  joints[near].position_rad = Model::kJointLimits[near].lower_rad + 1.1 * stops.tolerance_rad;
  EXPECT_EQ(pact::firmware::joints_on_stops<Model>(joints, stops),
            (1u << lo) | (1u << hi) | (1u << past));
}

// A joint held on its stop (end_stops.hpp: a lock inertia on M's diagonal) against the dense
// KKT solve with the stop as one more constraint row, ddq_j = 0: the penalty's error falls as
// 1 / a, and minus a ddq_j is the stop's reaction, the KKT's multiplier of that row.
TEST_F(CoupledDynamicsTest, AJointHeldOnItsStopIsTheKktsLockedJoint) {
  for (int n = 0; n < 10; ++n) {
    randomize(H_);
    randomize(R_);
    const ContactSet contacts = contact_set(1);  // on the feet
    make_consistent(contacts);
    const int j =
        static_cast<int>(n % 2 == 0 ? Model::Joint::l_shoulder_pitch : Model::Joint::r_hip_pitch);
    const Joints tau_H = random_torque(20.0), tau_R = random_torque(20.0);

    // The KKT system of kkt() with the row e_j^T dV_R = 0 appended.
    const int nv = 2 * kNv;
    coupled_.update(contacts, H_.d, R_.d);
    const int m = coupled_.rows() + 1;
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(m, nv);
    Q.topRows(m - 1) << coupled_.QH(), coupled_.QR();
    Q(m - 1, kNv + 6 + j) = 1.0;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + m, nv + m);
    K.block(0, 0, kNv, kNv) = H_.d.mass_matrix;
    K.block(kNv, kNv, kNv, kNv) = R_.d.mass_matrix;
    K.block(0, nv, nv, m) = -Q.transpose();
    K.block(nv, 0, m, nv) = Q;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv + m);
    rhs.head(kNv) = -H_.d.bias_forces;
    rhs.segment(6, kN) += tau_H;
    rhs.segment(kNv, kNv) = -R_.d.bias_forces;
    rhs.segment(kNv + 6, kN) += tau_R;
    rhs.segment(nv, m - 1) = -coupled_.dQV();
    const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
    const Dofs dnu_ref = x.segment<kNv>(kNv);
    const double reaction_ref = x(nv + m - 1);

    double error[2] = {0.0, 0.0};
    const double lock[2] = {1e3, 1e6};
    for (int k = 0; k < 2; ++k) {
      pact::firmware::EndStopModel stops;
      stops.lock_inertia_kg_m2 = lock[k];
      Model::Data held = R_.d;
      pact::firmware::hold_joints_on_stops<Model>(1u << j, stops, held);
      Model::factorize_mass_matrix(held);
      coupled_.update(contacts, H_.d, held);
      coupled_.set_partner_torques(tau_H);
      Dofs dnu;
      coupled_.robot_accelerations(tau_R, dnu);
      error[k] = (dnu - dnu_ref).norm() / (1.0 + dnu_ref.norm());
      EXPECT_LT(std::abs(-lock[k] * dnu(6 + j) - reaction_ref),
                1e-2 * (1.0 + std::abs(reaction_ref)) * (1e3 / lock[k]))
          << "the stop's reaction, lock " << lock[k];
    }
    EXPECT_LT(error[1], 1e-7);
    EXPECT_LT(error[1], 1e-2 * error[0]) << "the penalty converges as 1 / a";
  }
}

// Seated on thighs and feet the rigid rows squeeze each other without motion (Gamma singular):
// the squeeze follows the reading, and nothing the squeeze does not move changes.
TEST_F(CompliantContactsTest, ARedundantSqueezeFollowsTheSensors) {
  randomize(H_);
  randomize(R_);
  const ContactSet s = compliant_set(true);
  make_consistent(s);
  pact::firmware::ContactReadings r = random_readings(s);
  coupled_.update(s, H_.d, R_.d);  // rigid: Gamma's null space
  Eigen::MatrixXd Q(coupled_.rows(), 2 * kNv);
  Q << coupled_.QH(), coupled_.QR();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Q.transpose(), Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  ASSERT_LT(sv(sv.size() - 1), 1e-9 * sv(0)) << "the seated contacts are redundant";
  const Eigen::VectorXd squeeze = svd.matrixV().col(sv.size() - 1);  // Q^T squeeze = 0
  const Joints tau_H = random_torque(20.0), tau_R = random_torque(20.0);
  Coupled::RowsVector f0, f1;
  coupled_.update(s, H_.d, R_.d, nullptr, &r);
  coupled_.contact_wrenches(tau_H, tau_R, f0);
  // 40 N more of the squeeze in what the robot's sensors read (the partner's soles carry none
  // of it when seated: its rows are zero there or the robot's readings would not see it).
  for (int i = 0; i < s.count(); ++i) {
    if (!r.valid[i]) continue;
    const double sign = s[i].kind == pact::firmware::ContactKind::kMutual ? -1.0 : 1.0;
    r.wrench_on_robot[i] += sign * 40.0 * squeeze.segment<6>(6 * i);
  }
  coupled_.update(s, H_.d, R_.d, nullptr, &r);
  coupled_.contact_wrenches(tau_H, tau_R, f1);
  const Eigen::VectorXd df = f1 - f0;
  EXPECT_NEAR(df.dot(squeeze), 40.0, 0.05 * 40.0);
  EXPECT_LT((Q.transpose() * df).norm(), 0.05 * 40.0 * Q.norm());
}

TEST_F(CoupledDynamicsTest, RedundantContactsAreDetectedAndSolvedFinitely) {
  randomize(H_);
  randomize(R_);
  ContactSet s;
  s.add_robot_environment(id(Frame::l_sole));
  s.add_robot_environment(id(Frame::l_sole));  // the same constraint twice: Gamma singular
  coupled_.update(s, H_.d, R_.d);
  EXPECT_TRUE(coupled_.rank_deficient());
  EXPECT_EQ(coupled_.dropped_pivots(), 6);
  const Joints tau_R = random_torque(10);
  Coupled::RowsVector f;
  coupled_.contact_wrenches(random_torque(10), tau_R, f);
  ASSERT_TRUE(f.allFinite());
  // The sole still does not accelerate: the redundant rows are satisfied together.
  Dofs dnu_R = -R_.d.bias_forces + coupled_.QR().transpose() * f;
  dnu_R.tail<kN>() += tau_R;
  Model::solve_mass_matrix(R_.d, dnu_R.data());
  const Eigen::Matrix<double, 6, 1> a =
      R_.d.frame_jacobian[id(Frame::l_sole)] * dnu_R + R_.d.frame_bias[id(Frame::l_sole)];
  EXPECT_LT(a.norm(), 1e-9 * (R_.d.frame_jacobian[id(Frame::l_sole)].norm() * dnu_R.norm()));
}

TEST_F(CoupledDynamicsTest, CentroidalMomentumIgnoresJointTorquesAlone) {
  randomize(R_);
  // M^-1 J_cmm^T in closed form equals the solve.
  Eigen::Matrix<double, kNv, 6> K = R_.d.centroidal_matrix.transpose();
  for (int k = 0; k < 6; ++k) Model::solve_mass_matrix(R_.d, K.col(k).data());
  EXPECT_LT((K - Coupled::inverse_mass_times_cmm_transpose(R_.d)).norm(), 1e-10 * K.norm());
  for (int j = 0; j < kN; ++j) {
    Dofs x = Dofs::Zero();
    x(6 + j) = 1.0;
    Model::solve_mass_matrix(R_.d, x.data());
    EXPECT_LT((R_.d.centroidal_matrix * x).norm(), 1e-10 * R_.d.centroidal_matrix.norm());
  }
}

// dV computed from the composite forward dynamics (the KKT solve) under tau_R of the law.
struct TaskDraw {  // a random task state: CoM reference offsets and the partner's torques
  Eigen::Vector3d com_d_at_reset, com_d, dcom_d, ddcom_d;
  Joints tau_H, tau_0;
};

struct LyapunovCase {
  double dV, KD_term, alpha, error_norm;
  double dV_sent = 0.0, dV_sent_kkt = 0.0;  // for 0.7 times the law's torque
  Joints tau_R;
  Eigen::Matrix<double, 6, kN> Delta;
  Eigen::Matrix<double, 6, 1> bracket;
};

class LyapunovTest : public CoupledDynamicsTest {
 protected:
  void SetUp() override {
    gains_.K_d = Eigen::Matrix<double, 6, 1>(1.0, 1.2, 0.8, 1.5, 0.7, 1.1).asDiagonal();
    gains_.K_p = Eigen::Matrix<double, 6, 1>(50, 50, 50, 2, 2, 2).asDiagonal();
    gains_.K_D = Eigen::Matrix<double, 6, 1>(14, 14, 14, 2.8, 2.8, 2.8).asDiagonal();
    gains_.pinv_damping = 0.0;  // exact pseudo-inverse
  }
  Eigen::Vector3d random3(double scale) {
    return scale * Eigen::Vector3d(uniform_(rng_), uniform_(rng_), uniform_(rng_));
  }
  TaskDraw draw() {
    return {random3(0.05), random3(0.05),       random3(0.2),
            random3(1.0),  random_torque(30.0), random_torque(5.0)};
  }
  LyapunovCase run(ControlMode mode, const TaskDraw& t) {
    make_consistent(contact_set(0));
    coupled_.update(contact_set(0), H_.d, R_.d);
    Eigen::Matrix<double, 6, kN> A;
    Eigen::Matrix<double, 6, 1> b_H, c;
    if (use_momentum_task_) {
      coupled_.set_partner_torques(t.tau_H);
      coupled_.robot_momentum_task(A, b_H, c);
      Eigen::Matrix<double, 6, kN> A2;
      Eigen::Matrix<double, 6, 1> b2, c2;
      coupled_.robot_momentum_task(t.tau_H, A2, b2, c2);  // the same, torques given directly
      EXPECT_EQ((A - A2).norm() + (b_H - b2).norm() + (c - c2).norm(), 0.0);
    } else {
      coupled_.robot_task<6>(R_.d.centroidal_matrix, R_.d.centroidal_bias, t.tau_H, A, b_H, c);
    }
    pact::firmware::MomentumTask task;
    const Eigen::Vector3d com = R_.d.com_position_m;
    task.reset(pact::model::pact_icub::kTotalMass_kg, com, com + t.com_d_at_reset);
    task.update(0.001, R_.d.centroidal_momentum, com, com + t.com_d, t.dcom_d, t.ddcom_d);
    LyapunovCase out;
    pact::firmware::LawTerms<6> terms;
    pact::firmware::PartnerAwareLaw<6, kN> law;
    if (inertia_weighted_) {
      const Eigen::Matrix<double, kN, 1> w = R_.d.mass_matrix.diagonal().tail<kN>();
      law.compute(mode, gains_, A, b_H, c, task.error(), task.desired_rate(), task.integral(),
                  t.tau_0, w, out.tau_R, terms);
    } else {
      law.compute(mode, gains_, A, b_H, c, task.error(), task.desired_rate(), task.integral(),
                  t.tau_0, out.tau_R, terms);
    }
    const KktSolution sol = kkt(H_, R_, coupled_, t.tau_H, out.tau_R);
    const Dofs dnu_R = sol.dV.tail(kNv);
    const Eigen::Matrix<double, 6, 1> dchi = R_.d.centroidal_matrix * dnu_R + R_.d.centroidal_bias;
    const auto& e = task.error();
    out.dV = e.dot(gains_.K_d * (dchi - task.desired_rate())) + e.dot(gains_.K_p * task.integral());
    out.KD_term = e.dot(gains_.K_D * e);
    out.alpha = terms.alpha;
    out.error_norm = terms.error_norm;
    out.Delta = law.Delta();
    out.bracket = terms.bracket;
    // The status's dV for a torque other than the law's (saturated), against the KKT's.
    const Joints tau_sent = 0.7 * out.tau_R;
    const Eigen::Matrix<double, 6, 1> dchi_sent_model = A * tau_sent + b_H + c;
    out.dV_sent = pact::firmware::PartnerAwareLaw<6, kN>::V_rate(
        gains_, e, dchi_sent_model, task.desired_rate(), task.integral());
    const KktSolution sent = kkt(H_, R_, coupled_, t.tau_H, tau_sent);
    const Eigen::Matrix<double, 6, 1> dchi_sent =
        R_.d.centroidal_matrix * sent.dV.tail(kNv) + R_.d.centroidal_bias;
    out.dV_sent_kkt =
        e.dot(gains_.K_d * (dchi_sent - task.desired_rate())) + e.dot(gains_.K_p * task.integral());
    return out;
  }
  // One random state of both agents and one draw of the task, through the law in `mode`.
  LyapunovCase random_case(ControlMode mode) {
    randomize(H_);
    randomize(R_);
    return run(mode, draw());
  }
  // dV = -chi~^T K_D chi~ + min(0, alpha)|chi~| over 40 random cases (and, if asked, the torque
  // in the affine set Delta tau = -bracket).
  void expect_partner_aware_equality(bool check_affine_set) {
    for (int n = 0; n < 40; ++n) {
      const LyapunovCase c = random_case(ControlMode::kPartnerAware);
      const double expected = -c.KD_term + std::min(0.0, c.alpha) * c.error_norm;
      EXPECT_LT(std::abs(c.dV - expected), 1e-8 * (c.KD_term + std::abs(c.alpha) * c.error_norm));
      if (check_affine_set) {
        EXPECT_LT((c.Delta * c.tau_R + c.bracket).norm(), 1e-9 * c.bracket.norm());
      }
    }
  }
  pact::firmware::LawGains<6> gains_;
  bool use_momentum_task_ = false;  // the general task path, or the closed-form one
  bool inertia_weighted_ = false;   // pseudo-inverse weighted by the joints' inertias
};

TEST_F(LyapunovTest, PartnerAwareLawMeetsItsLyapunovEquality) {
  int helping = 0, hindering = 0;
  for (int n = 0; n < 80; ++n) {
    randomize(H_);
    randomize(R_);
    const LyapunovCase c = run(ControlMode::kPartnerAware, draw());
    (c.alpha < 0 ? helping : hindering)++;
    const double expected = -c.KD_term + std::min(0.0, c.alpha) * c.error_norm;
    const double scale = std::abs(c.KD_term) + std::abs(c.alpha) * c.error_norm;
    EXPECT_LT(std::abs(c.dV - expected), 1e-8 * scale) << "alpha " << c.alpha;
    EXPECT_LE(c.dV, -c.KD_term + 1e-8 * scale);
  }
  EXPECT_GT(helping, 5);  // both signs of alpha were exercised
  EXPECT_GT(hindering, 5);
}

TEST_F(LyapunovTest, TheStatusRateOfVIsTheKktsForATorqueOtherThanTheLaws) {
  for (int n = 0; n < 20; ++n) {
    const LyapunovCase c = random_case(ControlMode::kPartnerAware);
    EXPECT_LT(std::abs(c.dV_sent - c.dV_sent_kkt), 1e-8 * (1.0 + std::abs(c.dV_sent_kkt)));
    EXPECT_GT(std::abs(c.dV_sent - c.dV), 1e-6 * (1.0 + std::abs(c.dV))) << "a different torque";
  }
}

TEST_F(LyapunovTest, ClosedFormMomentumTaskMeetsItToo) {
  use_momentum_task_ = true;
  expect_partner_aware_equality(false);
}

// Any right inverse of Delta keeps the equality: the inertia-weighted one the controller uses.
TEST_F(LyapunovTest, InertiaWeightedLawMeetsItToo) {
  use_momentum_task_ = true;
  inertia_weighted_ = true;
  expect_partner_aware_equality(true);
}

TEST_F(LyapunovTest, CancelModeGivesTheNominalDecay) {
  for (int n = 0; n < 40; ++n) {
    randomize(H_);
    randomize(R_);
    const LyapunovCase c = run(ControlMode::kCancel, draw());
    EXPECT_LT(std::abs(c.dV + c.KD_term), 1e-8 * c.KD_term);
  }
}

TEST_F(LyapunovTest, TorqueMeetsTheAffineSetAndPostureStaysInTheNullSpace) {
  for (int n = 0; n < 20; ++n) {
    randomize(H_);
    randomize(R_);
    TaskDraw t = draw();
    const LyapunovCase with = run(ControlMode::kPartnerAware, t);
    t.tau_0.setZero();
    const LyapunovCase without = run(ControlMode::kPartnerAware, t);
    // Delta tau_R equals minus the bracket (exact pseudo-inverse, full row rank)...
    EXPECT_LT((with.Delta * with.tau_R + with.bracket).norm(), 1e-9 * with.bracket.norm());
    // ...and a different tau_0 changes tau_R only inside the null space of Delta.
    EXPECT_LT((with.Delta * (with.tau_R - without.tau_R)).norm(),
              1e-9 * with.Delta.norm() * with.tau_R.norm());
    EXPECT_GT((with.tau_R - without.tau_R).norm(), 1e-3);
  }
}

}  // namespace
