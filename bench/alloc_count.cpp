// Counts heap allocations in glyphscan-bench (never in the installed glyphscan), so that bench can show that the
// steady-state per-glyph path allocates nothing. Replacing the global operator new is the standard hook.
// The counter is per thread: a shared atomic made allocation-heavy parallel work (lint) contend on one
// cache line and lose its whole speed-up; bench counts on its own thread.
#include <cstdlib>
#include <new>

#include "alloc_count.hpp"

namespace {
thread_local unsigned long long t_allocations = 0;
}

namespace glyphscan::cli {
bool allocations_counted() { return true; }
unsigned long long allocation_count() { return t_allocations; }
}  // namespace glyphscan::cli

void* operator new(std::size_t size) {
  ++t_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// The nothrow forms too (std::stable_sort's buffer takes one): otherwise they come from the runtime's own
// allocator and are freed by ours.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++t_allocations;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
