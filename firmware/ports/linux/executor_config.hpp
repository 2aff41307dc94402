#pragma once
// hri-executor's configuration file: "key = value" lines (a TOML subset: comments with #, no
// sections). Unknown keys and bad values are errors that name the line.
#include <string>

#include "core/executor_node.hpp"

namespace hri::firmware::linux_port {

struct ExecutorFileConfig {
  double rate_hz = 250;
  ExecutorNodeConfig node{};
};

// Keys: rate_hz, velocity_scale, plan_timeout_ms, heartbeat_consumer_ms, first_node,
// status_period_ms, bus_cycle_divider, continuity_q_tol, continuity_qd_tol.
bool loadExecutorConfig(const std::string& path, ExecutorFileConfig& out, std::string* error);
bool parseExecutorConfig(const std::string& text, ExecutorFileConfig& out, std::string* error);

}  // namespace hri::firmware::linux_port
