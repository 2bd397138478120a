// Joint encoder calibration: the offset each joint board adds to its encoder (object 0x2004),
// so that it reports the joint angle of the robot's model. A text file, one joint a line:
//   # agent  joint          offset_rad
//   robot    l_knee         0.0123
//   partner  torso_pitch   -0.0040
// A joint not listed is not written (its board keeps the offset it has). parse_calibration() is
// pure (text in, table or an error naming file, line and problem out), as parse_bus_map() is.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "pact/socketcan/bus_map.hpp"

namespace pact::socketcan {

// An offset beyond half a turn is a wrong unit or a wrong sign convention, not a calibration.
inline constexpr double kMaxCalibrationOffset_rad = 3.14159;

struct JointCalibration {
  struct Entry {
    bool listed = false;
    double offset_rad = 0.0;
  };
  std::array<std::array<Entry, kMaxAgentJoints>, 2> joints{};  // [AgentId][joint index]

  const Entry& of(AgentId agent, int joint) const {
    return joints[static_cast<int>(agent)][static_cast<std::size_t>(joint)];
  }
};

// False with `error` "<file>:<line>: ..." on an unknown agent or joint, a joint listed twice, an
// offset that is not a finite number or beyond kMaxCalibrationOffset_rad, or a malformed line.
bool parse_calibration(std::string_view text, std::string_view file_name, const DeviceNames& names,
                       JointCalibration& out, std::string& error);

// Reads `path` and parses it; false with `error` naming the file (and line) and the problem.
bool load_calibration(const std::string& path, const DeviceNames& names, JointCalibration& out,
                      std::string& error);

}  // namespace pact::socketcan
