#include "support/allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<int> g_active{0};
std::atomic<std::size_t> g_allocs{0};
std::atomic<std::size_t> g_frees{0};
std::atomic<std::size_t> g_bytes{0};

inline void noteAlloc(std::size_t n) {
  if (g_active.load(std::memory_order_relaxed) > 0) {
    g_allocs.fetch_add(1, std::memory_order_relaxed);
    g_bytes.fetch_add(n, std::memory_order_relaxed);
  }
}
inline void noteFree(void* p) {
  if (p != nullptr && g_active.load(std::memory_order_relaxed) > 0) {
    g_frees.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace

#if defined(HRI_SANITIZED)
// ASan owns malloc: route operator new through it and count only here.
namespace {
void* rawAlloc(std::size_t n) {
  return std::malloc(n == 0 ? 1 : n);
}
void* rawAlignedAlloc(std::size_t n, std::size_t a) {
  void* p = nullptr;
  return posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, n == 0 ? 1 : n) == 0 ? p
                                                                                        : nullptr;
}
void rawFree(void* p) {
  std::free(p);
}
}  // namespace
bool hri::test::mallocIsHooked() {
  return false;
}
#else
// glibc's internal entry points let us interpose malloc & co. without dlsym.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  noteAlloc(n);
  return __libc_malloc(n);
}
void* calloc(std::size_t c, std::size_t n) {
  noteAlloc(c * n);
  return __libc_calloc(c, n);
}
void* realloc(void* p, std::size_t n) {
  noteAlloc(n);
  return __libc_realloc(p, n);
}
void free(void* p) {
  noteFree(p);
  __libc_free(p);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  noteAlloc(n);
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) {
  noteAlloc(n);
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  noteAlloc(n);
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
namespace {
void* rawAlloc(std::size_t n) {
  return __libc_malloc(n == 0 ? 1 : n);
}
void* rawAlignedAlloc(std::size_t n, std::size_t a) {
  return __libc_memalign(a, n == 0 ? 1 : n);
}
void rawFree(void* p) {
  __libc_free(p);
}
}  // namespace
bool hri::test::mallocIsHooked() {
  return true;
}
#endif

namespace {
void* countedNew(std::size_t n) {
  noteAlloc(n);
  void* p = rawAlloc(n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* countedAlignedNew(std::size_t n, std::align_val_t a) {
  noteAlloc(n);
  void* p = rawAlignedAlloc(n, static_cast<std::size_t>(a));
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void countedDelete(void* p) {
  noteFree(p);
  rawFree(p);
}
}  // namespace

void* operator new(std::size_t n) {
  return countedNew(n);
}
void* operator new[](std::size_t n) {
  return countedNew(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  noteAlloc(n);
  return rawAlloc(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  noteAlloc(n);
  return rawAlloc(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return countedAlignedNew(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return countedAlignedNew(n, a);
}
void operator delete(void* p) noexcept {
  countedDelete(p);
}
void operator delete[](void* p) noexcept {
  countedDelete(p);
}
void operator delete(void* p, std::size_t) noexcept {
  countedDelete(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  countedDelete(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  countedDelete(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  countedDelete(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  countedDelete(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  countedDelete(p);
}

namespace hri::test {

ScopedAllocationCounter::ScopedAllocationCounter() {
  start_ = {g_allocs.load(), g_frees.load(), g_bytes.load()};
  g_active.fetch_add(1);
}
ScopedAllocationCounter::~ScopedAllocationCounter() {
  g_active.fetch_sub(1);
}
AllocationCount ScopedAllocationCounter::count() const {
  return {g_allocs.load() - start_.allocations, g_frees.load() - start_.deallocations,
          g_bytes.load() - start_.bytes};
}

}  // namespace hri::test
