#include <hri/protocol/crc.hpp>

namespace hri::protocol {

std::uint8_t crc8J1850Update(std::uint8_t reg, const std::uint8_t* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    reg ^= data[i];
    for (int b = 0; b < 8; ++b) {
      reg = (reg & 0x80) ? static_cast<std::uint8_t>((reg << 1) ^ 0x1D)
                         : static_cast<std::uint8_t>(reg << 1);
    }
  }
  return reg;
}

std::uint8_t crc8J1850(const std::uint8_t* data, std::size_t n) {
  return static_cast<std::uint8_t>(crc8J1850Update(0xFF, data, n) ^ 0xFF);
}

std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t n, std::uint16_t init) {
  std::uint16_t reg = init;
  for (std::size_t i = 0; i < n; ++i) {
    reg ^= static_cast<std::uint16_t>(data[i] << 8);
    for (int b = 0; b < 8; ++b) {
      reg = (reg & 0x8000) ? static_cast<std::uint16_t>((reg << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(reg << 1);
    }
  }
  return reg;
}

}  // namespace hri::protocol
