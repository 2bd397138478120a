// The joint calibration file: offsets resolve to (agent, joint); mistakes are named with file
// and line and leave the table the caller had untouched.
#include "pact/socketcan/calibration.hpp"

#include <gtest/gtest.h>

#include <string>

namespace pact::socketcan {
namespace {

constexpr const char* kJoints[] = {"l_hip_pitch", "l_knee", "l_ankle_pitch", "torso_pitch"};
const DeviceNames kNames{kJoints, 4};

TEST(Calibration, ResolvesOffsetsToAgentsAndJoints) {
  const char* text =
      "# agent joint offset_rad\n"
      "robot   l_knee       0.0123   # measured 2026-12-15\n"
      "\n"
      "partner torso_pitch -4e-3\n"
      "robot   torso_pitch  0\n";
  JointCalibration c;
  std::string error;
  ASSERT_TRUE(parse_calibration(text, "robot.calib", kNames, c, error)) << error;
  EXPECT_TRUE(c.of(AgentId::kRobot, 1).listed);
  EXPECT_DOUBLE_EQ(c.of(AgentId::kRobot, 1).offset_rad, 0.0123);
  EXPECT_TRUE(c.of(AgentId::kPartner, 3).listed);
  EXPECT_DOUBLE_EQ(c.of(AgentId::kPartner, 3).offset_rad, -0.004);
  EXPECT_TRUE(c.of(AgentId::kRobot, 3).listed) << "a zero offset listed is written";
  EXPECT_FALSE(c.of(AgentId::kRobot, 0).listed);
  EXPECT_FALSE(c.of(AgentId::kPartner, 1).listed) << "the robot's entry is not the partner's";
}

TEST(Calibration, MistakesAreNamedWithFileAndLineAndChangeNothing) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"robot l_knee\n", "robot.calib:1: expected '<robot|partner> <joint> <offset_rad>'"},
      {"robot l_knee 0.1 rad\n", "robot.calib:1: expected '<robot|partner> <joint> <offset_rad>'"},
      {"# ok\nhuman l_knee 0.1\n", "robot.calib:2: agent 'human': expected robot or partner"},
      {"robot r_knee 0.1\n", "robot.calib:1: joint 'r_knee' is not in the model"},
      {"robot l_knee 0.1deg\n", "robot.calib:1: joint 'l_knee': offset '0.1deg' is not a number"},
      {"robot l_knee nan\n", "robot.calib:1: joint 'l_knee': offset 'nan' is not a number"},
      {"robot l_knee 90\n",
       "robot.calib:1: joint 'l_knee': offset 90 rad is beyond half a turn (radians expected)"},
      {"robot l_knee 0.1\npartner l_knee 0.2\nrobot l_knee 0.3\n",
       "robot.calib:3: joint 'l_knee' of the robot listed twice (first at line 1)"},
  };
  for (const Case& k : cases) {
    JointCalibration c;
    c.joints[0][2] = {true, 0.5};  // what the caller had
    std::string error;
    EXPECT_FALSE(parse_calibration(k.text, "robot.calib", kNames, c, error)) << k.text;
    EXPECT_EQ(error, k.message);
    EXPECT_TRUE(c.of(AgentId::kRobot, 2).listed) << k.text;
    EXPECT_FALSE(c.of(AgentId::kRobot, 1).listed) << k.text;
  }
}

TEST(Calibration, AMissingFileIsNamed) {
  JointCalibration c;
  std::string error;
  EXPECT_FALSE(load_calibration("/nonexistent/robot.calib", kNames, c, error));
  EXPECT_EQ(error, "/nonexistent/robot.calib: cannot open the calibration file");
}

}  // namespace
}  // namespace pact::socketcan
