// Allocates on purpose: the link-time heap check must report this library (a test that expects
// the check to fail), which shows that the check reads the symbols it claims to read.
#include <cstdlib>

namespace hri::test {

int* heapCanaryNew() {
  return new int(42);
}
void heapCanaryDelete(int* p) {
  delete p;
}
void* heapCanaryMalloc(unsigned n) {
  return std::malloc(n);
}

}  // namespace hri::test
