#pragma once
// Work in parallel: items 0..count-1 handed out one at a time to `jobs` threads (the calling thread waits).
// Where the system starts fewer threads (a pids or address-space limit), those it started do the work;
// where it starts none, the calling thread does it all.
// `work(i)` must write only to item i's own result. The first exception a worker throws stops the others
// from taking more items and is rethrown here. `progress(done, count)`, when given, is called from the
// calling thread every 100 ms while workers run, and once at the end (the wait ends with the last worker).
#include <cstddef>
#include <functional>

#include "glyphscan/font/font.hpp"

namespace glyphscan {

// The most threads any of these starts (and the largest --jobs the command line takes).
inline constexpr int kMaxJobs = 256;

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

// The same with per-thread state: each thread calls make_worker() once and runs what it returns on the
// items it takes (a thread's scratch buffers live in that function).
void parallel_for_workers(std::size_t count, int jobs, const std::function<std::function<void(std::size_t)>()>& make_worker,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

// The same over the glyphs of a font: each thread works on its own clone of `font` (FreeType faces are not
// shareable between threads), which `work(font, i)` receives.
void parallel_for_glyphs(const Font& font, std::size_t count, int jobs, const std::function<void(Font&, std::size_t)>& work,
                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace glyphscan
