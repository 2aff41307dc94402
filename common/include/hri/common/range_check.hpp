#pragma once
// The one range check for loaded numbers and flags: true when lo <= x <= hi. Written as a
// conjunction of '>=' and '<=' so that NaN (which fails every comparison) is never in range;
// "x < lo || x > hi" would let NaN through. Also usable in firmware (no heap, constexpr).
namespace hri {

constexpr bool inRange(double x, double lo, double hi) {
  return x >= lo && x <= hi;
}

// Largest finite double, for "positive and finite" ranges (inf is not in [lo, kFiniteMax]).
inline constexpr double kFiniteMax = 1.7976931348623157e308;

}  // namespace hri
