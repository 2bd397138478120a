// pact_demo: the two-robot sit-to-stand in simulation (see tools/pact demo). `--help` lists
// every option with its default, range and unit.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "demo_output.hpp"
#include "plant_study.hpp"
#include "sit_to_stand_run.hpp"

namespace {

using pact::sim::PlantConfig;
using pact::sim::Stepper;

void print_help() {
  const PlantConfig p;
  std::printf(
      "usage: pact_demo [OPTION]...\n"
      "The two-robot sit-to-stand in simulation: writes DIR/sit_to_stand.csv and prints a "
      "summary\n(tools/pact demo also draws the plots).\n\n"
      "The experiment:\n"
      "  --out DIR                 output folder (default demo-output)\n"
      "  --mode MODE               partner_aware | cancel | robot_only (default partner_aware)\n"
      "  --partner MODE            helping | passive | opposing (default helping)\n"
      "  --duration S              simulated time, s, > 0 (default 20)\n"
      "  --mass-error F            plant links' mass error against the model, fraction 0..0.5 "
      "(default 0)\n"
      "  --mass-seed N             which links are heavier, 0..4294967295 (default 7)\n"
      "  --no-bar                  no bar between the robots\n"
      "  --no-standing-tasks       the controller without its standing tasks\n"
      "The bench (defaults: the converged bench of docs/simulation.md):\n"
      "  --bench NAME              converged | unconverged: the latter is QuickStep 40, hard "
      "contacts, ideal boards, fresh samples, a partner that only moves and single force "
      "samples; the options below change either (default converged)\n"
      "  --stepper NAME            exact (dWorldStep) | quick (dWorldQuickStep) (default %s)\n"
      "  --substeps N              physics steps per 1 ms tick, 1..64 (default %d)\n"
      "  --solver-iterations N     QuickStep sweeps per step, 1..10000 (default %d)\n"
      "  --sor W                   QuickStep over-relaxation, 0..2 exclusive (default %.2g)\n"
      "  --plant-threads N         ODE islands stepped in parallel, 1..64 (default %d)\n"
      "  --contact-stiffness K     per contact point, N/m, > 0 (default %.3g)\n"
      "  --contact-damping C       per contact point, N s/m, >= 0 (default %.3g)\n"
      "  --torque-lag S            the boards' torque loop, first-order time constant, s, 0..0.1 "
      "(default %.3g)\n"
      "  --coulomb-friction T      each gearbox's Coulomb friction, N m, 0..50 (default %.3g)\n"
      "  --viscous-friction B      each gearbox's viscous friction, N m s/rad, 0..50 (default "
      "%.3g)\n"
      "  --delay TICKS             sensor age in ticks, 0 or 1 (default %d)\n"
      "  --noise                   sensor noise and bias (default off)\n"
      "Tables instead of one run:\n"
      "  --compare                 the three controller modes against each partner\n"
      "  --robustness              the helping run over mass errors and sensor noise\n"
      "  --validate                the coupled model's predictions against the plant, per "
      "state (also DIR/model_check.csv)\n"
      "  --plant-study             the plant's convergence study: this run's commands replayed "
      "into plants of other settings\n"
      "  -h, --help                this text\n",
      p.solver.stepper == Stepper::kExact ? "exact" : "quick", p.solver.substeps,
      p.solver.iterations, p.solver.sor_w, p.solver.threads, p.contact.stiffness_N_m,
      p.contact.damping_N_s_m, p.boards.torque_lag_time_constant_s, p.boards.coulomb_friction_Nm,
      p.boards.viscous_friction_Nm_s_rad, p.one_tick_delay ? 1 : 0);
}

int fail(const std::string& why) {
  std::fprintf(stderr, "pact_demo: %s (see pact_demo --help)\n", why.c_str());
  return 2;
}

bool to_double(const char* v, double lo, double hi, bool lo_open, double& out) {
  char* end = nullptr;
  const double d = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(d <= hi) || (lo_open ? !(d > lo) : !(d >= lo))) return false;
  out = d;
  return true;
}

