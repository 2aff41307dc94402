#include <hri/protocol/can_frame.hpp>

namespace hri::protocol {

bool isValidLength(std::uint8_t len, bool fd) {
  if (len <= 8) return true;
  if (!fd) return false;
  return len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 || len == 64;
}

}  // namespace hri::protocol
