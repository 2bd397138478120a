// The recording decoder: candump -L lines become frames (or a reason they are not), and pact
// messages read as one line each.
#include "candump_line.hpp"

#include <gtest/gtest.h>

namespace pact::cantool {
namespace {

TEST(CandumpLine, ParsesFramesAndNamesWhatIsWrong) {
  CandumpLine c;
  std::string error;
  ASSERT_TRUE(parse_candump_line("(1700000000.000100) vcan0 187#C92BEDFFB20CD6EF\n", c, error));
  EXPECT_DOUBLE_EQ(c.time_s, 1700000000.0001);
  EXPECT_EQ(c.interface, "vcan0");
  EXPECT_EQ(c.frame.id, 0x187u);
  EXPECT_EQ(c.frame.dlc, 8);
  EXPECT_EQ(c.frame.data[0], 0xC9);
  socketcan::Message m;
  ASSERT_EQ(socketcan::decode(c.frame, m), socketcan::DecodeError::kNone);
  EXPECT_EQ(describe(m), "node 7 joint state: q -1.233975 rad, dq +3.250 rad/s, tau -41.38 N m");

  ASSERT_TRUE(parse_candump_line("(0.5) can1 080#", c, error));
  EXPECT_EQ(c.frame.dlc, 0);
  ASSERT_TRUE(parse_candump_line("(0.5) can1 12345678#00", c, error));
  EXPECT_TRUE(c.extended);
  ASSERT_TRUE(parse_candump_line("(0.5) can1 185#R", c, error));
  EXPECT_TRUE(c.remote);

  EXPECT_FALSE(parse_candump_line("can0 185#00", c, error));
  EXPECT_EQ(error, "no '(time)' at the start");
  EXPECT_FALSE(parse_candump_line("(1.0) can0 18G#00", c, error));
  EXPECT_EQ(error, "the id is not hexadecimal");
  EXPECT_FALSE(parse_candump_line("(1.0) can0 185#001", c, error));
  EXPECT_EQ(error, "the data is not 0-8 hex bytes");
  EXPECT_FALSE(parse_candump_line("(1.0) can0 185##100", c, error));
  EXPECT_EQ(error, "a CAN FD frame (not used)");
}

}  // namespace
}  // namespace pact::cantool
