#pragma once
// Counting hooks for heap use. Linking tests/support/allocation_counter.cpp replaces the global
// operator new/delete (all forms) and, in builds without AddressSanitizer, malloc/calloc/realloc/
// free/aligned allocation too, so Eigen's dynamic buffers are counted as well. Counting is off
// until a ScopedAllocationCounter is alive.
#include <cstddef>

namespace hri::test {

struct AllocationCount {
  std::size_t allocations = 0;  // new, new[], malloc, calloc, realloc, aligned forms
  std::size_t deallocations = 0;
  std::size_t bytes = 0;
};

// True when malloc & co. are hooked too (false under ASan, which owns malloc itself; then only
// operator new is counted and the release build of the same test is the proof for malloc).
bool mallocIsHooked();

class ScopedAllocationCounter {
 public:
  ScopedAllocationCounter();
  ~ScopedAllocationCounter();
  ScopedAllocationCounter(const ScopedAllocationCounter&) = delete;
  ScopedAllocationCounter& operator=(const ScopedAllocationCounter&) = delete;
  AllocationCount count() const;

 private:
  AllocationCount start_;
};

}  // namespace hri::test
