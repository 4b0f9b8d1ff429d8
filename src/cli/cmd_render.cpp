// glyphscan render: text to a PNG, shaped, laid out and composited through our own pipeline.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include <ft2build.h>
#include FT_BBOX_H

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text.hpp"
#include "glyphscan/text/whole_text.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    {"--text", "TEXT", "the text (for text that starts with '-'; or put it after --)"},
    {"--text-file", "FILE", "read the text from FILE (TEXT '-' reads standard input)"},
    {"--font", "PATH[:INDEX]", "font file and its face in a collection; repeat for a fallback chain (default: the bundled DejaVu Sans)"},
    {"--font-family", "NAME", "a family through fontconfig, added to the chain: \"DejaVu Sans\", \"DejaVu Sans:bold\", sans-serif, serif, monospace"},
    {"--face-index", "N", "face in a collection, with one --font (default 0)"},
    {"--no-fallback", nullptr, "no system fonts for characters the fonts given do not have (default: fontconfig's choice joins the chain)"},
    {"--variations", "AXES", "variable-font axes of the first font: \"wght=700,wdth=80\""},
    {"--named-instance", "N", "a variable font's named instance (1-based)"},
    {"--size", "PX", "pixel size (default 32)"},
    {"--pt", "N", "point size, with --dpi"},
    {"--dpi", "D", "resolution for --pt (default 96)"},
    {"--features", "LIST", "OpenType features in HarfBuzz's syntax: \"-liga,kern,+smcp\""},
    {"--script", "TAG", "ISO 15924 script (default: guessed)"},
    {"--direction", "DIR", "ltr, rtl (default: from the text) or ttb: vertical, columns from the right, CJK upright and Latin sideways", "ltr,rtl,ttb"},
    {"--height", "PX", "with --direction ttb: wrap the columns to this many pixels"},
    {"--language", "LANG", "BCP 47 language (default: HarfBuzz's)"},
    {"--width", "PX", "wrap lines to this width"},
    {"--align", "WHERE", "start (default: left, or right for a right-to-left paragraph), end, left, center or right", "start,end,left,center,right"},
    {"--line-height", "K", "line spacing as a factor of the font's (default 1)"},
    {"--tab-width", "N", "tab stops every N spaces' width (default 8)"},
    {"--margin", "M", "1 to 4 numbers, CSS order (top right bottom left), default 16"},
    {"--canvas", "WxH", "canvas size (default: the text's logical box plus the margins)"},
    {"--phases,--subpixel", "N", "sub-pixel phases per pixel for glyph origins (default 4; 1: whole pixels), as compare's --phases"},
    {"--hinting", "MODE", "none (default), light or normal", "none,light,normal"},
    {"--engine", "NAME", "ours (default), freetype (the same layout rasterized by FreeType) or truth (the exact coverage)", "ours,freetype,truth"},
    GLYPHSCAN_FREETYPE_OVERLAP_OPTION,
    GLYPHSCAN_FLATTEN_OPTIONS,
    {"--fg", "COLOR", "text colour: #rgb, #rrggbb, #rrggbbaa (default #000000)"},
    {"--bg", "COLOR", "background colour or none (default #ffffff)"},
    {"--blend", "MODE", "srgb (default: text as heavy as hb-view, pango-view and browsers draw it) or linear (linear light; lighter dark-on-light text, see --darken)", "srgb,linear"},
    {"--palette", "N", "the CPAL palette of colour (COLR) glyphs (default 0)"},
    {"--darken", nullptr, "stem darkening (FreeType's CFF curve): thin stems grown by up to 0.4 px, for linear light"},
    {"--gray", nullptr, "write an 8-bit gray PNG instead of RGBA"},
    {"--jobs", "N", "threads for compositing and PNG compression (default: all cores)"},
    {"--mode", "MODE", "gray (default: the text drawn), lcd or lcd-v (drawn for an LCD's sub-pixels, over an opaque --bg), or sdf (the whole text's signed distance field: FreeType's bytes in a PNG, or floats in a .pfm or .npy)", "gray,lcd,lcd-v,sdf"},
    {"--lcd-filter", "NAME", "with --mode lcd or lcd-v: FreeType's filter across the sub-pixels, default, light or none", "default,light,none"},
    {"--bgr", nullptr, "with --mode lcd or lcd-v: the panel's sub-pixels are blue, green, red"},
    {"--spread", "PX", "with --mode sdf: how far the field reaches either way, 2 to 32 (default 8)"},
    {"--output,-o", "FILE", "the picture to write (required): .png, .svg (each glyph a path of our outline segments), or - for PNG on standard output; with --mode sdf .png, .pfm or .npy"},
};

