#include "candump/candump_log.hpp"

#include <cinttypes>
#include <cstring>
#include <ctime>

namespace hri::bus {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}
bool fail(std::string* e, const char* why) {
  if (e) *e = why;
  return false;
}

// Writes into a fixed buffer: no heap, so the loop may log.
int formatInto(char* out, std::size_t cap, std::uint64_t time_us, const char* iface,
               const protocol::CanFrame& f) {
  static const char* kHex = "0123456789ABCDEF";
  int n = std::snprintf(out, cap, "(%010" PRIu64 ".%06" PRIu64 ") %s ", time_us / 1000000,
                        time_us % 1000000, iface);
  if (n < 0) return 0;
  std::size_t p = static_cast<std::size_t>(n);
  auto put = [&](char c) {
    if (p + 1 < cap) out[p++] = c;
  };
  const int id_digits = f.extended ? 8 : 3;
  for (int d = id_digits - 1; d >= 0; --d) put(kHex[(f.id >> (4 * d)) & 15]);
  put('#');
  if (f.fd) {
    put('#');
    put(kHex[(f.brs ? 1 : 0)]);
  }
  for (int i = 0; i < f.len && i < protocol::kFdMaxLen; ++i) {
    put(kHex[f.data[i] >> 4]);
    put(kHex[f.data[i] & 15]);
  }
  out[p] = '\0';
  return static_cast<int>(p);
}

}  // namespace

std::string formatCandump(std::uint64_t time_us, const char* iface, const protocol::CanFrame& f) {
  char buf[256];
  formatInto(buf, sizeof buf, time_us, iface, f);
  return buf;
}

bool parseCandump(const std::string& line, std::uint64_t& time_us, std::string& iface,
                  protocol::CanFrame& f, std::string* error) {
  unsigned long long sec = 0, usec = 0;
  char ifname[32] = {0};
  char body[200] = {0};
  if (line.size() > 250) return fail(error, "line too long");
  if (std::sscanf(line.c_str(), "(%llu.%6llu) %31s %199s", &sec, &usec, ifname, body) != 4) {
    return fail(error, "expected '(seconds.micros) iface id#data'");
  }
  const char* hash = std::strchr(body, '#');
  if (hash == nullptr) return fail(error, "no '#' between id and data");
  const std::size_t id_len = static_cast<std::size_t>(hash - body);
  if (id_len != 3 && id_len != 8) return fail(error, "id must have 3 or 8 hex digits");
  protocol::CanFrame g;
  g.extended = id_len == 8;
  for (std::size_t i = 0; i < id_len; ++i) {
    const int v = hexValue(body[i]);
    if (v < 0) return fail(error, "id is not hex");
    g.id = (g.id << 4) | static_cast<std::uint32_t>(v);
  }
  if (!g.extended && g.id > 0x7FF) return fail(error, "11-bit id above 0x7FF");
  const char* d = hash + 1;
  if (*d == '#') {
    g.fd = true;
    const int flags = hexValue(d[1]);
    if (flags < 0) return fail(error, "FD flags nibble missing");
    g.brs = (flags & 1) != 0;
    d += 2;
  }
  const std::size_t hex_len = std::strlen(d);
  if (hex_len % 2 != 0) return fail(error, "odd number of data digits");
  if (hex_len / 2 > (g.fd ? protocol::kFdMaxLen : protocol::kClassicMaxLen)) {
    return fail(error, "too many data bytes");
  }
  g.len = static_cast<std::uint8_t>(hex_len / 2);
  if (!protocol::isValidLength(g.len, g.fd)) return fail(error, "invalid CAN FD length");
  for (std::size_t i = 0; i < g.len; ++i) {
    const int hi = hexValue(d[2 * i]), lo = hexValue(d[2 * i + 1]);
    if (hi < 0 || lo < 0) return fail(error, "data is not hex");
    g.data[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  time_us = sec * 1000000ull + usec;
  iface = ifname;
  f = g;
  return true;
}

CandumpWriter::~CandumpWriter() {
  if (file_) std::fclose(file_);
}

bool CandumpWriter::open(const std::string& path) {
  if (file_) std::fclose(file_);
  have_offset_ = false;
  file_ = std::fopen(path.c_str(), "w");
  return file_ != nullptr;
}

void CandumpWriter::write(std::uint64_t time_us, const char* iface, const protocol::CanFrame& f) {
  if (!file_) return;
  if (!have_offset_) {
    std::uint64_t epoch_us = first_epoch_us_;
    if (!fixed_epoch_) {
      timespec ts{};
      clock_gettime(CLOCK_REALTIME, &ts);
      epoch_us = static_cast<std::uint64_t>(ts.tv_sec) * 1000000u +
                 static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
    }
    offset_us_ = static_cast<std::int64_t>(epoch_us) - static_cast<std::int64_t>(time_us);
    have_offset_ = true;
  }
  const std::int64_t stamped = static_cast<std::int64_t>(time_us) + offset_us_;
  char buf[256];
  formatInto(buf, sizeof buf, stamped < 0 ? 0 : static_cast<std::uint64_t>(stamped), iface, f);
  std::fputs(buf, file_);
  std::fputc('\n', file_);
  ++lines_;
}

void CandumpWriter::flush() {
  if (file_) std::fflush(file_);
}

}  // namespace hri::bus
