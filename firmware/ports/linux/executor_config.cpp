#include "firmware/ports/linux/executor_config.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <hri/common/range_check.hpp>

namespace hri::firmware::linux_port {
namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// [b, e) without leading and trailing blanks.
void trim(const char*& b, const char*& e) {
  while (b < e && isBlank(*b)) ++b;
  while (e > b && isBlank(e[-1])) --e;
}

// Copies [b, e) into dst as a C string, truncated to the buffer.
template <std::size_t N>
void copySpan(const char* b, const char* e, char (&dst)[N]) {
  std::size_t n = static_cast<std::size_t>(e - b);
  if (n >= N) n = N - 1;
  std::memcpy(dst, b, n);
  dst[n] = '\0';
}

// One "key = value" line into c; false with the reason (without the line number) in why.
bool applyLine(const char* b, const char* e, ExecutorFileConfig& c, char* why, std::size_t size) {
  const char* eq = static_cast<const char*>(std::memchr(b, '=', static_cast<std::size_t>(e - b)));
  if (eq == nullptr) {
    std::snprintf(why, size, "expected 'key = value'");
    return false;
  }
  const char* kb = b;
  const char* ke = eq;
  const char* vb = eq + 1;
  const char* ve = e;
  trim(kb, ke);
  trim(vb, ve);
  char key[kMaxConfigLineChars + 1];
  char value[kMaxConfigLineChars + 1];
  copySpan(kb, ke, key);
  copySpan(vb, ve, value);
  char* end = nullptr;
  const double v = std::strtod(value, &end);
  if (value[0] == '\0' || end == nullptr || *end != '\0' || !std::isfinite(v)) {
    std::snprintf(why, size, "value of '%s' is not a finite number: '%s'", key, value);
    return false;
  }
  auto range = [&](double lo, double hi) { return hri::inRange(v, lo, hi); };
  auto fail = [&](const char* what) {
    std::snprintf(why, size, "%s", what);
    return false;
  };
  if (std::strcmp(key, "rate_hz") == 0) {
    if (!range(1, 10000)) return fail("rate_hz must be in 1..10000");
    c.rate_hz = v;
  } else if (std::strcmp(key, "velocity_scale") == 0) {
    if (!(v > 0 && v <= 1)) return fail("velocity_scale must be in (0, 1]");
    c.node.executor.velocity_scale = v;
  } else if (std::strcmp(key, "plan_timeout_ms") == 0) {
    if (!range(1, 60000)) return fail("plan_timeout_ms must be in 1..60000");
    c.node.executor.plan_timeout_us = static_cast<std::uint32_t>(v * 1000);
  } else if (std::strcmp(key, "heartbeat_consumer_ms") == 0) {
    if (!range(1, 60000)) return fail("heartbeat_consumer_ms must be in 1..60000");
    c.node.drives.heartbeat_consumer_us = static_cast<std::uint32_t>(v * 1000);
  } else if (std::strcmp(key, "first_node") == 0) {
    if (!range(1, 121) || v != std::floor(v)) return fail("first_node must be in 1..121");
    // The drives are nodes first_node..first_node+6; none may be the executor's own node.
    constexpr int kOwn = protocol::kExecutorNode;
    if (range(kOwn - kNumJoints + 1, kOwn)) {
      std::snprintf(why, size,
                    "first_node = %g: drive nodes %g..%g would include the executor's node 0x%02X "
                    "(use 1..%d or %d..121)",
                    v, v, v + kNumJoints - 1, static_cast<unsigned>(kOwn), kOwn - kNumJoints,
                    kOwn + 1);
      return false;
    }
    c.node.drives.first_node = static_cast<std::uint8_t>(v);
  } else if (std::strcmp(key, "status_period_ms") == 0) {
    if (!range(1, 10000)) return fail("status_period_ms must be in 1..10000");
    c.node.status_period_us = static_cast<std::uint32_t>(v * 1000);
  } else if (std::strcmp(key, "bus_cycle_divider") == 0) {
    if (!range(1, 100) || v != std::floor(v)) return fail("bus_cycle_divider must be 1..100");
    c.node.bus_cycle_divider = static_cast<std::uint32_t>(v);
  } else if (std::strcmp(key, "continuity_q_tol") == 0) {
    if (!(v > 0 && v < 1)) return fail("continuity_q_tol must be in (0, 1) rad");
    c.node.executor.continuity_q_tol = v;
  } else if (std::strcmp(key, "continuity_qd_tol") == 0) {
    if (!(v > 0 && v < 10)) return fail("continuity_qd_tol must be in (0, 10) rad/s");
    c.node.executor.continuity_qd_tol = v;
  } else if (std::strcmp(key, "emcy_inhibit_100us") == 0) {  // CiA 301 object 0x1015
    if (!range(0, 65535) || v != std::floor(v)) return fail("emcy_inhibit_100us must be 0..65535");
    c.node.emcy.inhibit_100us = static_cast<std::uint16_t>(v);
  } else {
    std::snprintf(why, size, "unknown key '%s'", key);
    return false;
  }
  return true;
}

}  // namespace

bool parseExecutorConfig(const char* text, ExecutorFileConfig& out, char* error,
                         std::size_t error_size) {
  ExecutorFileConfig c = out;
  char why[2 * kMaxConfigLineChars + 64];
  int n = 0;
  const char* p = text;
  while (*p != '\0') {
    ++n;
    const char* e = std::strchr(p, '\n');
    if (e == nullptr) e = p + std::strlen(p);
    const char* next = *e == '\n' ? e + 1 : e;
    if (static_cast<std::size_t>(e - p) > kMaxConfigLineChars) {
      std::snprintf(error, error_size, "line %d: longer than %zu characters", n,
                    kMaxConfigLineChars);
      return false;
    }
    const char* hash =
        static_cast<const char*>(std::memchr(p, '#', static_cast<std::size_t>(e - p)));
    if (hash != nullptr) e = hash;
    trim(p, e);
    if (p < e && !applyLine(p, e, c, why, sizeof why)) {
      std::snprintf(error, error_size, "line %d: %s", n, why);
      return false;
    }
    p = next;
  }
  out = c;
  return true;
}

bool loadExecutorConfig(const char* path, ExecutorFileConfig& out, char* error,
                        std::size_t error_size) {
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) {
    std::snprintf(error, error_size, "cannot read config file '%s'", path);
    return false;
  }
  // One byte more than allowed, to tell a full buffer from a file that is too large.
  static char text[kMaxConfigFileBytes + 2];
  const std::size_t n = std::fread(text, 1, kMaxConfigFileBytes + 1, f);
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (read_error) {
    std::snprintf(error, error_size, "cannot read config file '%s'", path);
    return false;
  }
  if (n > kMaxConfigFileBytes) {
    std::snprintf(error, error_size, "%s: larger than %zu bytes", path, kMaxConfigFileBytes);
    return false;
  }
  text[n] = '\0';
  if (std::strlen(text) != n) {
    std::snprintf(error, error_size, "%s: not a text file (NUL byte)", path);
    return false;
  }
  char why[2 * kMaxConfigLineChars + 64];
  if (!parseExecutorConfig(text, out, why, sizeof why)) {
    std::snprintf(error, error_size, "%s: %s", path, why);
    return false;
  }
  return true;
}

}  // namespace hri::firmware::linux_port
