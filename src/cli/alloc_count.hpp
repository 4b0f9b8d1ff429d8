#pragma once
// Heap allocations made through operator new so far on the calling thread, where the executable counts
// them: glyphscan-bench replaces operator new (bench/alloc_count.cpp); the installed glyphscan does not
// (bench_plain.cpp), and its bench leaves the allocations column empty.
namespace glyphscan::cli {
bool allocations_counted();
unsigned long long allocation_count();
}
