// EMCY error codes (CiA 301, by their class: the high nibble or byte) to the HAL's device fault
// bits. A node that sends pact's own fault word in the EMCY payload is taken at its word.
#pragma once

#include <cstdint>

#include "pact/hal/device_fault.hpp"

namespace pact::socketcan {

inline std::uint32_t emcy_fault_bits(std::uint16_t code, std::uint32_t fault_word) {
  if (code == 0x0000) return 0;  // error reset / no error
  if (fault_word != 0) return fault_word;
  switch (code >> 12) {
    case 0x2:
      return hal::kDeviceOverCurrent;
    case 0x3:
      return (code & 0x0F00) == 0x0200 ? hal::kDeviceUnderVoltage : hal::kDeviceOverVoltage;
    case 0x4:
      return hal::kDeviceOverTemperature;
    case 0x7:
      return (code & 0x0F00) == 0x0300 ? hal::kDeviceEncoder : hal::kDeviceSensor;
    case 0x8:
      if ((code & 0xFFF0) == 0x8250) return hal::kDeviceWatchdog;  // RPDO timeout
      return (code & 0x0F00) == 0x0600 ? hal::kDeviceLimit : hal::kDeviceCommunication;
    default:
      return hal::kDeviceGeneric;
  }
}

}  // namespace pact::socketcan
