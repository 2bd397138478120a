// M^-1 by the factor's base and joint blocks (MassMatrixInverse) against two independent
// answers: M times it is the identity, and the generated six-column solves on the identity
// give the same matrix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "control/mass_matrix_inverse.hpp"
#include "pact_icub_algorithms.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using Inverse = pact::firmware::MassMatrixInverse<Model>;
constexpr int kN = Model::kNumJoints;
constexpr int kNv = Model::kNumDofs;

TEST(MassMatrixInverse, TheRobotsJointsAreNumberedDepthFirst) {
  EXPECT_TRUE(Inverse::depth_first()) << "else the tick takes the five solves";
}

TEST(MassMatrixInverse, ByBlocksIsTheInverseAndTheSolvesAnswer) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    Model::Configuration q;
    q.base_position_m = Eigen::Vector3d::Random();
    q.base_rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    for (int j = 0; j < kN; ++j) q.joint_positions_rad(j) = angle(rng);
    const Eigen::Matrix<double, kNv, 1> nu = Eigen::Matrix<double, kNv, 1>::Random();
    Model::Data d;
    Model::update_all(q, nu, d);
    Inverse::Matrix by_blocks, by_solves;
    Inverse::compute(d, by_blocks);
    Inverse::by_solves(d, by_solves);
    const Eigen::Matrix<double, kNv, kNv> identity = d.mass_matrix * by_blocks;
    const double scale = by_solves.cwiseAbs().maxCoeff();
    EXPECT_LT((identity - Eigen::Matrix<double, kNv, kNv>::Identity()).cwiseAbs().maxCoeff(), 1e-9)
        << "trial " << trial;
    EXPECT_LT((by_blocks - by_solves).cwiseAbs().maxCoeff(), 1e-11 * scale) << "trial " << trial;
    EXPECT_LT((by_blocks - by_blocks.transpose()).cwiseAbs().maxCoeff(), 1e-11 * scale);
  }
}

}  // namespace
