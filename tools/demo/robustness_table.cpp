// `pact_demo --robustness`: the helping, partner-aware sit-to-stand over the imperfections a
// user's robot and simulator bring, so that a change to the controller is judged on all of
// them at once rather than on the nominal run.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "demo_output.hpp"

namespace pact::demo {

namespace {

struct RobustnessCase {
  std::string name;
  double mass_error = 0.0;
  unsigned mass_seed = 7;
  bool noise = false;
  bool fresh_samples = false;  // no one-tick sensor delay
  int substeps = 0;            // 0: the bench's
  bool tasks = true;           // the standing tasks
};

void print_case(const RobustnessCase& c, const RunSummary& r) {
  const char* stood = stood_label(r);
  char fell[16] = "-";
  if (r.first_fault_s >= 0.0) std::snprintf(fell, sizeof fell, "%.2f", r.first_fault_s);
  double lean_s = -1.0;
  for (const StateEntry& e : r.states) {
    if (e.state == 2) lean_s = e.time_s;
  }
  std::printf(
      "%-24s %-5s %-5s %8s %8.1f %6.1f %6.1f %9.1f %-5s %6.1f %7.2f %6.1f %6.1f\n", c.name.c_str(),
      c.tasks ? "on" : "off", stood, fell, r.final_base_tilt_rad * 180.0 / M_PI,
      r.final_torso_pitch_rad * 180.0 / M_PI, r.final_twist_rad * 180.0 / M_PI,
      1e3 * (r.final_com_height_m - r.final_com_height_ref_m), r.final_feet_only ? "yes" : "no",
      r.final_chair_force_magnitude_N, lean_s, r.pull_before_lean_N[0], r.pull_before_lean_N[1]);
  std::fflush(stdout);
}

}  // namespace

// Every case the docs' robustness claims rest on (docs/simulation.md, "The controller on the
// converged bench"): the nominal run, sensor noise, fresh samples, the plant at 2 and 4
// substeps, 5 % mass error with seeds 1-20 and seed 7 with noise, and the nominal run without
// the standing tasks.
int run_robustness(const RunOptions& base) {
  std::vector<RobustnessCase> cases;
  cases.push_back({"nominal"});
  RobustnessCase c{"sensor noise"};
  c.noise = true;
  cases.push_back(c);
  c = {"fresh samples (no delay)"};
  c.fresh_samples = true;
  cases.push_back(c);
  for (int n : {2, 4}) {
    c = {"plant at " + std::to_string(n) + " substeps"};
    c.substeps = n;
    cases.push_back(c);
  }
  for (unsigned seed = 1; seed <= 20; ++seed) {
    c = {"mass 5 % seed " + std::to_string(seed)};
    c.mass_error = 0.05;
    c.mass_seed = seed;
    cases.push_back(c);
  }
  c = {"mass 5 % seed 7 + noise"};
  c.mass_error = 0.05;
  c.noise = true;
  cases.push_back(c);
  c = {"nominal"};
  c.tasks = false;
  cases.push_back(c);

  std::printf("%-24s %-5s %-5s %8s %8s %6s %6s %9s %-5s %6s %7s %13s\n", "case", "tasks", "stood",
              "fault_at", "tilt", "torso", "twist", "CoM_err", "feet", "chair", "state2",
              "pull_L/R");
  std::printf("%-24s %-5s %-5s %8s %8s %6s %6s %9s %-5s %6s %7s %13s\n", "", "", "", "s", "deg",
              "deg", "deg", "mm", "only", "N", "s", "N");
  int stood = 0, lifted = 0, runs = 0;
  double threshold_N = 0.0, filter_s = 0.0;  // the state machine's, the same in every run
  for (const RobustnessCase& k : cases) {
    RunOptions o = base;
    o.experiment.mode = firmware::ControlMode::kPartnerAware;
    o.experiment.partner = partner::PartnerMode::kHelping;
    o.experiment.robot_mass_error = k.mass_error;
    o.experiment.robot_mass_error_seed = k.mass_seed;
    o.experiment.plant.noise.enabled = k.noise;
    if (k.fresh_samples) o.experiment.plant.one_tick_delay = false;
    if (k.substeps > 0) o.experiment.plant.solver.substeps = k.substeps;
    o.experiment.standing_tasks = k.tasks;
    o.keep_records = false;
    o.progress = false;
    const RunSummary r = run_sit_to_stand(o);
    print_case(k, r);
    ++runs;
    stood += r.stood_up ? 1 : 0;
    lifted += r.at_lift_height ? 1 : 0;
    threshold_N = r.hand_pull_threshold_N;
    filter_s = r.force_filter_time_constant_s;
  }
  char buf[32];
  std::printf(
      "stood up in %d of %d runs, at the lift height (CoM within 2 cm, no fault) in %d.\n"
      "stood: yes = on every tick of the final 2 s upright (tilt < 10 deg) on its soles alone at "
      "the lift height; lift = at "
      "the height but not upright or not on its feet alone. torso: its pitch joint (< 0: bent "
      "back; the stop is -20 deg); twist: the largest torso or hip yaw; chair: the force of "
      "any chair contact at the end (a leg against its front face).\n"
      "pull_L/R: each hand's 50 ms mean pull before state 2 (the threshold is %.1f N on %s).\n",
      stood, runs, lifted, threshold_N, threshold_basis(filter_s, buf));
  return 0;
}

}  // namespace pact::demo
