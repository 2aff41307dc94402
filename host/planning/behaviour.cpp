#include "planning/behaviour.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

namespace hri::planning {

namespace {
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

extern const char* const kBuiltinBehavioursToml;  // generated from host/config/behaviours.toml

const Behaviour* BehaviourTable::find(const std::string& id) const {
  for (const Behaviour& b : presets) {
    if (b.id == id) return &b;
  }
  return nullptr;
}

bool validateBehaviour(const Behaviour& b, std::string& error) {
  if (!(b.v_max > 0.0 && b.v_max <= 2.0)) {
    error = "v_max must be in (0, 2] m/s, got " + shortNumber(b.v_max);
    return false;
  }
  if (!(b.d_max >= 0.0 && b.d_max <= 1.0)) {  // written so that NaN fails (hri::inRange)
    error = "d_max must be in [0, 1] m, got " + shortNumber(b.d_max);
    return false;
  }
  return true;
}

std::optional<BehaviourTable> parseBehaviours(const std::string& text, const std::string& source,
                                              std::string& error) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    error = source + ": " + std::string(e.description()) + " at line " +
            std::to_string(e.source().begin.line);
    return std::nullopt;
  }
  BehaviourTable out;
  auto number = [&](auto node, const std::string& key, double& dst) {
    if (auto v = node.template value<double>()) {
      dst = *v;
      return true;
    }
    error = source + ": key '" + key + "' must be a number";
    return false;
  };
  if (!number(tbl["mapping"]["joint_speed_per_ee_speed"], "mapping.joint_speed_per_ee_speed",
              out.mapping.joint_speed_per_ee_speed) ||
      !number(tbl["mapping"]["d_safe_per_d_max"], "mapping.d_safe_per_d_max",
              out.mapping.d_safe_per_d_max)) {
    return std::nullopt;
  }
  // Both scale a safety bound (joint speed, d_safe): zero, negative, NaN or inf would remove it.
  for (const auto& [key, value, hi] :
       {std::tuple{"mapping.joint_speed_per_ee_speed", out.mapping.joint_speed_per_ee_speed,
                   kMaxJointSpeedPerEeSpeed},
        std::tuple{"mapping.d_safe_per_d_max", out.mapping.d_safe_per_d_max, kMaxDSafePerDMax}}) {
    if (!(value > 0.0 && value <= hi)) {
      error = source + ": key '" + key + "' must be in (0, " + shortNumber(hi) + "], got " +
              shortNumber(value);
      return std::nullopt;
    }
  }
  const toml::table* presets = tbl["behaviour"].as_table();
  if (presets == nullptr || presets->empty()) {
    error = source + ": no [behaviour.<id>] tables";
    return std::nullopt;
  }
  for (const auto& [key, node] : *presets) {
    Behaviour b;
    b.id = std::string(key.str());
    const std::string prefix = "behaviour." + b.id + ".";
    const toml::node_view<const toml::node> view{node};
    b.name = view["name"].value_or(b.id);
    if (!number(view["v_max"], prefix + "v_max", b.v_max) ||
        !number(view["d_max"], prefix + "d_max", b.d_max)) {
      return std::nullopt;
    }
    std::string why;
    if (!validateBehaviour(b, why)) {
      error = source + ": behaviour " + b.id + ": " + why;
      return std::nullopt;
    }
    out.presets.push_back(b);
  }
  return out;
}

const BehaviourTable& builtinBehaviours() {
  static const BehaviourTable table = [] {
    std::string error;
    auto t = parseBehaviours(kBuiltinBehavioursToml, "host/config/behaviours.toml", error);
    // The file is compiled in and covered by tests: a parse failure is a build defect.
    if (t) t->source = "built-in";
    return t ? *t : BehaviourTable{};
  }();
  return table;
}

std::optional<BehaviourTable> loadBehavioursFile(const std::string& path, std::string& error) {
  constexpr std::uintmax_t kMaxBytes = 1 << 20;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = path + ": cannot read: " + ec.message();
    return std::nullopt;
  }
  if (size > kMaxBytes) {
    error = path + ": " + std::to_string(size) + " bytes, a behaviours file has at most " +
            std::to_string(kMaxBytes);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    error = path + ": read failed";
    return std::nullopt;
  }
  auto t = parseBehaviours(text, path, error);
  if (t) t->source = path;
  return t;
}

namespace {
std::optional<BehaviourTable>& activeOverride() {
  static std::optional<BehaviourTable> table;
  return table;
}
}  // namespace

const BehaviourTable& activeBehaviours() {
  const auto& o = activeOverride();
  return o ? *o : builtinBehaviours();
}

void setActiveBehaviours(BehaviourTable table) {
  activeOverride() = std::move(table);
}

BehaviourBounds boundsFor(const Behaviour& b, const BehaviourMapping& m,
                          const JointVector& arm_velocity_limits) {
  BehaviourBounds out;
  out.joint_velocity =
      arm_velocity_limits.cwiseMin(JointVector::Constant(m.joint_speed_per_ee_speed * b.v_max));
  out.ee_speed = b.v_max;
  out.d_safe = m.d_safe_per_d_max * b.d_max;
  return out;
}

}  // namespace hri::planning
