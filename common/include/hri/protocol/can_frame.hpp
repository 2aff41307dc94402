#pragma once
// One CAN frame: classic (up to 8 data bytes) or CAN FD (up to 64). Standard 11-bit ids only in
// this project; the flag is kept for logs and SocketCAN.
#include <array>
#include <cstdint>

namespace hri::protocol {

inline constexpr std::uint8_t kClassicMaxLen = 8;
inline constexpr std::uint8_t kFdMaxLen = 64;

struct CanFrame {
  std::uint32_t id = 0;
  std::uint8_t len = 0;
  bool fd = false;
  bool brs = false;       // FD bit-rate switch
  bool extended = false;  // 29-bit id
  std::array<std::uint8_t, kFdMaxLen> data{};
};

// Valid FD data lengths: 0..8, 12, 16, 20, 24, 32, 48, 64.
bool isValidLength(std::uint8_t len, bool fd);

inline void putU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void putU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void putU64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint16_t getU16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t getU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{p[i]} << (8 * i);
  return v;
}
inline std::uint64_t getU64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{p[i]} << (8 * i);
  return v;
}

}  // namespace hri::protocol
