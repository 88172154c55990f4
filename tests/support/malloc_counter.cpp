// Replaces glibc's malloc family in the test binary with counting wrappers.
// Counting at malloc (not operator new) also sees Eigen's allocations.
#include "support/malloc_counter.hpp"

#include <atomic>

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer owns malloc: no counting (the allocation tests skip themselves)
namespace eom::test {
CountAllocations::CountAllocations() {}
CountAllocations::~CountAllocations() {}
std::size_t CountAllocations::count() const { return 0; }
bool allocation_counting_available() { return false; }
}  // namespace eom::test
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<std::size_t> allocations{0};
void note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}
}

namespace eom::test {

CountAllocations::CountAllocations() {
  allocations = 0;
  counting = true;
}
CountAllocations::~CountAllocations() { counting = false; }
std::size_t CountAllocations::count() const { return allocations.load(); }
bool allocation_counting_available() { return true; }

}  // namespace eom::test
#endif
