// How the configuration objects' values travel in an expedited SDO's 32-bit data field
// (docs/can-protocol.md): float32 bits for gains and the torque limit (N m), signed micro-
// radians for angles. The master (node setup) and the board emulator both use these.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace pact::socketcan {

inline std::uint32_t sdo_from_f32(double v) noexcept {
  const float f = static_cast<float>(v);
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof(u));
  return u;
}

inline float sdo_to_f32(std::uint32_t bits) noexcept {
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

inline std::uint32_t sdo_from_rad(double rad) noexcept {
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(rad * 1e6)));
}

inline double sdo_to_rad(std::uint32_t raw) noexcept {
  return static_cast<std::int32_t>(raw) * 1e-6;
}

}  // namespace pact::socketcan
