#include <hri/protocol/crc.hpp>

#include <gtest/gtest.h>

namespace hri::protocol {
namespace {

const std::uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

TEST(Crc, Crc8J1850MatchesTheCatalogueCheckValue) {
  EXPECT_EQ(crc8J1850(kCheck, 9), 0x4B);
}

TEST(Crc, Crc16CcittFalseMatchesTheCatalogueCheckValue) {
  EXPECT_EQ(crc16Ccitt(kCheck, 9), 0x29B1);
}

TEST(Crc, PiecewiseCrc8EqualsOneShot) {
  const std::uint8_t reg = crc8J1850Update(crc8J1850Update(0xFF, kCheck, 4), kCheck + 4, 5);
  EXPECT_EQ(static_cast<std::uint8_t>(reg ^ 0xFF), crc8J1850(kCheck, 9));
}

TEST(Crc, EverySingleBitFlipChangesBothCrcs) {
  std::uint8_t buf[9];
  for (int bit = 0; bit < 72; ++bit) {
    std::copy(kCheck, kCheck + 9, buf);
    buf[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    EXPECT_NE(crc8J1850(buf, 9), 0x4B) << bit;
    EXPECT_NE(crc16Ccitt(buf, 9), 0x29B1) << bit;
  }
}

}  // namespace
}  // namespace hri::protocol
