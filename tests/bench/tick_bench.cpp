// The full controller tick for two 23-joint agents: seated (8 contacts, 48 constraint rows),
// against the same computation done naively with dense Eigen on the composite system (58 x 58
// LDLT, explicit G1 G2 G3, a dense pseudo-inverse and null-space projector) in the same
// process; standing (6 contacts, 36 rows, the QP on the feet) in a synthetic state and where
// the demo's closed loop stands. Also the controller's static memory and the stack one tick
// uses.
//   tools/pact bench
#include <benchmark/benchmark.h>
#include <pthread.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "control/sit_to_stand_controller.hpp"
#include "median_reporter.hpp"
#include "onto_the_feet.hpp"
#include "pact_icub_algorithms.hpp"
#include "seated_sensor_frame.hpp"
#ifdef PACT_BENCH_CLOSED_LOOP
#include "sim_experiment.hpp"
#include "sit_to_stand_run.hpp"
#endif

namespace {

using Model = pact::model::pact_icub::Model;
using Controller = pact::firmware::SitToStandController<Model, Model>;
constexpr int kN = Model::kNumJoints, kNv = Model::kNumDofs;

Controller::Sensors seated_frame(double t_s) {
  return pact::test::seated_sensor_frame<Model>(t_s, /*moving=*/true);
}

struct Fixture {
  Fixture() : controller(std::make_unique<Controller>(pact::firmware::ControllerConfig{})) {
    sensors = seated_frame(0.0);
    controller->init(sensors);
  }
  std::unique_ptr<Controller> controller;
  Controller::Sensors sensors;
  Controller::Commands commands;
  pact::firmware::TickStatus status;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// The naive chain on the same inputs: per-agent kinematics and dynamics as in the tick, then
// everything on the dense composite system.
void naive_tick(Fixture& f) {
  Controller& c = *f.controller;
  const auto& dH = c.partner_data();
  const auto& dR = c.robot_data();
  const auto& cd = c.coupled();
  const int rows = cd.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * kNv, 2 * kNv);
  M.topLeftCorner(kNv, kNv) = dH.mass_matrix;
  M.bottomRightCorner(kNv, kNv) = dR.mass_matrix;
  Eigen::MatrixXd Q(rows, 2 * kNv);
  Q << cd.QH(), cd.QR();
  Eigen::VectorXd h(2 * kNv);
  h << dH.bias_forces, dR.bias_forces;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * kNv, 2 * kN);
  B.block(6, 0, kN, kN).setIdentity();
  B.block(kNv + 6, kN, kN, kN).setIdentity();
  const Eigen::LDLT<Eigen::MatrixXd> Mf(M);
  const Eigen::MatrixXd MinvQt = Mf.solve(Q.transpose());
  const Eigen::MatrixXd Gamma = Q * MinvQt;
  const Eigen::LDLT<Eigen::MatrixXd> Gf(Gamma);
  const Eigen::MatrixXd G12 = -Gf.solve(MinvQt.transpose() * B);
  const Eigen::VectorXd G3 = Gf.solve(MinvQt.transpose() * h - cd.dQV());
  Eigen::MatrixXd Jchi = Eigen::MatrixXd::Zero(6, 2 * kNv);
  Jchi.rightCols(kNv) = dR.centroidal_matrix;
  const Eigen::MatrixXd MinvJt = Mf.solve(Jchi.transpose());
  Eigen::VectorXd tau_H(kN);
  for (int j = 0; j < kN; ++j) tau_H(j) = f.sensors.partner.joints[j].torque_Nm;
  const Eigen::MatrixXd A =
      MinvJt.transpose() * (B.rightCols(kN) + Q.transpose() * G12.rightCols(kN));
  const Eigen::VectorXd bH = MinvJt.transpose() * Q.transpose() * G12.leftCols(kN) * tau_H;
  const Eigen::VectorXd cc = MinvJt.transpose() * (Q.transpose() * G3 - h) + dR.centroidal_bias;
  const Eigen::MatrixXd Delta = A;  // K_d = identity
  const Eigen::MatrixXd pinv =
      Delta.transpose() *
      (Delta * Delta.transpose() + 0.07 * 0.07 * Eigen::MatrixXd::Identity(6, 6)).inverse();
  const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(kN, kN) - pinv * Delta;
  const Eigen::VectorXd tau = -pinv * (cc + bH) + N * Eigen::VectorXd::Ones(kN);
  benchmark::DoNotOptimize(tau.data());
}

