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

// "lost,over_temperature" from a hal::DeviceFault word; "none" for 0.
inline std::string device_fault_names(std::uint32_t faults) {
  static const char* const kNames[] = {
      "lost",    "over_current", "over_temperature", "over_voltage", "under_voltage",
      "encoder", "sensor",       "communication",    "watchdog",     "limit"};
  if (faults == 0) return "none";
  std::string s;
  for (int b = 0; b < 32; ++b) {
    if (!(faults & (1u << b))) continue;
    if (!s.empty()) s += ',';
    s += b < 10 ? kNames[b] : b == 31 ? "generic" : "bit" + std::to_string(b);
  }
  return s;
}

}  // namespace pact::daemon
