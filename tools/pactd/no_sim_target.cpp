// Builds without the ODE plant (PACT_WITH_SIM=OFF, e.g. the arm64 robot PC) have no
// simulated backend; the config's `backend = sim` is then refused with this message.
#include "target.hpp"

namespace pact::daemon {

std::unique_ptr<Target> make_sim_target(const daemon::RuntimeConfig&, hal::Clock&, LoopObserver*,
                                        std::string& error) {
  error = "backend 'sim' is not built into this executable (configure with PACT_WITH_SIM=ON)";
  return nullptr;
}

}  // namespace pact::daemon
