// The bus map: devices resolve to (bus, node), mistakes are named with file and line, and the
// load calculator refuses a bus above 70 % at 1 kHz, naming it.
#include "pact/socketcan/bus_map.hpp"

#include <gtest/gtest.h>

namespace pact::socketcan {
namespace {

constexpr const char* kJoints[] = {"l_hip_pitch", "l_knee", "l_ankle_pitch", "torso_pitch"};
const DeviceNames kNames{kJoints, 4};

TEST(BusMap, ResolvesDevicesToBusesAndNodes) {
  const char* text =
      "# two buses\n"
      "bus legs can0 1000000\n"
      "bus body can1 1000000\n"
      "joint robot l_hip_pitch legs 1\n"
      "joint robot l_knee legs 0x02\n"
      "joint partner l_knee body 3\n"
      "wrench robot l_foot body 0x40\n"
      "imu robot body 0x60\n";
  BusMap map;
  BusMapError e;
  ASSERT_TRUE(parse_bus_map(text, "can.conf", kNames, map, e)) << e.message;
  ASSERT_EQ(map.bus_count, 2);
  EXPECT_EQ(map.buses[1].interface, "can1");
  ASSERT_EQ(map.device_count, 5);
  EXPECT_EQ(map.devices[1].index, 1);
  EXPECT_EQ(map.devices[1].node, 2);
  EXPECT_EQ(map.devices[2].agent, AgentId::kPartner);
  EXPECT_EQ(map.devices[3].kind, DeviceKind::kWrench);
  EXPECT_EQ(map.devices[3].index, 2);  // l_foot
  EXPECT_EQ(map.devices[4].kind, DeviceKind::kImu);
  EXPECT_EQ(map.devices[4].bus, 1);
}

TEST(BusMap, MistakesAreNamedWithFileAndLine) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"joint robot l_knee legs 1\n", "can.conf:1: bus 'legs' is not defined (above this line)"},
      {"bus legs can0 1000000\njoint robot l_kne legs 1\n",
       "can.conf:2: joint 'l_kne' is not in the model"},
      {"bus legs can0 1000000\njoint robot l_knee legs 64\n",
       "can.conf:2: joint 'l_knee': node id must be 1..63 (0x01..0x3F)"},
      {"bus legs can0 1000000\njoint robot l_knee legs 1\njoint robot l_hip_pitch legs 1\n",
       "can.conf:3: node 1 is already used on bus 'legs'"},
      {"bus legs can0 1000000\njoint robot l_knee legs 1\njoint robot l_knee legs 2\n",
       "can.conf:3: joint 'l_knee' mapped twice"},
      {"bus legs can0 2000000\n", "can.conf:1: bus 'legs': bit rate must be 10000..1000000 bit/s"},
      {"bus legs can0\n", "can.conf:1: expected 'bus <name> <interface> <bitrate_bit_s>'"},
      {"motor robot l_knee legs 1\n",
       "can.conf:1: unknown entry 'motor' (bus, joint, wrench or imu)"},
      {"bus a can0 1000000\nwrench human l_foot a 64\n",
       "can.conf:2: agent 'human': expected robot or partner"},
      {"bus a can0 1000000\nwrench robot l_toe a 64\n",
       "can.conf:2: wrench site 'l_toe': expected l_hand, r_hand, l_foot, r_foot, l_upper_leg or "
       "r_upper_leg"},
  };
  for (const Case& c : cases) {
    BusMap map;
    BusMapError e;
    EXPECT_FALSE(parse_bus_map(c.text, "can.conf", kNames, map, e)) << c.text;
    EXPECT_EQ(e.message, c.message);
  }
}

TEST(BusLoad, FrameBitsAreTheWorstCaseStuffedLengths) {
  EXPECT_EQ(frame_bits(8), 135);  // about 7.4 eight-byte frames per ms at 1 Mbit/s
  EXPECT_EQ(frame_bits(0), 55);
}

TEST(BusLoad, TwoJointsFitAtOneKilohertzAndThreeAreRefusedByName) {
  const char* two =
      "bus legs can0 1000000\n"
      "joint robot l_hip_pitch legs 1\n"
      "joint robot l_knee legs 2\n";
  BusMap map;
  BusMapError e;
  ASSERT_TRUE(parse_bus_map(two, "can.conf", kNames, map, e));
  const auto loads = bus_loads(map, 0.001);
  EXPECT_NEAR(loads[0].frames_per_tick, 5.2, 1e-9);  // 2 x (2 + 0.1) + SYNC
  EXPECT_NEAR(loads[0].load, (4.2 * 135 + 65) / 1000.0, 1e-9);
  std::string error;
  EXPECT_TRUE(check_bus_load(map, 0.001, 0.70, error)) << error;

  const std::string three = std::string(two) + "joint robot l_ankle_pitch legs 3\n";
  ASSERT_TRUE(parse_bus_map(three, "can.conf", kNames, map, e));
  EXPECT_FALSE(check_bus_load(map, 0.001, 0.70, error));
  EXPECT_EQ(error,
            "bus 'legs' (can0, 1000000 bit/s) would be 92 % loaded at 1000 Hz, above the 70 % "
            "limit: 7.3 frames (916 bits) per tick from 3 joints, 0 wrench sensors, 0 IMUs and "
            "the SYNC; move devices to another bus");
  EXPECT_TRUE(check_bus_load(map, 0.002, 0.70, error)) << "at 500 Hz three joints fit";
}

}  // namespace
}  // namespace pact::socketcan