bool to_long(const char* v, long lo, long hi, long& out) {
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || n < lo || n > hi) return false;
  out = n;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  pact::demo::RunOptions o;
  std::string out = "demo-output";
  bool compare = false, robustness = false, study = false, validate = false;
  // The bench's options apply on top of --plant's preset, wherever --plant stands.
  PlantConfig& plant = o.experiment.plant;
  bool unconverged = false;
  struct {
    bool stepper = false, substeps = false, iterations = false, sor = false, stiffness = false,
         damping = false, delay = false, noise = false, threads = false, lag = false,
         coulomb = false, viscous = false;
  } set;
  PlantConfig given;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string inline_value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0) {
      const std::size_t eq = a.find('=');
      if (eq != std::string::npos) {
        inline_value = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_inline = true;
      }
    }
    auto value = [&]() -> const char* {
      if (has_inline) return inline_value.c_str();
      return i + 1 < argc ? argv[++i] : nullptr;
    };
    const char* v = nullptr;
    double d = 0.0;
    long n = 0;
    if (a == "--help" || a == "-h") {
      print_help();
      return 0;
    } else if (a == "--out") {
      if (!(v = value()) || !*v) return fail("--out needs a folder");
      out = v;
    } else if (a == "--mode") {
      if (!(v = value()) || !pact::demo::parse_control_mode(v, o.experiment.mode))
        return fail("--mode takes partner_aware, cancel or robot_only");
    } else if (a == "--partner") {
      if (!(v = value()) || !pact::partner::parse_partner_mode(v, o.experiment.partner))
        return fail("--partner takes helping, passive or opposing");
    } else if (a == "--duration") {
      if (!(v = value()) || !to_double(v, 0.0, 1e6, true, o.duration_s))
        return fail("--duration takes seconds, > 0");
    } else if (a == "--mass-error") {
      if (!(v = value()) || !to_double(v, 0.0, 0.5, false, o.experiment.robot_mass_error))
        return fail("--mass-error takes a fraction, 0 to 0.5");
    } else if (a == "--mass-seed") {
      if (!(v = value()) || !to_long(v, 0, 0xffffffffL, n))
        return fail("--mass-seed takes an integer, 0 to 4294967295");
      o.experiment.robot_mass_error_seed = static_cast<unsigned>(n);
    } else if (a == "--bench") {
      if (!(v = value()) || (std::strcmp(v, "converged") != 0 && std::strcmp(v, "unconverged")))
        return fail("--bench takes converged or unconverged");
      unconverged = std::strcmp(v, "unconverged") == 0;
    } else if (a == "--stepper") {
      if (!(v = value()) || (std::strcmp(v, "exact") != 0 && std::strcmp(v, "quick") != 0))
        return fail("--stepper takes exact or quick");
      given.solver.stepper = std::strcmp(v, "exact") == 0 ? Stepper::kExact : Stepper::kQuick;
      set.stepper = true;
    } else if (a == "--substeps") {
      if (!(v = value()) || !to_long(v, 1, 64, n)) return fail("--substeps takes 1 to 64");
      given.solver.substeps = static_cast<int>(n);
      set.substeps = true;
    } else if (a == "--solver-iterations") {
      if (!(v = value()) || !to_long(v, 1, 10000, n))
        return fail("--solver-iterations takes 1 to 10000");
      given.solver.iterations = static_cast<int>(n);
      set.iterations = true;
    } else if (a == "--plant-threads") {
      if (!(v = value()) || !to_long(v, 1, 64, n)) return fail("--plant-threads takes 1 to 64");
      given.solver.threads = static_cast<int>(n);
      set.threads = true;
    } else if (a == "--sor") {
      if (!(v = value()) || !to_double(v, 0.0, 1.999, true, d))
        return fail("--sor takes a factor between 0 and 2");
      given.solver.sor_w = d;
      set.sor = true;
    } else if (a == "--contact-stiffness") {
      if (!(v = value()) || !to_double(v, 0.0, 1e12, true, d))
        return fail("--contact-stiffness takes N/m, > 0");
      given.contact.stiffness_N_m = d;
      set.stiffness = true;
    } else if (a == "--contact-damping") {
      if (!(v = value()) || !to_double(v, 0.0, 1e12, false, d))
        return fail("--contact-damping takes N s/m, >= 0");
      given.contact.damping_N_s_m = d;
      set.damping = true;
    } else if (a == "--torque-lag") {
      if (!(v = value()) || !to_double(v, 0.0, 0.1, false, d))
        return fail("--torque-lag takes s, 0..0.1");
      given.boards.torque_lag_time_constant_s = d;
      set.lag = true;
    } else if (a == "--coulomb-friction") {
      if (!(v = value()) || !to_double(v, 0.0, 50.0, false, d))
        return fail("--coulomb-friction takes N m, 0..50");
      given.boards.coulomb_friction_Nm = d;
      set.coulomb = true;
    } else if (a == "--viscous-friction") {
      if (!(v = value()) || !to_double(v, 0.0, 50.0, false, d))
        return fail("--viscous-friction takes N m s/rad, 0..50");
      given.boards.viscous_friction_Nm_s_rad = d;
      set.viscous = true;
    } else if (a == "--delay") {
      if (!(v = value()) || !to_long(v, 0, 1, n)) return fail("--delay takes 0 or 1 (ticks)");
      given.one_tick_delay = n == 1;
      set.delay = true;
    } else if (a == "--noise") {
      set.noise = true;
    } else if (a == "--no-standing-tasks") {
      o.experiment.standing_tasks = false;
    } else if (a == "--no-bar") {
      o.experiment.bar = false;
    } else if (a == "--compare") {
      compare = true;
    } else if (a == "--robustness") {
      robustness = true;
    } else if (a == "--plant-study") {
      study = true;
    } else if (a == "--validate") {
      validate = true;
    } else {
      return fail("unknown option '" + a + "'");
    }
    if (has_inline && v == nullptr) return fail(a + " takes no value");
  }
  if (unconverged) {
    const pact::demo::ExperimentOptions legacy = pact::demo::ExperimentOptions::unconverged_bench();
    plant = legacy.plant;
    o.experiment.partner_pull_force_N = legacy.partner_pull_force_N;
    o.experiment.force_filter_s = legacy.force_filter_s;
    o.experiment.contact_model = legacy.contact_model;
  }
  if (set.stepper) plant.solver.stepper = given.solver.stepper;
  if (set.substeps) plant.solver.substeps = given.solver.substeps;
  if (set.iterations) plant.solver.iterations = given.solver.iterations;
  if (set.sor) plant.solver.sor_w = given.solver.sor_w;
  if (set.threads) plant.solver.threads = given.solver.threads;
  if (set.stiffness) plant.contact.stiffness_N_m = given.contact.stiffness_N_m;
  if (set.damping) plant.contact.damping_N_s_m = given.contact.damping_N_s_m;
  if (set.delay) plant.one_tick_delay = given.one_tick_delay;
  if (set.lag) plant.boards.torque_lag_time_constant_s = given.boards.torque_lag_time_constant_s;
  if (set.coulomb) plant.boards.coulomb_friction_Nm = given.boards.coulomb_friction_Nm;
  if (set.viscous) plant.boards.viscous_friction_Nm_s_rad = given.boards.viscous_friction_Nm_s_rad;
  plant.noise.enabled = set.noise;
  if (compare + robustness + study + validate > 1)
    return fail("--compare, --robustness, --plant-study and --validate are different tables");
  if (validate) return pact::demo::run_validation(o, out);
  if (study) return pact::demo::run_plant_study(o);
  if (compare) return pact::demo::run_comparison(o);
  if (robustness) return pact::demo::run_robustness(o);
  return pact::demo::run_demo(o, out);
}
