// Counts heap allocations in the glyphscan executable, so that `glyphscan bench` can show that the
// steady-state per-glyph path allocates nothing. Replacing the global operator new is the standard hook;
// the cost is one relaxed atomic increment per allocation.
#include <atomic>
#include <cstdlib>
#include <new>

#include "alloc_count.hpp"

namespace {
std::atomic<unsigned long long> g_allocations{0};
}

namespace glyphscan::cli {
unsigned long long allocation_count() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace glyphscan::cli

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
