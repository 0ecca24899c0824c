// The replaced global operator new / delete of hb_allocation_tests (allocation_counter.hpp).
#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

long hb::testing::allocationCount() {
  return g_allocations.load();
}

// noinline: once inlined into callers, GCC 12 pairs malloc/free with new/delete and warns
// (-Wmismatched-new-delete) although the replacement pair is consistent.
__attribute__((noinline)) void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void operator delete(void* p) noexcept {
  std::free(p);
}
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