// Per-iteration times for the percentiles Google Benchmark does not give.
void report_percentiles(benchmark::State& state, std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<std::size_t>(q * (ns.size() - 1))]; };
  state.counters["p50_us"] = at(0.5) / 1000.0;
  state.counters["p99.9_us"] = at(0.999) / 1000.0;
  state.counters["max_us"] = ns.back() / 1000.0;
}

template <typename F>
void timed(benchmark::State& state, F&& body) {
  std::vector<double> ns;
  ns.reserve(1 << 20);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  report_percentiles(state, ns);
}

// timed(), and the means over the timed ticks of the QP's iterations and active constraints,
// from the status tick() leaves.
template <typename F>
void timed_with_qp(benchmark::State& state, const pact::firmware::TickStatus& status, F&& tick) {
  double iterations = 0.0, active = 0.0;
  long ticks = 0;
  timed(state, [&] {
    tick();
    iterations += status.qp_iterations;
    active += status.qp_active_constraints;
    ++ticks;
  });
  state.counters["qp_iterations"] = iterations / static_cast<double>(std::max(1L, ticks));
  state.counters["qp_active"] = active / static_cast<double>(std::max(1L, ticks));
}

void controller_tick(benchmark::State& state) {
  Fixture& f = fixture();
  timed(state, [&] {
    f.sensors.time_s += 0.001;
    f.controller->tick(f.sensors, f.commands, f.status);
  });
  if (f.status.faults != 0) state.SkipWithError("controller faulted");
}
BENCHMARK(controller_tick)->Repetitions(5)->DisplayAggregatesOnly(true)->MinTime(1.0);

// The tick standing, where the QP on the feet runs with the standing tasks: driven there with
// synthetic frames (onto_the_feet.hpp), 10 s of ticks, then timed further on.
struct StandingFixture {
  StandingFixture() {
    controller = std::make_unique<Controller>(pact::firmware::ControllerConfig{});
    controller->init(pact::test::seated_sensor_frame<Model>(0.0));
    pact::test::run_onto_the_feet<Model>(
        *controller, commands, status, [] {}, 80.0, k);
  }
  void tick() {
    ++k;
    controller->tick(pact::test::onto_the_feet_frame<Model>(*controller, status, k, 80.0), commands,
                     status);
  }
  std::unique_ptr<Controller> controller;
  Controller::Commands commands;
  pact::firmware::TickStatus status;
  int k = 10000;
};

void controller_tick_standing(benchmark::State& state) {
  static StandingFixture f;
  const std::uint64_t failures_before = f.controller->qp_failures();
  const int k_before = f.k;
  timed_with_qp(state, f.status, [&] { f.tick(); });
  state.counters["qp_failed_pct"] =
      100.0 * static_cast<double>(f.controller->qp_failures() - failures_before) /
      std::max(1, f.k - k_before);
  if (f.status.faults != 0) state.SkipWithError("controller faulted");
  if (f.status.state != pact::firmware::SitToStandState::kLift) state.SkipWithError("not up");
}
BENCHMARK(controller_tick_standing)->Repetitions(5)->DisplayAggregatesOnly(true)->MinTime(1.0);

