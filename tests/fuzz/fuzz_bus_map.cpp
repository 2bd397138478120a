// libFuzzer target: any text as the CAN bus map, then the load check on what it accepts.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pact/socketcan/bus_map.hpp"

namespace {
constexpr const char* kJoints[] = {"l_hip_pitch", "l_knee", "l_ankle_pitch", "torso_pitch"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pact::socketcan;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static BusMap map;  // large: not on the fuzzer's stack
  BusMapError e;
  if (!parse_bus_map(text, "fuzz.conf", DeviceNames{kJoints, 4}, map, e)) {
    if (e.message.rfind("fuzz.conf:", 0) != 0) std::abort();
    return 0;
  }
  std::string error;
  check_bus_load(map, 0.001, 0.7, error);
  return 0;
}
