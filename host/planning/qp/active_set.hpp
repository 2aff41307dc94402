#pragma once
// Working/active sets: which constraints hold with equality, and on which side.
// Constraint index convention: 0..n-1 are the simple bounds on x, n..n+m-1 are the rows of A.
#include <cstdint>

namespace hri::qp {

enum class ConstraintSide : std::uint8_t { kInactive = 0, kLower, kUpper, kEquality };

struct ActiveConstraint {
  int index = -1;
  ConstraintSide side = ConstraintSide::kInactive;
};

// Read-only view of an active set (points into solver-owned or caller-owned storage).
struct ActiveSetView {
  const ActiveConstraint* items = nullptr;
  int size = 0;
  const ActiveConstraint* begin() const { return items; }
  const ActiveConstraint* end() const { return items + size; }
};

}  // namespace hri::qp
