#pragma once
// candump -l compatible log lines: "(seconds.micros) iface id#data" (classic) and
// "(seconds.micros) iface id##Fdata" (FD, F = flags nibble: 1 = BRS, 2 = ESI), readable by
// candump/canplayer users (`canplayer -I file`).
// CandumpWriter stamps lines in epoch time as `candump -l` does: log time = bus time + offset,
// the offset fixed by the first frame written, which carries the wall clock (CLOCK_REALTIME) at
// that moment; later frames keep their spacing in the bus's own time (test time or
// CLOCK_MONOTONIC). setFirstFrameEpoch() fixes the first stamp instead (reproducible logs).
#include <cstdint>
#include <cstdio>
#include <string>

#include <hri/protocol/can_frame.hpp>

namespace hri::bus {

std::string formatCandump(std::uint64_t time_us, const char* iface, const protocol::CanFrame& f);
// Parses one line; false (with a reason) on anything malformed.
bool parseCandump(const std::string& line, std::uint64_t& time_us, std::string& iface,
                  protocol::CanFrame& f, std::string* error = nullptr);

class CandumpWriter {
 public:
  CandumpWriter() = default;
  ~CandumpWriter();
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;
  bool open(const std::string& path);  // false if the file cannot be created
  void setFirstFrameEpoch(std::uint64_t epoch_us) {
    first_epoch_us_ = epoch_us;
    fixed_epoch_ = true;
  }
  void write(std::uint64_t time_us, const char* iface, const protocol::CanFrame& f);
  std::uint64_t lines() const { return lines_; }
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t lines_ = 0;
  bool fixed_epoch_ = false;
  bool have_offset_ = false;
  std::uint64_t first_epoch_us_ = 0;
  std::int64_t offset_us_ = 0;  // log time - bus time
};

}  // namespace hri::bus
