// pactd: the firmware executable. Reads its configuration, picks the HAL backend, runs the
// fixed-rate loop until an operator's shutdown (or SIGINT/SIGTERM, or run.duration_s).
//   pactd [--config FILE] [--set key=value]... [--keys] [--help]
#include <cstdio>
#include <string>

#include "firmware_app.hpp"

namespace {

int usage(FILE* out) {
  std::fprintf(out,
               "usage: pactd [--config FILE] [--set key=value]... [--keys] [--help]\n"
               "  --config FILE    the configuration (key = value lines); defaults otherwise\n"
               "  --set key=value  one more line after the file's (may repeat)\n"
               "  --keys           list the configuration keys\n"
               "operator: connect to operator.socket and send lines: start stop reset estop "
               "shutdown status help\n");
  return out == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  pact::daemon::RuntimeConfig config;
  std::string overrides;
  std::string config_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(stdout);
    if (a == "--keys") {
      std::fputs(pact::daemon::runtime_config_keys(), stdout);
      return 0;
    }
    if ((a == "--config" || a == "--set") && i + 1 < argc) {
      (a == "--config" ? config_path : overrides) += std::string(argv[++i]) + "\n";
      continue;
    }
    std::fprintf(stderr, "pactd: unknown or incomplete argument '%s'\n", a.c_str());
    return usage(stderr);
  }
  std::string error;
  if (!config_path.empty()) {
    config_path.pop_back();
    if (!pact::daemon::load_runtime_config(config_path, config, error)) {
      std::fprintf(stderr, "pactd: %s\n", error.c_str());
      return 2;
    }
  }
  pact::daemon::ConfigError e;
  if (!pact::daemon::parse_runtime_config(overrides, "--set", config, e)) {
    std::fprintf(stderr, "pactd: %s\n", e.message.c_str());
    return 2;
  }
  if (!config.autostart && config.operator_socket.empty()) {
    std::fprintf(stderr,
                 "pactd: warning: no operator socket and no autostart: control will "
                 "never be enabled\n");
  }
  std::printf("pactd: period %.0f us, operator socket %s, log %s\n", config.period_s * 1e6,
              config.operator_socket.empty() ? "(none)" : config.operator_socket.c_str(),
              config.log_path.empty() ? "(none)" : config.log_path.c_str());
  std::fflush(stdout);
  const pact::daemon::RunReport r = pact::daemon::run_firmware(config);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "pactd: warning: %s\n", w.c_str());
  if (!r.ok) {
    std::fprintf(stderr, "pactd: %s\n", r.error.c_str());
    return 1;
  }
  std::fputs(pact::daemon::describe(r).c_str(), stdout);
  return 0;
}
