// Names of the fault bits of tick_status.hpp, for logs, summaries and the operator's status.
#pragma once

#include <cstdint>

namespace pact::firmware {

inline constexpr int kNumFaultBits = 11;

inline const char* fault_name(int bit) noexcept {
  constexpr const char* kNames[kNumFaultBits] = {"not-initialized",
                                                 "sensor-non-finite",
                                                 "sensor-invalid",
                                                 "sensor-out-of-range",
                                                 "command-non-finite",
                                                 "estimator",
                                                 "external",
                                                 "device",
                                                 "overrun",
                                                 "stopped",
                                                 "estop"};
  return bit >= 0 && bit < kNumFaultBits ? kNames[bit] : "unknown";
}

}  // namespace pact::firmware
