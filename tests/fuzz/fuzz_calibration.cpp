// libFuzzer target: any text as the joint calibration file. Whatever it accepts is finite and
// within half a turn; whatever it refuses is named with the file.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "pact/socketcan/calibration.hpp"

namespace {
constexpr const char* kJoints[] = {"l_hip_pitch", "l_knee", "l_ankle_pitch", "torso_pitch"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pact::socketcan;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  JointCalibration c;
  std::string error;
  if (!parse_calibration(text, "fuzz.calib", DeviceNames{kJoints, 4}, c, error)) {
    if (error.rfind("fuzz.calib:", 0) != 0) std::abort();
    return 0;
  }
  for (const auto& agent : c.joints) {
    for (const auto& e : agent) {
      if (!std::isfinite(e.offset_rad) || std::abs(e.offset_rad) > kMaxCalibrationOffset_rad) {
        std::abort();
      }
    }
  }
  return 0;
}
