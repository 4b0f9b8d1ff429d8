#include "glyphscan/font/freetype.hpp"
#include "glyphscan/text/layout.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/breaking.hpp"
#include "text/shaping.hpp"

namespace glyphscan {

namespace {

bool is_space(char32_t c) { return c == ' ' || c == '\t' || c == 0x3000 || c == 0xA0; }

// The text's canvas for `lines` lines, the widest `widest` px, refused when it cannot be a PNG. With
// `at_least`, more lines are still to come and the message says so.
// Vertical text has columns for lines: its lines' length runs down, and they stack leftwards.
std::pair<double, double> text_canvas(const TextOptions& o, double spacing, std::size_t lines, double widest, bool at_least) {
  const bool vertical = o.direction == "ttb";
  const double length = (vertical ? o.height : o.width).value_or(widest), stack = static_cast<double>(lines) * spacing;
  const double w = std::ceil((vertical ? stack : length) + o.margin[1] + o.margin[3]);
  const double h = std::ceil((vertical ? length : stack) + o.margin[0] + o.margin[2]);
  char size[64];
  std::snprintf(size, sizeof size, "%s%.0fx%.0f", at_least ? "at least " : "", w, h);
  if (!(w <= static_cast<double>(kMaxCanvasSide)) || !(h <= static_cast<double>(kMaxCanvasSide)))
    throw Error(std::string("the text's canvas, ") + size + " px, is over the limit of " + std::to_string(kMaxCanvasSide) +
                " pixels per side (libpng's limit for a PNG)");
  if (!(w * h <= static_cast<double>(kMaxCanvasPixels)))
    throw Error(std::string("the text's canvas, ") + size + " px, is over the pixel budget of " + std::to_string(kMaxCanvasPixels) + " pixels");
  return {w, h};
}

}  // namespace

TextLayout layout_text(std::vector<Font>& fonts, const std::u32string& input, const TextOptions& o) {
  if (input.size() > kMaxTextChars)
    throw Error("text has " + std::to_string(input.size()) + " characters, over the limit of " + std::to_string(kMaxTextChars) +
                " (kMaxTextChars)");
  const std::u32string text = stream_safe(input);
  if (!(o.size_px >= kMinPixelSize && o.size_px <= kMaxPixelSize))
    throw Error("text size " + std::to_string(o.size_px) + " px is out of range");
  if (!(o.line_height > 0 && o.line_height <= 100)) throw Error("--line-height must be above 0 and at most 100");
  if (o.width && !(*o.width >= 1)) throw Error("--width must be at least 1 px");
  if (o.height && !(*o.height >= 1)) throw Error("--height must be at least 1 px");
  const bool vertical = o.direction == "ttb";
  if (vertical && o.width) throw Error("--width wraps horizontal lines: vertical text (--direction ttb) wraps its columns with --height");
  if (!vertical && o.height) throw Error("--height wraps the columns of vertical text: give --direction ttb, or --width for lines");
  const std::optional<double> wrap = vertical ? o.height : o.width;  // the line length to wrap at
  Shaper shaper(fonts, o);  // also checks the options, before any thread starts
  const FT_Size_Metrics& m = fonts[0].face()->size->metrics;
  const double scale = fonts[0].bitmap_scale();  // a colour-bitmap font's metrics are its strike's
  const double ascender = m.ascender / 64.0 * scale, spacing = m.height / 64.0 * scale * o.line_height;

  // Paragraphs, from newlines: each is wrapped and shaped on its own, so long texts are shaped in parallel.
  std::vector<std::pair<std::size_t, std::size_t>> paragraphs;
  for (std::size_t p = 0;;) {
    std::size_t e = p, length = 0;
    while (e < text.size() && (length = line_end_length(text, e)) == 0) ++e;
    if (e - p > kMaxParagraphChars)
      throw Error("paragraph " + std::to_string(paragraphs.size() + 1) + " (from character " + std::to_string(p + 1) + ") has " +
                  std::to_string(e - p) + " characters, over the limit of " + std::to_string(kMaxParagraphChars) +
                  " (kMaxParagraphChars; a line end starts a new paragraph)");
    paragraphs.emplace_back(p, e);
    if (e == text.size()) break;
    p = e + length;
  }
  // Lines laid out so far, from any thread, and the widest: the canvas is refused as soon as they overflow it.
  std::atomic<std::size_t> lines_so_far{0}, paragraphs_begun{0};
  std::atomic<double> widest_so_far{0};
  if (!o.canvas) text_canvas(o, spacing, paragraphs.size(), 0, paragraphs.size() > 1);
  struct Paragraph {
    std::vector<std::vector<ShapedGlyph>> lines;
    std::vector<bool> right_to_left;  // each line's base direction
    int missing = 0, controls = 0;
  };
  std::vector<Paragraph> laid(paragraphs.size());
  auto lay_out = [&](Shaper& sh, std::size_t k) {
    const auto [p, line_end] = paragraphs[k];
    const int missing_before = sh.missing, controls_before = sh.controls;
    auto add_line = [&](std::size_t a, std::size_t b) {
      laid[k].lines.push_back(sh.shape(text, a, b, true));
      laid[k].right_to_left.push_back(sh.right_to_left);
      if (o.canvas) return;  // a canvas of the user's: the text is cut to it
      const double width = advance_sum(laid[k].lines.back());
      double widest = widest_so_far.load();
      while (width > widest && !widest_so_far.compare_exchange_weak(widest, width)) {
      }
      // Each paragraph has at least one line: the ones not begun yet count too.
      const std::size_t begun = laid[k].lines.size() == 1 ? paragraphs_begun.fetch_add(1) + 1 : paragraphs_begun.load();
      const std::size_t lines = lines_so_far.fetch_add(1) + 1;
      text_canvas(o, spacing, lines + (paragraphs.size() - std::min(begun, paragraphs.size())), std::max(width, widest), true);
    };
    if (!wrap || line_end == p) {
      add_line(p, line_end);
    } else {
      // Advance of each character (a ligature's goes to its first), from shaping the paragraph.
      const std::size_t n = line_end - p;
      std::vector<double> adv(n, 0);
      for (const ShapedGlyph& g : sh.shape(text, p, line_end, false)) adv[g.cluster - p] += g.advance;
      const std::u32string paragraph = text.substr(p, n);
      const std::vector<bool> breaks = line_break_opportunities(paragraph, o.language), graphemes = grapheme_starts(paragraph);
      std::size_t start = 0;
      while (start < n) {
        double w = 0;
        std::size_t last_break = 0, i = start;
        for (; i < n; ++i) {
          if (!is_space(text[p + i]) && w + adv[i] > *wrap && i > start) break;
          w += adv[i];
          if (breaks[i]) last_break = i + 1;
        }
        std::size_t cut = i;
        if (i < n && last_break > start) {
          cut = last_break;
        } else if (i < n) {
          // A word longer than the width breaks where it must, between grapheme clusters: back to the start
          // of the one that overflows, or past it when it alone is wider than the width.
          while (cut > start && !graphemes[cut]) --cut;
          if (cut == start)
            for (cut = i + 1; cut < n && !graphemes[cut];) ++cut;
        }
        std::size_t trimmed = cut;
        while (trimmed > start && is_space(text[p + trimmed - 1])) --trimmed;
        add_line(p + start, p + trimmed);
        start = cut;
        while (start < n && is_space(text[p + start])) ++start;  // a wrapped line does not start with spaces
      }
    }
    laid[k].missing = sh.missing - missing_before;
    laid[k].controls = sh.controls - controls_before;
  };
  if (o.jobs <= 1 || text.size() < kParallelTextChars || paragraphs.size() < 2) {
    for (std::size_t k = 0; k < paragraphs.size(); ++k) lay_out(shaper, k);
  } else {
    parallel_for_workers(paragraphs.size(), o.jobs, [&]() -> std::function<void(std::size_t)> {
      // FreeType faces (and HarfBuzz fonts on them) are not shareable between threads: each thread shapes
      // with its own clones, which keep the size and the variation coordinates.
      struct Local {
        std::vector<Font> fonts;
        std::unique_ptr<Shaper> shaper;
      };
      auto local = std::make_shared<Local>();
      for (const Font& f : fonts) local->fonts.push_back(f.clone());
      local->shaper = std::make_unique<Shaper>(local->fonts, o);
      return [local, &lay_out](std::size_t k) { lay_out(*local->shaper, k); };
    });
  }

  TextLayout layout;
  layout.line_spacing = spacing;
  std::vector<std::vector<ShapedGlyph>> shaped;
  std::vector<bool> right_to_left;
  double box = wrap.value_or(0);  // the length lines are aligned in
  for (Paragraph& para : laid) {
    layout.missing += para.missing;
    layout.controls += para.controls;
    for (std::size_t l = 0; l < para.lines.size(); ++l) {
      layout.line_widths.push_back(advance_sum(para.lines[l]));
      if (!wrap) box = std::max(box, layout.line_widths.back());
      shaped.push_back(std::move(para.lines[l]));
      right_to_left.push_back(para.right_to_left[l]);
    }
  }
  const double left = o.margin[3], top = o.margin[0];
  if (o.canvas) {
    layout.width = o.canvas->first;
    layout.height = o.canvas->second;
    if (!wrap) box = vertical ? layout.height - o.margin[0] - o.margin[2] : layout.width - o.margin[1] - o.margin[3];
  } else {
    const auto [w, h] = text_canvas(o, spacing, shaped.size(), box, false);
    layout.width = std::max(1, static_cast<int>(w));
    layout.height = std::max(1, static_cast<int>(h));
  }
  check_canvas_size(layout.width, layout.height);
  // A sideways glyph's em box (descender to ascender) is centred on its column.
  const double descender = m.descender / 64.0 * scale, column_em_centre = (ascender + descender) / 2;
  for (std::size_t l = 0; l < shaped.size(); ++l) {
    const double slack = box - layout.line_widths[l];
    if (vertical) {
      // Columns from the right; start and end are the top and the bottom.
      const double centre = layout.width - o.margin[1] - (l + 0.5) * spacing;
      const double y0 = top + (o.align == Align::Start || o.align == Align::Left ? 0 : o.align == Align::Center ? slack / 2 : slack);
      layout.line_x.push_back(y0);
      layout.line_boxes.push_back(Rect{centre - spacing / 2, y0, centre + spacing / 2, y0 + layout.line_widths[l]});
      double y = y0;
      for (const ShapedGlyph& g : shaped[l]) {
        if (g.rotated)  // turned a quarter clockwise: along the line is down, the glyph's up is right
          layout.glyphs.push_back({g.font, g.glyph, centre - column_em_centre + g.y_offset, y + g.x_offset, g.cluster, true});
        else  // HarfBuzz's vertical offsets put the glyph's horizontal origin about the column's centre line
          layout.glyphs.push_back({g.font, g.glyph, centre + g.x_offset, y - g.y_offset, g.cluster, false});
        y += g.advance;
      }
      std::vector<ShapedGlyph>().swap(shaped[l]);
      continue;
    }
    // Start and end follow the line's base direction: a right-to-left paragraph starts at the right.
    Align align = o.align;
    if (align == Align::Start) align = right_to_left[l] ? Align::Right : Align::Left;
    if (align == Align::End) align = right_to_left[l] ? Align::Left : Align::Right;
    const double x0 = left + (align == Align::Left ? 0 : align == Align::Center ? slack / 2 : slack);
    layout.line_x.push_back(x0);
    double x = x0;
    const double baseline = top + ascender + l * spacing;
    layout.line_boxes.push_back(Rect{x0, baseline - ascender, x0 + layout.line_widths[l], baseline - descender});
    for (const ShapedGlyph& g : shaped[l]) {
      layout.glyphs.push_back({g.font, g.glyph, x + g.x_offset, baseline - g.y_offset, g.cluster});
      x += g.advance;
    }
    std::vector<ShapedGlyph>().swap(shaped[l]);  // placed: its memory goes back before the next line's is needed
  }
  return layout;
}

}  // namespace glyphscan
