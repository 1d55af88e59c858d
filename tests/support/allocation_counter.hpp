#pragma once
/// Counts every heap allocation of the test program that includes this header (it replaces the global
/// operator new), so a test can show that a hot path allocates nothing. Include it in one test file
/// per executable only: the replacement is a definition.

#include <atomic>
#include <cstdlib>
#include <new>

// GCC flags free() on memory from the (replaced) operator new once both are inlined; here they pair up.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace liftdyn::test {
/// Allocations so far in this program.
inline std::atomic<long> g_allocations{0};
}  // namespace liftdyn::test

void* operator new(std::size_t size) {
  ++liftdyn::test::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
