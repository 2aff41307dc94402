#pragma once
// CLI11 validators built on hri::inRange, for the host and hil programs (needs CLI11; not for
// firmware). CLI11's own Range/PositiveNumber/NonNegativeNumber compare with '<' and let NaN
// through; these reject NaN, infinities and text that is not a number, and the message names the
// flag (CLI11 prefixes it) and the accepted range.
#include <CLI/CLI.hpp>
#include <string>

#include "hri/common/range_check.hpp"

namespace hri::cli {

inline CLI::Validator inRange(double lo, double hi) {
  const std::string range =
      "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        if (!hri::inRange(v, lo, hi)) return "value " + text + " is not in " + range;
        return {};
      },
      "NUMBER in " + range, "hri::cli::inRange");
}

// (0, largest finite double]: NaN, zero, negatives and infinity are rejected.
inline CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        if (!(v > 0.0 && v <= hri::kFiniteMax))
          return "value " + text + " must be positive and finite";
        return {};
      },
      "POSITIVE", "hri::cli::positive");
}

inline CLI::Validator nonNegative() {
  return inRange(0.0, hri::kFiniteMax).name("hri::cli::nonNegative").description("NONNEGATIVE");
}

}  // namespace hri::cli
