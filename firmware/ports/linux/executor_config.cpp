#include "ports/linux/executor_config.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hri::firmware::linux_port {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

bool parseExecutorConfig(const std::string& text, ExecutorFileConfig& out, std::string* error) {
  ExecutorFileConfig c = out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  auto fail = [&](const std::string& why) {
    if (error) *error = "line " + std::to_string(n) + ": " + why;
    return false;
  };
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) return fail("expected 'key = value'");
    const std::string key = trim(line.substr(0, eq));
    const std::string value = trim(line.substr(eq + 1));
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
      return fail("value of '" + key + "' is not a finite number: '" + value + "'");
    }
    auto positive = [&](double lo, double hi) { return v >= lo && v <= hi; };
    if (key == "rate_hz") {
      if (!positive(1, 10000)) return fail("rate_hz must be in 1..10000");
      c.rate_hz = v;
    } else if (key == "velocity_scale") {
      if (!(v > 0 && v <= 1)) return fail("velocity_scale must be in (0, 1]");
      c.node.executor.velocity_scale = v;
    } else if (key == "plan_timeout_ms") {
      if (!positive(1, 60000)) return fail("plan_timeout_ms must be in 1..60000");
      c.node.executor.plan_timeout_us = static_cast<std::uint32_t>(v * 1000);
    } else if (key == "heartbeat_consumer_ms") {
      if (!positive(1, 60000)) return fail("heartbeat_consumer_ms must be in 1..60000");
      c.node.drives.heartbeat_consumer_us = static_cast<std::uint32_t>(v * 1000);
    } else if (key == "first_node") {
      if (!positive(1, 121) || v != std::floor(v)) return fail("first_node must be in 1..121");
      c.node.drives.first_node = static_cast<std::uint8_t>(v);
    } else if (key == "status_period_ms") {
      if (!positive(1, 10000)) return fail("status_period_ms must be in 1..10000");
      c.node.status_period_us = static_cast<std::uint32_t>(v * 1000);
    } else if (key == "bus_cycle_divider") {
      if (!positive(1, 100) || v != std::floor(v)) return fail("bus_cycle_divider must be 1..100");
      c.node.bus_cycle_divider = static_cast<std::uint32_t>(v);
    } else if (key == "continuity_q_tol") {
      if (!(v > 0 && v < 1)) return fail("continuity_q_tol must be in (0, 1) rad");
      c.node.executor.continuity_q_tol = v;
    } else if (key == "continuity_qd_tol") {
      if (!(v > 0 && v < 10)) return fail("continuity_qd_tol must be in (0, 10) rad/s");
      c.node.executor.continuity_qd_tol = v;
    } else {
      return fail("unknown key '" + key + "'");
    }
  }
  out = c;
  return true;
}

bool loadExecutorConfig(const std::string& path, ExecutorFileConfig& out, std::string* error) {
  std::ifstream f(path);
  if (!f) {
    if (error) *error = "cannot read config file '" + path + "'";
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  std::string why;
  if (!parseExecutorConfig(ss.str(), out, &why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  return true;
}

}  // namespace hri::firmware::linux_port
