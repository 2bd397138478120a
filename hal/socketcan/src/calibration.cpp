#include "pact/socketcan/calibration.hpp"

#include <cmath>
#include <cstdlib>

#include "text_fields.hpp"

namespace pact::socketcan {

bool parse_calibration(std::string_view text, std::string_view file_name, const DeviceNames& names,
                       JointCalibration& out, std::string& error) {
  JointCalibration table;
  std::array<std::array<int, kMaxAgentJoints>, 2> listed_at{};  // line of each joint's entry
  int line_no = 0;
  std::string_view line;
  while (detail::next_content_line(text, line_no, line)) {
    auto fail = [&](const std::string& what) {
      error = std::string(file_name) + ":" + std::to_string(line_no) + ": " + what;
      return false;
    };
    std::string_view w[6];
    if (detail::split(line, w) != 3) return fail("expected '<robot|partner> <joint> <offset_rad>'");
    int agent = 0;
    if (w[0] == "robot") {
      agent = static_cast<int>(AgentId::kRobot);
    } else if (w[0] == "partner") {
      agent = static_cast<int>(AgentId::kPartner);
    } else {
      return fail("agent '" + std::string(w[0]) + "': expected robot or partner");
    }
    int joint = -1;
    for (int j = 0; j < names.joint_count && j < kMaxAgentJoints; ++j) {
      if (w[1] == names.joint_names[j]) joint = j;
    }
    if (joint < 0) return fail("joint '" + std::string(w[1]) + "' is not in the model");
    const std::string number(w[2]);
    char* end = nullptr;
    const double offset = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size() || !std::isfinite(offset)) {
      return fail("joint '" + std::string(w[1]) + "': offset '" + number + "' is not a number");
    }
    if (std::abs(offset) > kMaxCalibrationOffset_rad) {
      return fail("joint '" + std::string(w[1]) + "': offset " + number +
                  " rad is beyond half a turn (radians expected)");
    }
    int& first = listed_at[agent][joint];
    if (first != 0) {
      return fail("joint '" + std::string(w[1]) + "' of the " + std::string(w[0]) +
                  " listed twice (first at line " + std::to_string(first) + ")");
    }
    first = line_no;
    table.joints[agent][joint] = {true, offset};
  }
  out = table;
  return true;
}

bool load_calibration(const std::string& path, const DeviceNames& names, JointCalibration& out,
                      std::string& error) {
  std::string text;
  if (!detail::read_text_file(path, text)) {
    error = path + ": cannot open the calibration file";
    return false;
  }
  return parse_calibration(text, path, names, out, error);
}

}  // namespace pact::socketcan
