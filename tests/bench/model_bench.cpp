// Generated kinematics and dynamics of pact_icub against the run-time reference of
// tests/reference/ in the same process: ns per call (median of repetitions) and the ratio.
//   tools/pact bench   (Release build)
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "median_reporter.hpp"
#include "pact_icub_algorithms.hpp"
#include "reference_model.hpp"

namespace {

namespace m = pact::model::pact_icub;

struct Fixture {
  Fixture()
      : reference(PACT_BENCH_URDF, m::kBaseLink,
                  std::vector<std::string>(m::kJointNames.begin(), m::kJointNames.end())) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q.base_position_m = Eigen::Vector3d(u(rng), u(rng), u(rng));
    q.base_rotation =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    for (int j = 0; j < m::kNumJoints; ++j) q.joint_positions_rad(j) = u(rng);
    for (int i = 0; i < m::kNumDofs; ++i) nu(i) = u(rng);
    rq.base_position_m = q.base_position_m;
    rq.base_rotation = q.base_rotation;
    rq.joint_positions_rad = q.joint_positions_rad;
    rnu = nu;
    m::update_all(q, nu, d);
  }
  pact::reference::ReferenceModel reference;
  m::Configuration q;
  m::DofVector nu;
  pact::reference::Configuration rq;
  Eigen::VectorXd rnu;
  m::Data d;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

template <typename F>
void run(benchmark::State& state, F&& f) {
  for (auto _ : state) {
    f();
    benchmark::ClobberMemory();
  }
}

// The per-agent bundle of a controller tick: FK of all frames, their Jacobians and dJ*nu, CRBA,
// h, CMM and its bias, and the factorization of M.
void generated_bundle(Fixture& f) {
  m::Data& d = f.d;
  m::forward_kinematics(f.q, d);
  m::forward_velocities(f.nu, d);
  m::frame_jacobians(d);
  m::frame_biases(d);
  m::spatial_inertias(d);
  m::mass_matrix(d);
  m::bias_forces(d);
  m::center_of_mass(d);
  m::centroidal_matrix(d);
  m::centroidal_bias(d);
  m::centroidal_momentum(d);
  m::factorize_mass_matrix(d);
}

void reference_bundle(Fixture& f) {
  for (const char* name : m::kFrameNames) {
    benchmark::DoNotOptimize(f.reference.frame_pose(f.rq, name));
    benchmark::DoNotOptimize(f.reference.frame_jacobian(f.rq, name));
    benchmark::DoNotOptimize(f.reference.frame_bias(f.rq, f.rnu, name));
  }
  const Eigen::MatrixXd M = f.reference.mass_matrix(f.rq);
  benchmark::DoNotOptimize(f.reference.bias_forces(f.rq, f.rnu));
  benchmark::DoNotOptimize(f.reference.centroidal_momentum_matrix(f.rq));
  benchmark::DoNotOptimize(f.reference.centroidal_bias(f.rq, f.rnu));
  benchmark::DoNotOptimize(f.reference.centroidal_momentum(f.rq, f.rnu));
  benchmark::DoNotOptimize(M.ldlt());
}

#define PACT_BENCH(name, body)         \
  void name(benchmark::State& state) { \
    Fixture& f = fixture();            \
    run(state, [&] { body; });         \
  }                                    \
  BENCHMARK(name)->Repetitions(7)->DisplayAggregatesOnly(true)->MinTime(0.05)

// name pairs: generated/<fn> and reference/<fn>
PACT_BENCH(generated_forward_kinematics, m::forward_kinematics(f.q, f.d));
PACT_BENCH(reference_forward_kinematics,
           for (const char* n
                : m::kFrameNames) benchmark::DoNotOptimize(f.reference.frame_pose(f.rq, n)));
PACT_BENCH(generated_frame_jacobians, m::frame_jacobians(f.d));
PACT_BENCH(reference_frame_jacobians,
           for (const char* n
                : m::kFrameNames) benchmark::DoNotOptimize(f.reference.frame_jacobian(f.rq, n)));
PACT_BENCH(generated_frame_biases, m::forward_velocities(f.nu, f.d); m::frame_biases(f.d));
PACT_BENCH(reference_frame_biases,
           for (const char* n
                : m::kFrameNames) benchmark::DoNotOptimize(f.reference.frame_bias(f.rq, f.rnu, n)));
PACT_BENCH(generated_mass_matrix, m::spatial_inertias(f.d); m::mass_matrix(f.d));
PACT_BENCH(reference_mass_matrix, benchmark::DoNotOptimize(f.reference.mass_matrix(f.rq)));
PACT_BENCH(generated_bias_forces, m::bias_forces(f.d));
PACT_BENCH(reference_bias_forces, benchmark::DoNotOptimize(f.reference.bias_forces(f.rq, f.rnu)));
PACT_BENCH(generated_gravity_forces, m::gravity_forces(f.d));
PACT_BENCH(reference_gravity_forces, benchmark::DoNotOptimize(f.reference.gravity_forces(f.rq)));
PACT_BENCH(generated_inverse_dynamics, m::inverse_dynamics(f.nu, f.d, f.d.gravity_forces));
PACT_BENCH(reference_inverse_dynamics,
           benchmark::DoNotOptimize(f.reference.inverse_dynamics(f.rq, f.rnu, f.rnu)));
PACT_BENCH(generated_com_jacobian, m::center_of_mass(f.d); m::com_jacobian(f.d));
PACT_BENCH(reference_com_jacobian, benchmark::DoNotOptimize(f.reference.com_position(f.rq));
           benchmark::DoNotOptimize(f.reference.com_jacobian(f.rq)));
PACT_BENCH(generated_centroidal, m::centroidal_matrix(f.d); m::centroidal_bias(f.d);
           m::centroidal_momentum(f.d));
PACT_BENCH(reference_centroidal,
           benchmark::DoNotOptimize(f.reference.centroidal_momentum_matrix(f.rq));
           benchmark::DoNotOptimize(f.reference.centroidal_bias(f.rq, f.rnu));
           benchmark::DoNotOptimize(f.reference.centroidal_momentum(f.rq, f.rnu)));
// The factorization against Eigen's dense Cholesky of the same M (fixed size 29 x 29).
PACT_BENCH(generated_factorize_mass_matrix, m::factorize_mass_matrix(f.d));
PACT_BENCH(reference_factorize_mass_matrix,
           benchmark::DoNotOptimize(Eigen::LLT<m::MassMatrix>(f.d.mass_matrix)));
PACT_BENCH(generated_solve_mass_matrix, m::DofVector x = f.nu; m::solve_mass_matrix(f.d, x.data());
           benchmark::DoNotOptimize(x));
PACT_BENCH(generated_bundle, generated_bundle(f));
PACT_BENCH(reference_bundle, reference_bundle(f));

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pact::bench::MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n%-26s %14s %14s %9s\n", "function (median)", "generated ns", "reference ns",
              "speed-up");
  for (const auto& [name, ns] : reporter.median_ns) {
    if (name.rfind("generated_", 0) != 0) continue;
    const std::string fn = name.substr(10);
    const auto ref = reporter.median_ns.find("reference_" + fn);
    if (ref == reporter.median_ns.end()) {
      std::printf("%-26s %14.1f %14s %9s\n", fn.c_str(), ns, "-", "-");
    } else {
      std::printf("%-26s %14.1f %14.1f %8.1fx\n", fn.c_str(), ns, ref->second, ref->second / ns);
    }
  }
  const auto bundle = reporter.median_ns.find("generated_bundle");
  if (bundle != reporter.median_ns.end()) {
    std::printf("\nper-agent bundle (generated): %.2f us median\n", bundle->second / 1000.0);
  }
  benchmark::Shutdown();
  return 0;
}
