#pragma once
// CRCs of the plan protocol (docs/protocol.md):
//  - CRC-8/SAE-J1850 per frame (poly 0x1D, init 0xFF, no reflection, xorout 0xFF;
//  check("123456789")
//    = 0x4B), the CRC of AUTOSAR E2E profile 1.
//  - CRC-16/CCITT-FALSE over a whole plan (poly 0x1021, init 0xFFFF, no reflection, xorout 0;
//    check = 0x29B1).
#include <cstddef>
#include <cstdint>

namespace hri::protocol {

std::uint8_t crc8J1850(const std::uint8_t* data, std::size_t n);
// Raw register update, for CRCs over several pieces: start at 0xFF, finish with ^ 0xFF.
std::uint8_t crc8J1850Update(std::uint8_t reg, const std::uint8_t* data, std::size_t n);
std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t n, std::uint16_t init = 0xFFFF);

}  // namespace hri::protocol
