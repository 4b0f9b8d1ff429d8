#pragma once
// Heap allocations made through operator new so far on the calling thread (see alloc_count.cpp).
namespace glyphscan::cli {
unsigned long long allocation_count();
}