constexpr CommandSpec kSpec = {
    "render",
    "Renders text to a PNG: shaped by HarfBuzz (kerning, ligatures, marks, features), bidirectional lines\n"
    "ordered by FriBiDi, wrapped at Unicode line breaks, every glyph through glyphscan's own filler.",
    "glyphscan render [TEXT | -] [--text-file FILE] [--font F]... [--size PX] [--width PX] -o FILE.png",
    kOptions,
};

std::string read_stdin() {
  std::string s;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(0, buf, sizeof buf);
    if (n <= 0) break;
    s.append(buf, static_cast<std::size_t>(n));
    if (s.size() > kMaxTextBytes) throw Error("standard input is over the limit of " + std::to_string(kMaxTextBytes) + " bytes of text");
  }
  return s;
}

// The box of the ink (every glyph's outline as the text draws it, at its pen: FreeType's exact box of the
// curves, not their control points), against the canvas: a --canvas too small, or a --margin too thin for
// an accent above the ascender, cuts ink off.
void warn_ink_outside(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  std::map<std::tuple<int, unsigned, bool>, Rect> boxes;  // each distinct glyph's box, relative to its pen
  Rect ink;
  for (const PlacedGlyph& p : layout.glyphs) {
    auto [at, fresh] = boxes.try_emplace({p.font, p.glyph, p.rotated});
    if (fresh) try {
        const FT_Outline& ft = text_outline(fonts[static_cast<std::size_t>(p.font)], p.glyph, o, p.rotated);
        if (ft.n_points > 0) {
          FT_BBox b;
          FT_Outline_Get_BBox(const_cast<FT_Outline*>(&ft), &b);  // reads the outline only
          at->second = Rect{b.xMin / 64.0, -b.yMax / 64.0, b.xMax / 64.0, -b.yMin / 64.0};  // pixels, y down
        }
      } catch (const Error&) {
        // a colour bitmap or a broken glyph: no outline box (render reports the broken ones)
      }
    if (const Rect& b = at->second; !b.empty()) {
      ink.include(Vec2{p.x + b.x0, p.y + b.y0});
      ink.include(Vec2{p.x + b.x1, p.y + b.y1});
    }
  }
  warn_outside_canvas("render", "the ink's box", ink, layout.width, layout.height);
}

}  // namespace

