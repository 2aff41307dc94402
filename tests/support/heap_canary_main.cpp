// An executable that allocates on purpose (through the canary library): the heap check on a
// linked executable must report it, as it must pass on hri-executor.
#include <cstdlib>

namespace hri::test {
int* heapCanaryNew();
void heapCanaryDelete(int* p);
void* heapCanaryMalloc(unsigned n);
}  // namespace hri::test

int main() {
  int* p = hri::test::heapCanaryNew();
  const int value = *p;
  hri::test::heapCanaryDelete(p);
  std::free(hri::test::heapCanaryMalloc(16));
  return value == 42 ? 0 : 1;
}
