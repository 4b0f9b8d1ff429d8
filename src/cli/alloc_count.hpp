#pragma once
// Heap allocations made through operator new so far in this process (see alloc_count.cpp).
namespace glyphscan::cli {
unsigned long long allocation_count();
}
