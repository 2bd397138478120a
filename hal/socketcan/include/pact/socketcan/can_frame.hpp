// One classic CAN frame as the protocol sees it: 11-bit identifier, 0..8 data bytes. Plain
// data; the SocketCAN bus converts to and from struct can_frame at the socket.
#pragma once

#include <array>
#include <cstdint>

namespace pact::socketcan {

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit COB-ID (extended and RTR frames are not part of the protocol)
  std::uint8_t dlc = 0;  // data length, 0..8
  std::array<std::uint8_t, 8> data{};
};

// Little-endian fields, as CANopen lays them out.
inline void put_u16(CanFrame& f, int at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v & 0xff);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
inline void put_u32(CanFrame& f, int at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xff);
}
inline void put_i16(CanFrame& f, int at, std::int16_t v) {
  put_u16(f, at, static_cast<std::uint16_t>(v));
}
inline void put_i32(CanFrame& f, int at, std::int32_t v) {
  put_u32(f, at, static_cast<std::uint32_t>(v));
}
inline std::uint16_t get_u16(const CanFrame& f, int at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}
inline std::uint32_t get_u32(const CanFrame& f, int at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(f.data[at + i]) << (8 * i);
  return v;
}
inline std::int16_t get_i16(const CanFrame& f, int at) {
  return static_cast<std::int16_t>(get_u16(f, at));
}
inline std::int32_t get_i32(const CanFrame& f, int at) {
  return static_cast<std::int32_t>(get_u32(f, at));
}

}  // namespace pact::socketcan
