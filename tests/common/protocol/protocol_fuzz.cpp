// libFuzzer entry: every decoder on arbitrary bytes, reassembler state kept across inputs.
#include "protocol/fuzz_one_frame.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static hri::protocol::PlanReassembler r;
  // Several frames per input so that multi-frame reassembly is explored.
  // First byte: bit 0 set = give plan frames a valid CRC-8 (explores reassembly past the CRC).
  if (size == 0) return 0;
  const bool seal = data[0] & 1;
  std::size_t off = 1;
  while (off + 3 <= size) {
    const std::size_t len = 3 + (data[off + 2] & 0x7F);
    const std::size_t take = size - off < len ? size - off : len;
    hri::protocol::fuzzOneFrame(r, data + off, take, seal);
    off += take;
  }
  return 0;
}
