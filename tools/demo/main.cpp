// pact_demo: the two-robot sit-to-stand in simulation (see tools/pact demo).
//   pact_demo [--out DIR] [--mode partner_aware|cancel|robot_only]
//             [--partner helping|passive|opposing] [--duration S] [--mass-error F] [--mass-seed N]
//             [--noise] [--delay] [--no-bar] [--no-standing-tasks] [--solver-iterations N]
//             [--compare | --robustness]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "demo_output.hpp"
#include "sit_to_stand_run.hpp"

namespace {

int usage(const char* why) {
  std::fprintf(
      why ? stderr : stdout,
      "%s%susage: pact_demo [--out DIR] [--mode partner_aware|cancel|"
      "robot_only] [--partner helping|passive|opposing] [--duration S] "
      "[--mass-error F] [--mass-seed N] [--noise] [--delay] [--no-bar] [--no-standing-tasks] "
      "[--solver-iterations N] [--compare | --robustness]\n",
      why ? "pact_demo: " : "", why ? (std::string(why) + "\n").c_str() : "");
  return why ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  pact::demo::RunOptions o;
  std::string out = "demo-output";
  bool compare = false, robustness = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      return usage(nullptr);
    } else if (a == "--out") {
      const char* v = value();
      if (!v) return usage("--out needs a folder");
      out = v;
    } else if (a == "--mode") {
      const char* v = value();
      if (!v || !pact::demo::parse_control_mode(v, o.experiment.mode)) return usage("bad --mode");
    } else if (a == "--partner") {
      const char* v = value();
      if (!v || !pact::partner::parse_partner_mode(v, o.experiment.partner))
        return usage("bad --partner");
    } else if (a == "--duration") {
      const char* v = value();
      char* end = nullptr;
      o.duration_s = v ? std::strtod(v, &end) : 0.0;
      if (!v || *end != '\0' || !(o.duration_s > 0.0)) return usage("bad --duration");
    } else if (a == "--mass-error") {
      const char* v = value();
      char* end = nullptr;
      o.experiment.robot_mass_error = v ? std::strtod(v, &end) : -1.0;
      if (!v || *end != '\0' || o.experiment.robot_mass_error < 0.0 ||
          o.experiment.robot_mass_error > 0.5) {
        return usage("bad --mass-error (a fraction, 0 to 0.5)");
      }
    } else if (a == "--mass-seed") {
      const char* v = value();
      char* end = nullptr;
      const unsigned long seed = v ? std::strtoul(v, &end, 10) : 0;
      if (!v || *end != '\0' || *v == '-' || seed > 0xffffffffUL) return usage("bad --mass-seed");
      o.experiment.robot_mass_error_seed = static_cast<unsigned>(seed);
    } else if (a == "--solver-iterations") {
      const char* v = value();
      char* end = nullptr;
      const long n = v ? std::strtol(v, &end, 10) : 0;
      if (!v || *end != '\0' || n < 1 || n > 10000)
        return usage("bad --solver-iterations (1 to 10000)");
      o.experiment.plant_solver_iterations = static_cast<int>(n);
    } else if (a == "--noise") {
      o.experiment.sensor_noise = true;
    } else if (a == "--delay") {
      o.experiment.one_tick_delay = true;
    } else if (a == "--standing-tasks") {  // the default; kept for older command lines
      o.experiment.standing_tasks = true;
    } else if (a == "--no-standing-tasks") {
      o.experiment.standing_tasks = false;
    } else if (a == "--no-bar") {
      o.experiment.bar = false;
    } else if (a == "--compare") {
      compare = true;
    } else if (a == "--robustness") {
      robustness = true;
    } else {
      return usage(("unknown argument " + a).c_str());
    }
  }
  if (compare && robustness) return usage("--compare and --robustness are two different tables");
  if (compare) return pact::demo::run_comparison(o);
  if (robustness) return pact::demo::run_robustness(o);
  return pact::demo::run_demo(o, out);
}
