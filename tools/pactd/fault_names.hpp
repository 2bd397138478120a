// "estop,stopped" from a fault word; "none" for 0.
#pragma once

#include <cstdint>
#include <string>

#include "control/fault_names.hpp"

namespace pact::daemon {

inline std::string fault_names(std::uint32_t faults) {
  if (faults == 0) return "none";
  std::string s;
  for (int b = 0; b < 32; ++b) {
    if (!(faults & (1u << b))) continue;
    if (!s.empty()) s += ',';
    s += firmware::fault_name(b);
  }
  return s;
}

}  // namespace pact::daemon
