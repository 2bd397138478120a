// Oracle tests of one generated model (compiled once per model; see tests/CMakeLists.txt):
// the generated functions against the run-time reference of tests/reference/, against finite
// differences, and against the identities of rigid-body dynamics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "reference_model.hpp"
#include PACT_TEST_MODEL_HEADER

namespace {

namespace model = PACT_TEST_MODEL_NS;
using model::DofVector;
using model::kNumDofs;
using model::kNumFrames;
using model::kNumJoints;
using Matrix6N = Eigen::Matrix<double, 6, kNumDofs>;

constexpr int kRandomStates = 1000;
constexpr double kReferenceTolerance = 1e-10;  // relative, norm-wise
constexpr double kFiniteDifferenceStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-6;

template <typename A, typename B>
double relative_error(const A& a, const B& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-9);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

class GeneratedModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::vector<std::string> joints(model::kJointNames.begin(), model::kJointNames.end());
    std::map<std::string, double> locked;
    for (const auto& l : model::kLockedJoints) locked[l.name] = l.position;
    reference_ =
        new pact::reference::ReferenceModel(PACT_TEST_URDF, model::kBaseLink, joints, locked);
  }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }

  model::Configuration random_configuration() {
    model::Configuration q;
    q.base_position_m = Eigen::Vector3d(uniform_(rng_), uniform_(rng_), uniform_(rng_));
    q.base_rotation =
        Eigen::Quaterniond(uniform_(rng_), uniform_(rng_), uniform_(rng_), uniform_(rng_))
            .normalized()
            .toRotationMatrix();
    for (int j = 0; j < kNumJoints; ++j) q.joint_positions_rad(j) = 1.5 * uniform_(rng_);
    return q;
  }
  DofVector random_velocity() {
    DofVector nu;
    for (int i = 0; i < kNumDofs; ++i) nu(i) = 2.0 * uniform_(rng_);
    return nu;
  }
  static pact::reference::Configuration to_reference(const model::Configuration& q) {
    pact::reference::Configuration r;
    r.base_position_m = q.base_position_m;
    r.base_rotation = q.base_rotation;
    r.joint_positions_rad = q.joint_positions_rad;
    return r;
  }
  // q moved by nu for dt: the base with constant world-frame velocities (mixed representation).
  static model::Configuration integrate(const model::Configuration& q, const DofVector& nu,
                                        double dt) {
    model::Configuration out = q;
    out.base_position_m += dt * nu.head<3>();
    const Eigen::Vector3d w = nu.segment<3>(3);
    if (w.norm() > 0) {
      out.base_rotation = Eigen::AngleAxisd(dt * w.norm(), w.normalized()) * q.base_rotation;
    }
    out.joint_positions_rad += dt * nu.tail<kNumJoints>();
    return out;
  }
  static void compute(const model::Configuration& q, const DofVector& nu, model::Data& d) {
    model::update_all(q, nu, d);
  }

  static pact::reference::ReferenceModel* reference_;
  std::mt19937 rng_{20261214};
  std::uniform_real_distribution<double> uniform_{-1.0, 1.0};
};

pact::reference::ReferenceModel* GeneratedModel::reference_ = nullptr;