#ifdef PACT_BENCH_CLOSED_LOOP
// The tick standing where the demo's closed loop stands: the demo's run on the converged plant
// (its default options) to 10 s, every frame the controller read logged. A fresh controller of
// the same configuration replays them (the tick is deterministic: it goes through the run's
// states and ends where the run did), then ticks on the run's last 2 s of frames over and
// over, their time going on. The synthetic state above is a hard case for the QP (17
// constraints active); this is its operating point (about 4).
struct ClosedLoopStandingFixture {
  ClosedLoopStandingFixture() {
    pact::demo::RunOptions o;
    o.duration_s = 10.0;
    o.keep_records = false;
    o.controller_inputs = &frames;
    pact::demo::run_sit_to_stand(o);
    controller =
        std::make_unique<Controller>(pact::demo::make_sim_experiment(o.experiment).controller);
    if (frames.empty() || !controller->init(frames.front())) return;
    for (const Controller::Sensors& s : frames) controller->tick(s, commands, status);
    time_s = frames.back().time_s;
    next = frames.size() - kLoop;
  }
  void tick() {
    Controller::Sensors& s = frames[next];
    time_s += 0.001;
    s.time_s = time_s;
    controller->tick(s, commands, status);
    if (++next == frames.size()) next = frames.size() - kLoop;
  }
  static constexpr std::size_t kLoop = 2000;
  std::vector<Controller::Sensors> frames;
  std::unique_ptr<Controller> controller;
  Controller::Commands commands;
  pact::firmware::TickStatus status;
  double time_s = 0.0;
  std::size_t next = 0;
};

void controller_tick_standing_closed_loop(benchmark::State& state) {
  static ClosedLoopStandingFixture f;
  if (f.frames.size() < 2 * ClosedLoopStandingFixture::kLoop) {
    state.SkipWithError("the closed-loop run did not start");
    return;
  }
  timed_with_qp(state, f.status, [&] { f.tick(); });
  if (f.status.faults != 0) state.SkipWithError("controller faulted");
  if (f.status.state != pact::firmware::SitToStandState::kLift) state.SkipWithError("not up");
}
BENCHMARK(controller_tick_standing_closed_loop)
    ->Repetitions(5)
    ->DisplayAggregatesOnly(true)
    ->MinTime(1.0);
#endif

void naive_dense(benchmark::State& state) {
  Fixture& f = fixture();
  timed(state, [&] {
    f.sensors.time_s += 0.001;
    f.controller->tick(f.sensors, f.commands, f.status);  // the same per-agent dynamics
    naive_tick(f);
  });
}
BENCHMARK(naive_dense)->Repetitions(5)->DisplayAggregatesOnly(true)->MinTime(1.0);

// Stack of one tick: run it on a thread whose own stack is painted, then find the deepest
// byte it overwrote.
std::size_t measure_tick_stack_bytes() {
  constexpr std::size_t kStack = 1 << 20;
  constexpr unsigned char kPaint = 0xA5;
  std::vector<unsigned char> stack(kStack, kPaint);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstack(&attr, stack.data(), kStack);
  pthread_t thread;
  auto run = [](void*) -> void* {
    Fixture& f = fixture();
    f.sensors.time_s += 0.001;
    f.controller->tick(f.sensors, f.commands, f.status);
    return nullptr;
  };
  pthread_create(&thread, &attr, run, nullptr);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
  std::size_t untouched = 0;
  while (untouched < kStack && stack[untouched] == kPaint) ++untouched;
  return kStack - untouched;  // includes the thread start-up frames (a few hundred bytes)
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  pact::bench::MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double tick = reporter.median_ns["controller_tick"];
  const double naive = reporter.median_ns["naive_dense"];
  std::printf("\nfull tick (two agents, 8 contacts, 48 rows): %.2f us median, %.2f us p99.9\n",
              tick / 1000.0, reporter.p999_us["controller_tick"]);
  std::printf("naive dense composite:                      %.2f us median, %.2f us p99.9\n",
              naive / 1000.0, reporter.p999_us["naive_dense"]);
  // naive_dense runs the tick too (for the per-agent inputs it reads), so its dense chain
  // alone costs the difference.
  std::printf("dense composite chain alone:                %.2f us (naive minus tick)\n",
              (naive - tick) / 1000.0);
  if (tick > 0) std::printf("speed-up of the tick over the naive total: %.2fx\n", naive / tick);
  std::printf("controller static memory: %zu bytes (sizeof the controller object)\n",
              sizeof(Controller));
  std::printf("stack used by one tick: %zu bytes (painted thread stack)\n",
              measure_tick_stack_bytes());
  benchmark::Shutdown();
  return 0;
}