int run_render(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const auto output = args.value("--output");
  if (!output) throw Error("an output file is required: -o FILE.png, -o FILE.svg, or -o - for PNG on standard output");
  const std::string mode = args.value("--mode").value_or("gray");
  const bool sdf = mode == "sdf", lcd = mode == "lcd" || mode == "lcd-v";
  if (!sdf && args.value("--spread")) throw Error("--spread goes with --mode sdf");
  if (!lcd && (args.value("--lcd-filter") || args.flag("--bgr"))) throw Error("--lcd-filter and --bgr go with --mode lcd or lcd-v");
  if (lcd) refuse_options(args, {"--gray", "--engine", "--darken"}, "--mode lcd or lcd-v");
  const OutputFormat format = sdf   ? output_format(*output, {OutputFormat::Png, OutputFormat::Pfm, OutputFormat::Npy})
                              : lcd ? output_format(*output, {OutputFormat::Png})
                                    : output_format(*output, {OutputFormat::Png, OutputFormat::Svg});
  const bool svg = format == OutputFormat::Svg;
  if (sdf) refuse_options(args, {"--gray", "--engine", "--flatten", "--tolerance", "--fg", "--bg", "--blend", "--darken"}, "--mode sdf");
  if (svg && args.flag("--gray")) throw Error("--gray goes with a PNG output, not SVG");
  TextOptions o;
  if (args.value("--dpi") && !args.value("--pt")) throw Error("--dpi goes with --pt (a size in points); --size is in pixels");
  if (args.value("--pt")) {
    const double pt = parse_number("--pt", *args.value("--pt"), 0.1, 10000);
    const double dpi = number_option(args, "--dpi", 96, 1, 10000);
    o.size_px = pt * dpi / 72;
    if (args.value("--size")) throw Error("give either --size or --pt, not both");
  } else {
    o.size_px = number_option(args, "--size", 32, kMinPixelSize, kMaxPixelSize);
  }
  o.features = args.value("--features").value_or("");
  o.script = args.value("--script").value_or("");
  o.direction = args.value("--direction").value_or("");
  o.language = args.value("--language").value_or("");
  if (const auto w = args.value("--width")) o.width = parse_number("--width", *w, 1, kMaxCanvasPixels);
  if (const auto h = args.value("--height")) o.height = parse_number("--height", *h, 1, kMaxCanvasPixels);
  const std::string align = args.value("--align").value_or("start");
  if (align == "center") o.align = Align::Center;
  else if (align == "right") o.align = Align::Right;
  else if (align == "left") o.align = Align::Left;
  else if (align == "end") o.align = Align::End;
  o.line_height = number_option(args, "--line-height", 1, 0.01, 100);
  o.tab_width = number_option(args, "--tab-width", 8, 0, 1000);
  if (const auto m = args.value("--margin")) {
    std::vector<double> v;
    std::istringstream in(*m);
    std::string tok;
    while (in >> tok) v.push_back(parse_number("--margin", tok, 0, 100000));
    if (v.empty() || v.size() > 4) throw Error("--margin: '" + *m + "' needs 1 to 4 numbers");
    const double top = v[0], right = v.size() > 1 ? v[1] : top, bottom = v.size() > 2 ? v[2] : top, left = v.size() > 3 ? v[3] : right;
    o.margin[0] = top;
    o.margin[1] = right;
    o.margin[2] = bottom;
    o.margin[3] = left;
  }
  if (const auto c = args.value("--canvas")) o.canvas = parse_dimensions("--canvas", *c);
  o.subpixel = static_cast<int>(integer_option(args, "--phases", 4, 1, 64));
  o.hinting = parse_hinting(args.value("--hinting").value_or("none"));
  o.engine = engine_option(args);
  if (svg && o.engine != Engine::Ours)
    throw Error(std::string("--engine ") + name_of(o.engine) + " rasterizes: it goes with a PNG output, not SVG");
  o.freetype_overlap = freetype_overlap_option(args);
  check_engine_options(args, o.engine);
  o.flattening = flattening_option(args);
  o.jobs = jobs_option(args);
  o.fg = parse_color(args.value("--fg").value_or("#000000"));
  o.bg = parse_color(args.value("--bg").value_or("#ffffff"));
  const std::string blend = args.value("--blend").value_or("srgb");
  if (blend == "linear") o.blend = Blend::Linear;
  o.darken = args.flag("--darken");
  o.palette = static_cast<int>(integer_option(args, "--palette", 0, 0, 65535));

  // The text.
  std::string bytes;
  if (const auto text = args.value("--text")) {
    if (!args.positional.empty() || args.value("--text-file")) throw Error("give the text once: TEXT, --text or --text-file");
    bytes = *text;
  } else if (const auto file = args.value("--text-file")) {
    if (!args.positional.empty()) throw Error("give the text or --text-file, not both");
    const auto data = read_file(*file, "text", kMaxTextBytes);
    bytes.assign(data.begin(), data.end());
  } else if (args.positional.size() == 1) {
    bytes = args.positional[0] == "-" ? read_stdin() : args.positional[0];
  } else if (args.positional.empty()) {
    throw Error("no text: give TEXT, '-' for standard input, or --text-file FILE");
  } else {
    throw Error("give the text as one argument (quote it)");
  }
  const Utf8Result text = decode_utf8(bytes);
  if (text.invalid_count)
    std::fprintf(stderr, "glyphscan render: warning: %zu invalid UTF-8 sequence%s replaced by U+FFFD (the first at byte %zu)\n",
                 text.invalid_count, text.invalid_count == 1 ? "" : "s", text.first_invalid_offset);
  std::u32string chars = text.text;
  // A final line end adds no line; the ones before it keep their empty lines.
  if (chars.size() >= 2 && chars[chars.size() - 2] == U'\r' && chars.back() == U'\n')
    chars.resize(chars.size() - 2);
  else if (!chars.empty() && line_end_length(chars, chars.size() - 1))
    chars.pop_back();

  // The fonts.
  std::vector<Font> fonts;
  const std::vector<std::string> specs = args.values("--font");
  if (args.value("--face-index") && specs.size() > 1) throw Error("--face-index goes with one --font; give each font as PATH:INDEX");
  // Colour-bitmap fonts (Noto Color Emoji) take part too: their glyphs are painted in colour.
  for (const std::string& spec : specs) fonts.push_back(open_font_spec(args, spec, FontNeeds::OutlinesOrColor));
  for (const std::string& family : args.values("--font-family")) {
    const auto [path, index] = find_font_family(family);
    fonts.push_back(Font::open(path, index, FontNeeds::OutlinesOrColor));
  }
  if (fonts.empty()) fonts.push_back(Font::open_default());
  apply_instance_options(args, fonts[0]);
  // Characters no font given has: the system's fonts that have them join the chain (fontconfig's choice),
  // unless --no-fallback.
  const std::vector<char32_t> without = args.flag("--no-fallback") ? characters_without_font(fonts, chars) : add_fallback_fonts(fonts, chars);

  const auto t0 = std::chrono::steady_clock::now();
  const TextLayout layout = layout_text(fonts, chars, o);
  if (layout.missing)
    std::fprintf(stderr, "glyphscan render: warning: %d character%s in no font, drawn as .notdef: %s\n", layout.missing,
                 layout.missing == 1 ? "" : "s", describe_characters(without).c_str());
  if (layout.controls)
    std::fprintf(stderr, "glyphscan render: warning: %d control character%s not drawn\n", layout.controls,
                 layout.controls == 1 ? "" : "s");
  auto warn_failed = [](const auto& drawn) {
    if (drawn.failed_glyphs)
      std::fprintf(stderr, "glyphscan render: warning: %zu glyph%s could not be drawn and became .notdef (%s)\n", drawn.failed_glyphs,
                   drawn.failed_glyphs == 1 ? "" : "s", printable(drawn.first_failure).c_str());
    if (drawn.uncolored_glyphs)
      std::fprintf(stderr, "glyphscan render: warning: %zu colour glyph%s could not be painted and %s drawn from the outline (%s)\n",
                   drawn.uncolored_glyphs, drawn.uncolored_glyphs == 1 ? "" : "s", drawn.uncolored_glyphs == 1 ? "was" : "were",
                   printable(drawn.first_uncolored).c_str());
  };
  std::size_t rasterized = 0;
  warn_ink_outside(fonts, layout, o);
  double rasterize_ms = 0, ms = 0;  // ms: layout and drawing, the writing not included
  auto elapsed = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); };
  if (sdf) {
    const DistanceField field = text_distance_field(fonts, layout, o, number_option(args, "--spread", kDefaultSpreadPx, kMinSpreadPx, kMaxSpreadPx));
    ms = elapsed();
    if (format == OutputFormat::Png)
      write_png(*output, sdf_bytes(field));
    else
      (format == OutputFormat::Pfm ? write_pfm : write_npy)(*output, field.width, field.height, field.distances);
  } else if (lcd) {
    const RgbaImage picture = text_lcd(fonts, layout, o, parse_name(kLcdFilterNames, args.value("--lcd-filter").value_or("default"), "--lcd-filter"),
                                       mode == "lcd-v", args.flag("--bgr"));
    ms = elapsed();
    write_png(*output, picture, o.jobs);
  } else if (svg) {
    const TextSvg vector = text_svg(fonts, layout, o);
    ms = elapsed();
    warn_failed(vector);
    write_text_file(*output, vector.svg);
  } else {
    const TextImage image = render_text(fonts, layout, o);
    ms = elapsed();
    warn_failed(image);
    rasterized = image.rasterized;
    rasterize_ms = image.rasterize_ms;
    // --gray: each colour's Rec. 709 luma in linear light, its alpha kept (over --bg none: gray + alpha).
    auto gray = [](Rgba c) {
      const auto l = static_cast<std::uint8_t>(std::lround(255 * linear_to_srgb(0.2126 * srgb_to_linear(c.r / 255.0) +
                                                                                0.7152 * srgb_to_linear(c.g / 255.0) +
                                                                                0.0722 * srgb_to_linear(c.b / 255.0))));
      return Rgba{l, l, l, c.a};
    };
    // The PNG takes the fewest channels that hold the colours: gray, gray+alpha, RGB or RGBA.
    if (image.color.width() > 0) {  // colour glyphs: the whole picture's pixels
      RgbaImage rgba = image.to_rgba();
      if (args.flag("--gray"))
        for (Rgba& c : rgba.pixels()) c = gray(c);
      write_png(*output, rgba, o.jobs);
    } else {  // one colour per coverage level: a look-up per pixel
      std::array<Rgba, 256> palette = image.palette;
      if (args.flag("--gray"))
        for (Rgba& c : palette) c = gray(c);
      write_png(*output, image.coverage, palette, o.jobs);
    }
  }
  std::fprintf(status_stream(*output), "%s: %dx%d, %zu line%s, %zu glyph%s (%zu rasterized in %.3f ms), %.1f ms%s\n", output->c_str(),
               layout.width, layout.height, layout.line_widths.size(), layout.line_widths.size() == 1 ? "" : "s", layout.glyphs.size(),
               layout.glyphs.size() == 1 ? "" : "s", rasterized, rasterize_ms, ms, chars.empty() ? " (empty text: a blank canvas)" : "");
  return 0;
}

}  // namespace glyphscan::cli