TEST_F(GeneratedModel, AgreesWithReferenceOnRandomStates) {
  model::Data d;
  double worst = 0.0;
  std::string worst_what;
  auto check = [&](double e, const std::string& what) {
    if (e > worst) {
      worst = e;
      worst_what = what;
    }
  };
  for (int n = 0; n < kRandomStates; ++n) {
    const model::Configuration q = random_configuration();
    const DofVector nu = random_velocity();
    compute(q, nu, d);
    const auto rq = to_reference(q);
    const Eigen::VectorXd rnu = nu;
    for (int f = 0; f < kNumFrames; ++f) {
      const std::string name = model::kFrameNames[f];
      const Eigen::Isometry3d pose = reference_->frame_pose(rq, name);
      check(relative_error(d.frame_position_m[f], pose.translation()), "frame position " + name);
      check(relative_error(d.frame_rotation[f], pose.linear()), "frame rotation " + name);
      check(relative_error(d.frame_jacobian[f], reference_->frame_jacobian(rq, name)),
            "frame Jacobian " + name);
      check(relative_error(d.frame_bias[f], reference_->frame_bias(rq, rnu, name)),
            "frame dJ*nu " + name);
    }
    check(relative_error(d.mass_matrix, reference_->mass_matrix(rq)), "mass matrix");
    check(relative_error(d.bias_forces, reference_->bias_forces(rq, rnu)), "bias forces");
    check(relative_error(d.gravity_forces, reference_->gravity_forces(rq)), "gravity forces");
    check(relative_error(d.com_position_m, reference_->com_position(rq)), "CoM");
    check(relative_error(d.com_jacobian, reference_->com_jacobian(rq)), "CoM Jacobian");
    check(relative_error(d.centroidal_matrix, reference_->centroidal_momentum_matrix(rq)), "CMM");
    check(relative_error(d.centroidal_bias, reference_->centroidal_bias(rq, rnu)), "dJcmm*nu");
    check(relative_error(d.centroidal_momentum, reference_->centroidal_momentum(rq, rnu)),
          "centroidal momentum");
    DofVector dnu = random_velocity(), tau;
    model::inverse_dynamics(dnu, d, tau);
    check(relative_error(tau, reference_->inverse_dynamics(rq, rnu, dnu)), "inverse dynamics");
  }
  EXPECT_LT(worst, kReferenceTolerance) << "worst: " << worst_what;
  EXPECT_NEAR(model::kTotalMass_kg, reference_->total_mass(), 1e-12);
}

TEST_F(GeneratedModel, JacobiansAndBiasesMatchFiniteDifferences) {
  model::Data d, plus, minus;
  const double h = kFiniteDifferenceStep;
  for (int n = 0; n < 20; ++n) {
    const model::Configuration q = random_configuration();
    const DofVector nu = random_velocity();
    compute(q, nu, d);
    compute(integrate(q, nu, h), nu, plus);
    compute(integrate(q, nu, -h), nu, minus);
    for (int f = 0; f < kNumFrames; ++f) {
      Eigen::Matrix<double, 6, 1> twist;
      twist.head<3>() = (plus.frame_position_m[f] - minus.frame_position_m[f]) / (2 * h);
      const Eigen::AngleAxisd turn(plus.frame_rotation[f] * minus.frame_rotation[f].transpose());
      twist.tail<3>() = turn.angle() * turn.axis() / (2 * h);
      EXPECT_LT(relative_error(d.frame_jacobian[f] * nu, twist), kFiniteDifferenceTolerance)
          << model::kFrameNames[f];
      const Eigen::Matrix<double, 6, 1> bias =
          (plus.frame_jacobian[f] * nu - minus.frame_jacobian[f] * nu) / (2 * h);
      EXPECT_LT(relative_error(d.frame_bias[f], bias), kFiniteDifferenceTolerance)
          << model::kFrameNames[f];
    }
    const Eigen::Vector3d com_rate = (plus.com_position_m - minus.com_position_m) / (2 * h);
    EXPECT_LT(relative_error(d.com_jacobian * nu, com_rate), kFiniteDifferenceTolerance);
    const Eigen::Matrix<double, 6, 1> cmm_bias =
        (plus.centroidal_matrix * nu - minus.centroidal_matrix * nu) / (2 * h);
    EXPECT_LT(relative_error(d.centroidal_bias, cmm_bias), kFiniteDifferenceTolerance);
  }
}

TEST_F(GeneratedModel, MassMatrixIsSpdAndConsistentWithNewtonEuler) {
  model::Data d;
  for (int n = 0; n < 100; ++n) {
    const model::Configuration q = random_configuration();
    const DofVector nu = random_velocity();
    compute(q, nu, d);
    EXPECT_LT(relative_error(d.mass_matrix, d.mass_matrix.transpose().eval()), 1e-15);
    Eigen::SelfAdjointEigenSolver<model::MassMatrix> eig(d.mass_matrix);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    DofVector dnu = random_velocity(), tau, tau0;
    model::inverse_dynamics(dnu, d, tau);
    EXPECT_LT(relative_error(d.mass_matrix * dnu + d.bias_forces, tau), 1e-12);
    model::inverse_dynamics(DofVector::Zero(), d, tau0);
    EXPECT_LT(relative_error(d.bias_forces, tau0), 1e-14);
    // h at zero velocity is gravity alone.
    model::Data rest;
    compute(q, DofVector::Zero(), rest);
    EXPECT_LT(relative_error(rest.bias_forces, d.gravity_forces), 1e-12);
  }
}

