#pragma once
// Whole-font work in parallel: items 0..count-1 handed out one at a time to `jobs` threads, each with its
// own clone of the font (FreeType faces are not shareable between threads). `work(font, i)` must write only
// to item i's own result. `progress(done, count)` is called from the calling thread now and then.
#include <cstddef>
#include <functional>

#include "glyphscan/font.hpp"

namespace glyphscan {

void parallel_for_glyphs(const Font& font, std::size_t count, int jobs, const std::function<void(Font&, std::size_t)>& work,
                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace glyphscan
