// One line of a `candump -L` log, "(1700000000.123456) can0 185#0102030405060708", as a time,
// an interface and a frame; and a pact message as one readable line. Pure functions, so the
// decoder of recordings is tested like the protocol.
#pragma once

#include <string>
#include <string_view>

#include "pact/socketcan/messages.hpp"

namespace pact::cantool {

struct CandumpLine {
  double time_s = 0.0;
  std::string interface;
  socketcan::CanFrame frame;
  bool extended = false;  // an id of more than 3 hex digits (not pact's)
  bool remote = false;    // "#R"
};

// False for a line that is not a candump -L frame (with `error` saying why).
bool parse_candump_line(std::string_view line, CandumpLine& out, std::string& error);

// "node 5 joint state: q +1.234567 rad, dq +0.100 rad/s, tau -3.20 N m" and so on.
std::string describe(const socketcan::Message& m);

}  // namespace pact::cantool
