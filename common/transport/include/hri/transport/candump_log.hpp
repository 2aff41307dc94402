#pragma once
// candump -l compatible log lines: "(seconds.micros) iface id#data" (classic) and
// "(seconds.micros) iface id##Fdata" (FD, F = flags nibble: 1 = BRS, 2 = ESI), readable by
// candump/canplayer users (`canplayer -I file`).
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
  void write(std::uint64_t time_us, const char* iface, const protocol::CanFrame& f);
  std::uint64_t lines() const { return lines_; }
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t lines_ = 0;
};

}  // namespace hri::bus
