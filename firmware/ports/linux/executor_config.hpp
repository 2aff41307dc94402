#pragma once
// hri-executor's configuration file: "key = value" lines (a TOML subset: comments with #, no
// sections). Unknown keys and bad values are errors that name the line. No heap: the file is
// read into a fixed buffer and errors are written into the caller's buffer.
#include <cstddef>

#include "firmware/core/executor_node.hpp"

namespace hri::firmware::linux_port {

struct ExecutorFileConfig {
  double rate_hz = 250;
  ExecutorNodeConfig node{};
};

// Limits of the file: what a real configuration needs, many times over.
constexpr std::size_t kMaxConfigFileBytes = 8192;
constexpr std::size_t kMaxConfigLineChars = 255;

// Keys: rate_hz, velocity_scale, plan_timeout_ms, heartbeat_consumer_ms, first_node,
// status_period_ms, bus_cycle_divider, continuity_q_tol, continuity_qd_tol, emcy_inhibit_100us.
// On failure `out` is untouched and error[0..error_size) says what and where.
bool loadExecutorConfig(const char* path, ExecutorFileConfig& out, char* error,
                        std::size_t error_size);
bool parseExecutorConfig(const char* text, ExecutorFileConfig& out, char* error,
                         std::size_t error_size);

}  // namespace hri::firmware::linux_port