// Per-body spatial quantities at the world origin, built here from the generated body poses and
// the model tables: the classical C(q, nu) = sum J^T (I dJ + v x* I J) satisfies dM = C + C^T.
struct BodySpatial {
  Matrix6N J;
  Eigen::Matrix<double, 6, 6> I;
};

BodySpatial body_spatial(const model::Data& d, int k) {
  BodySpatial b;
  b.J.setZero();
  const Eigen::Vector3d pB = d.body_position_m[0];
  b.J.block<3, 3>(3, 0).setIdentity();  // base linear velocity moves every point
  b.J.block<3, 3>(0, 3).setIdentity();
  b.J.block<3, 3>(3, 3) = skew(pB);  // v at the world origin = dp_B + p_B x omega
  for (int a = k; a > 0; a = model::kBodies[a].parent) {
    const Eigen::Vector3d z = d.body_rotation[a].col(2);
    b.J.block<3, 1>(0, a + 5) = z;
    b.J.block<3, 1>(3, a + 5) = d.body_position_m[a].cross(z);
  }
  const auto& t = model::kBodies[k];
  const Eigen::Matrix3d R = d.body_rotation[k];
  const Eigen::Vector3d c =
      d.body_position_m[k] + R * Eigen::Vector3d(t.com_m[0], t.com_m[1], t.com_m[2]);
  Eigen::Matrix3d Ic;
  Ic << t.inertia_kgm2[0], t.inertia_kgm2[1], t.inertia_kgm2[2], t.inertia_kgm2[1],
      t.inertia_kgm2[3], t.inertia_kgm2[4], t.inertia_kgm2[2], t.inertia_kgm2[4], t.inertia_kgm2[5];
  b.I.block<3, 3>(0, 0) = R * Ic * R.transpose() + t.mass_kg * skew(c) * skew(c).transpose();
  b.I.block<3, 3>(0, 3) = t.mass_kg * skew(c);
  b.I.block<3, 3>(3, 0) = t.mass_kg * skew(c).transpose();
  b.I.block<3, 3>(3, 3) = t.mass_kg * Eigen::Matrix3d::Identity();
  return b;
}

TEST_F(GeneratedModel, CoriolisMatrixMakesMassMatrixDerivativeSkewSymmetric) {
  model::Data d, plus, minus;
  const double h = kFiniteDifferenceStep;
  for (int n = 0; n < 10; ++n) {
    const model::Configuration q = random_configuration();
    const DofVector nu = random_velocity();
    compute(q, nu, d);
    compute(integrate(q, nu, h), nu, plus);
    compute(integrate(q, nu, -h), nu, minus);
    const model::MassMatrix dM = (plus.mass_matrix - minus.mass_matrix) / (2 * h);
    model::MassMatrix M = model::MassMatrix::Zero(), C = model::MassMatrix::Zero();
    for (int k = 0; k < model::kNumBodies; ++k) {
      const BodySpatial b = body_spatial(d, k);
      const Matrix6N dJ = (body_spatial(plus, k).J - body_spatial(minus, k).J) / (2 * h);
      const Eigen::Matrix<double, 6, 1> v = b.J * nu;
      Eigen::Matrix<double, 6, 6> cross_force = Eigen::Matrix<double, 6, 6>::Zero();
      cross_force.block<3, 3>(0, 0) = skew(v.head<3>());
      cross_force.block<3, 3>(0, 3) = skew(v.tail<3>());
      cross_force.block<3, 3>(3, 3) = skew(v.head<3>());
      M += b.J.transpose() * b.I * b.J;
      C += b.J.transpose() * (b.I * dJ + cross_force * b.I * b.J);
    }
    EXPECT_LT(relative_error(d.mass_matrix, M), 1e-12);
    EXPECT_LT(relative_error(C * nu, d.bias_forces - d.gravity_forces), kFiniteDifferenceTolerance);
    const model::MassMatrix N = dM - 2 * C;
    EXPECT_LT((N + N.transpose()).norm() / dM.norm(), kFiniteDifferenceTolerance);
  }
}

