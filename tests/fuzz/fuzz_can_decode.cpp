// libFuzzer target: any 13 bytes as a CAN frame (id, dlc, data). decode() must never crash or
// trip a sanitizer, and whatever it accepts must encode back to the same frame (the protocol's
// round trip, checked here on inputs nobody wrote by hand).
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "pact/socketcan/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pact::socketcan;
  if (size < 5) return 0;
  CanFrame f;
  std::memcpy(&f.id, data, 4);
  f.id &= 0x1FFFFFFF;
  f.dlc = data[4] & 0x0F;  // 0..15: 9..15 must be refused
  std::memcpy(f.data.data(), data + 5, size - 5 < 8 ? size - 5 : 8);
  Message m;
  if (decode(f, m) != DecodeError::kNone) return 0;
  CanFrame again;
  if (!encode(m, again)) std::abort();  // accepted but cannot be sent back: a codec bug
  if (again.id != f.id || again.dlc != f.dlc ||
      std::memcmp(again.data.data(), f.data.data(), f.dlc) != 0) {
    // Only SDO and EMCY carry every byte verbatim; other kinds may normalize, but the frame they
    // normalize to must itself be a fixed point.
    Message m2;
    CanFrame third;
    if (decode(again, m2) != DecodeError::kNone || !encode(m2, third) ||
        std::memcmp(&third.data, &again.data, 8) != 0 || third.id != again.id) {
      std::abort();
    }
  }
  return 0;
}