TEST_F(GeneratedModel, CentroidalIdentities) {
  model::Data d;
  for (int n = 0; n < 100; ++n) {
    const model::Configuration q = random_configuration();
    const DofVector nu = random_velocity();
    compute(q, nu, d);
    // Joint torques alone cannot change the total momentum: J_cmm M^-1 B = 0.
    for (int j = 0; j < kNumJoints; ++j) {
      DofVector x = DofVector::Zero();
      x(6 + j) = 1.0;
      model::solve_mass_matrix(d, x.data());
      EXPECT_LT((d.centroidal_matrix * x).norm(), 1e-9 * d.centroidal_matrix.norm() * x.norm());
    }
    // Linear part of J_cmm is m times the CoM Jacobian.
    EXPECT_LT(relative_error(d.centroidal_matrix.topRows<3>(),
                             (model::kTotalMass_kg * d.com_jacobian).eval()),
              1e-13);
    // The centroidal momentum is the sum of the bodies' momenta about the CoM.
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < model::kNumBodies; ++k) {
      const auto& t = model::kBodies[k];
      const Eigen::Matrix3d R = d.body_rotation[k];
      const Eigen::Vector3d r = R * Eigen::Vector3d(t.com_m[0], t.com_m[1], t.com_m[2]);
      const Eigen::Vector3d w = d.body_angular_velocity_rad_s[k];
      const Eigen::Vector3d v = d.body_origin_velocity_m_s[k] + w.cross(r);
      Eigen::Matrix3d Ic;
      Ic << t.inertia_kgm2[0], t.inertia_kgm2[1], t.inertia_kgm2[2], t.inertia_kgm2[1],
          t.inertia_kgm2[3], t.inertia_kgm2[4], t.inertia_kgm2[2], t.inertia_kgm2[4],
          t.inertia_kgm2[5];
      sum.head<3>() += t.mass_kg * v;
      sum.tail<3>() += R * Ic * R.transpose() * w +
                       (d.body_position_m[k] + r - d.com_position_m).cross(t.mass_kg * v);
    }
    EXPECT_LT(relative_error(d.centroidal_momentum, sum), 1e-12);
  }
}

TEST_F(GeneratedModel, SparseFactorizationSolvesTheMassMatrix) {
  model::Data d;
  for (int n = 0; n < 100; ++n) {
    compute(random_configuration(), random_velocity(), d);
    const DofVector b = random_velocity();
    DofVector x = b;
    model::solve_mass_matrix(d, x.data());
    EXPECT_LT(relative_error(d.mass_matrix * x, b), 1e-12);
    EXPECT_LT(relative_error(x, d.mass_matrix.llt().solve(b).eval()), 1e-9);
    // The half solve: b^T M^-1 b = z^T D^-1 z with z = L^-T b.
    DofVector z = b;
    model::solve_lower_transpose(d, z.data());
    const double quadratic = z.dot(d.mass_factor_inv_diagonal.cwiseProduct(z));
    EXPECT_NEAR(quadratic, b.dot(x), 1e-10 * std::abs(b.dot(x)));
    // Six right-hand sides at once give the six single solves.
    Eigen::Matrix<double, kNumDofs, 6, Eigen::RowMajor> B6;
    for (int c = 0; c < 6; ++c) B6.col(c) = random_velocity();
    Eigen::Matrix<double, kNumDofs, 6, Eigen::RowMajor> Z6 = B6;
    model::solve_lower_transpose6(d, Z6.data());
    Eigen::Matrix<double, kNumDofs, 6, Eigen::RowMajor> X6 = B6;
    model::solve_mass_matrix6(d, X6.data());
    for (int c = 0; c < 6; ++c) {
      DofVector zc = B6.col(c), xc = B6.col(c);
      model::solve_lower_transpose(d, zc.data());
      model::solve_mass_matrix(d, xc.data());
      EXPECT_LT(relative_error(Z6.col(c).eval(), zc), 1e-14);
      EXPECT_LT(relative_error(X6.col(c).eval(), xc), 1e-14);
    }
  }
}

TEST_F(GeneratedModel, AllocatesNothingOver10000Calls) {
  if (!pact::test::allocation_counting_available()) {
    GTEST_SKIP() << "allocation counting is unavailable under AddressSanitizer";
  }
  model::Data d;
  model::Configuration q = random_configuration();
  DofVector nu = random_velocity(), tau, x;
  std::size_t allocations = 0;
  {
    pact::test::AllocationCounter counter;
    for (int n = 0; n < 10000; ++n) {
      q.joint_positions_rad(n % kNumJoints) += 1e-4;
      model::update_all(q, nu, d);
      x = d.bias_forces;
      model::solve_mass_matrix(d, x.data());
      model::inverse_dynamics(x, d, tau);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(tau.allFinite());
}

}  // namespace
