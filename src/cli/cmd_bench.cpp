// glyphscan bench: our convert + flatten + fill against FreeType's FT_Outline_Render on the same, already
// loaded outlines of every glyph of a font, single-threaded, per pixel size; median of interleaved runs.
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <functional>
#include <sstream>
#include <vector>

#include "args.hpp"
#include "alloc_count.hpp"
#include "commands.hpp"
#include "raster/resolve.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/overlap.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/tools/compare.hpp"
#include "peers.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    GLYPHSCAN_FONT_OPTIONS,
    {"--sizes", "LIST", "pixel sizes, comma-separated (default 8,12,16,24,32,48,64,128,256)"},
    {"--reps", "N", "interleaved repetitions per size; medians are reported, the ratio as the median of each repetition's (default 5)"},
    GLYPHSCAN_FLATTEN_OPTIONS,
    GLYPHSCAN_FREETYPE_OVERLAP_OPTION,
    {"--glyph-set", "SET", "all (default), plain (contours that do not overlap) or overlapping (our exact path; FreeType's 4x4 one with --freetype-overlap force)", "all,plain,overlapping"},
    {"--accumulate", nullptr, "the hoisted columns fill by accumulation alone, overlaps counted twice as FreeType does: the exact sweep's baseline"},
    {"--sweep", nullptr, "the hoisted columns sweep every glyph exactly, as the full path does: against the default, what deciding saves"},
    {"--simd", "WIDTH", "the resolve's vector width: avx2 (the default where the CPU has it) or baseline (SSE2), its twin", "avx2,baseline"},
    {"--json", "FILE", "also write the figures as JSON"},
    {"--engine", "NAME", "ours or freetype: time that engine alone (for valgrind --tool=callgrind; default: both)", "ours,freetype"},
    {"--peers", nullptr, "also time the other rasterizers built in (ab_glyph_rasterizer, stb_truetype, AGG, cairo) on the same outlines, "
                         "each with its error against the exact coverage and its ink"},
};

constexpr CommandSpec kSpec = {
    "bench",
    "Times every outline glyph of a font, single-threaded, per pixel size, ours against FreeType, as ns per\n"
    "glyph and the ratio ours / FreeType (the median of interleaved repetitions' own ratios).\n"
    "The headline, the full path, is what a library user pays: render_glyphs (as Python's render_many),\n"
    "which loads each glyph from the font, flattens it, fills it exactly (the sweep, which needs no\n"
    "decision on overlaps) and returns a new image, against the same loading with FreeType's\n"
    "FT_Outline_Render (what FT_Render_Glyph calls; 4x4 oversampling for glyphs flagged as overlapping, as\n"
    "it does).\n"
    "The hoisted columns time the fill alone on outlines loaded beforehand whose overlaps are known, as a\n"
    "font's own flag would tell: classified once per glyph outside the timing (the classify column is that\n"
    "decision's cost, with conversion and flattening), plain glyphs accumulated, the others swept; into a\n"
    "reused buffer, against FT_Outline_Render into a cleared one; also our heap allocations and polygon\n"
    "edges per glyph (--flatten freetype gives FreeType's own edges).",
    "glyphscan bench [--font F] [--sizes 8,12,...] [--reps N] [--peers] [--json FILE]",
    kOptions,
};

// An owned copy of a glyph's FreeType outline with its canvas.
struct LoadedGlyph {
  unsigned index = 0;
  FT_Outline outline{};
  Placement place;
  Overlap overlap = Overlap::Unknown;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// --peers at one size: glyphscan, FreeType and every peer built in, timed on the same glyphs repetition
// by repetition (each engine over all glyphs in turn), then each measured against the exact coverage on a
// sample of the glyphs: its error, and its ink against the truth's (an engine doing nothing shows as 0).
void bench_peers(const Font& font, std::vector<LoadedGlyph>& glyphs, double px, int reps, const Flattening& flattening,
                 FreeTypeOverlap ft_overlap, std::vector<std::unique_ptr<Peer>>& peers, JsonWriter& json) {
  Renderer renderer;
  Outline outline;
  GrayImage canvas;
  struct Engine {
    std::string name;
    std::function<void(LoadedGlyph&)> render;
    std::function<void(GrayImage&)> result;  // the last render's image
    std::vector<double> ns, ratios;
    DiffStats error;
  };
  std::vector<Engine> engines;
  engines.push_back({"glyphscan", [&](LoadedGlyph& g) {
                       canvas.resize(g.place.width, g.place.height);
                       render_outline(renderer, g.outline, g.place, flattening, canvas, g.overlap);
                     },
                     [&](GrayImage& out) { out = canvas; }, {}, {}, {}});
  engines.push_back({"FreeType", [&](LoadedGlyph& g) {
                       canvas.resize(g.place.width, g.place.height);
                       freetype_render(font.library(), g.outline, g.place.origin, std::nullopt, canvas, ft_overlap);
                     },
                     [&](GrayImage& out) { out = canvas; }, {}, {}, {}});
  for (auto& peer : peers)
    engines.push_back({peer->name(), [&, p = peer.get()](LoadedGlyph& g) { p->render(g.outline, g.place); },
                       [p = peer.get()](GrayImage& out) { p->result(out); }, {}, {}, {}});
  using Clock = std::chrono::steady_clock;
  const double count = static_cast<double>(std::max<std::size_t>(glyphs.size(), 1));
  for (int r = 0; r < reps; ++r) {
    for (Engine& e : engines) {
      const auto t0 = Clock::now();
      for (LoadedGlyph& g : glyphs) e.render(g);
      e.ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / count);
    }
    for (Engine& e : engines) e.ratios.push_back(e.ns.back() / engines[1].ns.back());
  }
  // The sample: every k-th glyph, about 400 of them.
  const std::size_t step = std::max<std::size_t>(1, glyphs.size() / 400);
  GrayImage truth, image;
  for (std::size_t i = 0; i < glyphs.size(); i += step) {
    LoadedGlyph& g = glyphs[i];
    convert_outline(g.outline, g.place, outline);
    truth.resize(g.place.width, g.place.height);
    render_truth(renderer, outline, truth);
    for (Engine& e : engines) {
      e.render(g);
      e.result(image);
      e.error.merge(diff_stats(image, truth));
    }
  }
  json.begin_object().field("font", font.name()).field("px", px).field("glyphs", static_cast<std::int64_t>(glyphs.size()));
  json.field("error_sample", static_cast<std::int64_t>((glyphs.size() + step - 1) / step)).key("engines").begin_array();
  for (const Engine& e : engines) {
    const double ink = e.error.ink_b > 0 ? e.error.ink_a / e.error.ink_b : 0;
    std::printf("%6s  %-26s %10.0f %10.2f %11.3f %10d %8.3f%s\n", exact_number(px).c_str(), e.name.c_str(), median(e.ns),
                median(e.ratios), e.error.mean_diff, e.error.max_diff, ink, std::abs(ink - 1) > 0.05 ? "  (ink off by more than 5%!)" : "");
    json.begin_object().field("engine", e.name).field("ns_per_glyph", median(e.ns)).field("ratio", median(e.ratios));
    json.field("mean_error", e.error.mean_diff).field("max_error", e.error.max_diff).field("ink_ratio", ink).end_object();
  }
  json.end_array().end_object();
  std::fflush(stdout);
}

}  // namespace

int run_bench(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const std::vector<double> sizes =
      parse_number_list("--sizes", args.value("--sizes").value_or("8,12,16,24,32,48,64,128,256"), kMinPixelSize, kMaxPixelSize);
  const int reps = static_cast<int>(integer_option(args, "--reps", 5, 1, 1000));
  const Flattening flattening = flattening_option(args);
  const Hinting hinting = parse_hinting(args.value("--hinting").value_or("none"));
  Font font = open_font_option(args);

  const std::optional<Engine> alone = args.value("--engine") ? std::optional(engine_option(args)) : std::nullopt;
  const bool run_ours = alone != Engine::FreeType, run_ft = alone != Engine::Ours;
  const FreeTypeOverlap ft_overlap = freetype_overlap_option(args);
  const std::string glyph_set = args.value("--glyph-set").value_or("all");
  if (args.flag("--accumulate") && args.flag("--sweep")) throw Error("--accumulate and --sweep are two ways to fill the hoisted columns: give one");
  // How the hoisted columns fill, named once for the header, the timing and the JSON.
  enum class HoistedFill { OverlapsKnown, Accumulate, Sweep };
  const HoistedFill hoisted = args.flag("--accumulate") ? HoistedFill::Accumulate : args.flag("--sweep") ? HoistedFill::Sweep : HoistedFill::OverlapsKnown;
  const std::string simd = args.value("--simd").value_or(widest_resolve_path() == ResolvePath::Avx2 ? "avx2" : "baseline");
  if (simd == "avx2" && widest_resolve_path() != ResolvePath::Avx2) throw Error("--simd: avx2 is not available on this CPU or in this build");
  set_resolve_path(simd == "avx2" ? ResolvePath::Avx2 : ResolvePath::Baseline);
  using Clock = std::chrono::steady_clock;
  std::printf("font %s (%s), %d glyphs, %d reps, flattening %s, resolve %s, FreeType overlap %s%s%s\n", printable(font.name()).c_str(),
              font.instance_label().c_str(), font.num_glyphs(), reps, describe(flattening).c_str(), simd.c_str(), name_of(ft_overlap),
              glyph_set == "all" ? "" : (", " + glyph_set + " glyphs only").c_str(), hoisted == HoistedFill::Accumulate ? ", ours by accumulation alone" : hoisted == HoistedFill::Sweep ? ", ours swept exactly" : "");
  std::vector<std::unique_ptr<Peer>> peers;
  if (args.flag("--peers")) {
    if (alone) throw Error("--peers times every engine: --engine cannot be given with it");
    peers = make_peers();
    for (const MissingPeer& m : missing_peers()) std::printf("not built in: %s (%s)\n", m.name.c_str(), m.why.c_str());
    std::printf("%6s  %-26s %10s %10s %11s %10s %8s\n", "px", "engine", "ns/glyph", "x FreeType", "mean error", "max error", "ink");
  } else {
    std::printf("%6s %8s %8s | %-30s | %-40s |\n", "", "", "", "full path (what a user pays)", "overlaps known (the fill alone)");
    std::printf("%6s %8s %8s | %10s %10s %7s | %10s %10s %7s %9s | %12s %11s\n", "px", "glyphs", "overlap", "ours ns", "FT ns", "ratio",
                "ours ns", "FT ns", "ratio", "classify", "allocs/glyph", "edges/glyph");
  }
  JsonWriter json;
  json.begin_array();
  for (std::size_t si = 0; si < sizes.size(); ++si) {
    font.set_pixel_size(sizes[si]);
    std::vector<LoadedGlyph> glyphs;
    for (int g = 0; g < font.num_glyphs(); ++g) {
      FT_Outline* src = nullptr;
      try {
        src = &font.load_outline(static_cast<unsigned>(g), hinting);
      } catch (const Error&) {
        continue;  // a glyph FreeType cannot load is left out of both timings
      }
      if (src->n_points == 0) continue;
      LoadedGlyph lg;
      lg.index = static_cast<unsigned>(g);
      FT_Outline_New(font.library(), static_cast<FT_UInt>(src->n_points), src->n_contours, &lg.outline);
      FT_Outline_Copy(src, &lg.outline);
      lg.place = fit_canvas(lg.outline, 0);
      glyphs.push_back(lg);
    }
    Polygons polygons;
    OverlapClassifier classifier;
    // The overlap classification, once per glyph (as a font's own flag would be), timed on its own.
    const auto c0 = Clock::now();
    for (LoadedGlyph& g : glyphs) {
      flatten_outline(g.outline, g.place, flattening, polygons);
      g.overlap = classifier.classify(polygons);
    }
    const double classify_ns =
        std::chrono::duration<double, std::nano>(Clock::now() - c0).count() / std::max<std::size_t>(glyphs.size(), 1);
    const std::size_t overlapping = static_cast<std::size_t>(
        std::count_if(glyphs.begin(), glyphs.end(), [](const LoadedGlyph& g) { return g.overlap != Overlap::None; }));
    if (glyph_set != "all")
      std::erase_if(glyphs, [&](LoadedGlyph& g) {
        if ((g.overlap != Overlap::None) == (glyph_set == "overlapping")) return false;
        FT_Outline_Done(font.library(), &g.outline);
        return true;
      });
    if (!peers.empty() || args.flag("--peers")) {
      bench_peers(font, glyphs, sizes[si], reps, flattening, ft_overlap, peers, json);
      for (LoadedGlyph& g : glyphs) FT_Outline_Done(font.library(), &g.outline);
      continue;
    }
    Renderer renderer;
    GrayImage canvas;
    std::vector<unsigned> indices;
    for (const LoadedGlyph& g : glyphs) indices.push_back(g.index);
    GlyphOptions options;
    options.flattening = flattening;
    options.hinting = hinting;
    options.freetype_overlap = ft_overlap;
    // Each repetition times, in turn: the full path, ours then FreeType's (render_glyphs: loading, the
    // exact fill, a new image each, as render_many pays for them), then the hoisted fill, ours then
    // FreeType's, on the outlines loaded above with their overlaps known beforehand.
    std::vector<double> full_ours_ns, full_ft_ns, full_ratios, ours_ns, ft_ns, ratios;
    const double glyph_count = static_cast<double>(std::max<std::size_t>(glyphs.size(), 1));  // per-glyph divisor
    auto per_glyph = [&](Clock::time_point from, Clock::time_point to) {
      return std::chrono::duration<double, std::nano>(to - from).count() / glyph_count;
    };
    unsigned long long steady_allocations = 0;
    for (int r = 0; r < reps; ++r) {
      const auto f0 = Clock::now();
      options.engine = Engine::Ours;
      if (run_ours) render_glyphs(font, indices, sizes[si], options);
      const auto f1 = Clock::now();
      options.engine = Engine::FreeType;
      if (run_ft) render_glyphs(font, indices, sizes[si], options);
      const auto f2 = Clock::now();
      const unsigned long long allocations_before = allocation_count();
      if (run_ours)
        for (LoadedGlyph& g : glyphs) {
          canvas.resize(g.place.width, g.place.height);  // the renderer writes every pixel: no clearing
          render_outline(renderer, g.outline, g.place, flattening, canvas,
                         hoisted == HoistedFill::Accumulate ? Overlap::None : hoisted == HoistedFill::Sweep ? Overlap::Unknown : g.overlap);
        }
      const auto t1 = Clock::now();
      // The first repetition warms the reused buffers; allocations after it are per-glyph costs.
      if (r == reps - 1) steady_allocations = allocation_count() - allocations_before;
      if (run_ft)
        for (LoadedGlyph& g : glyphs) {
          canvas.resize(g.place.width, g.place.height);  // freetype_render clears it: the one clear FreeType needs
          freetype_render(font.library(), g.outline, g.place.origin, std::nullopt, canvas, ft_overlap);
        }
      const auto t2 = Clock::now();
      full_ours_ns.push_back(per_glyph(f0, f1));
      full_ft_ns.push_back(per_glyph(f1, f2));
      full_ratios.push_back(full_ours_ns.back() / full_ft_ns.back());
      ours_ns.push_back(per_glyph(f2, t1));
      ft_ns.push_back(per_glyph(t1, t2));
      ratios.push_back(ours_ns.back() / ft_ns.back());
    }
    // The polygon edges our filler walks (each closed polygon has as many edges as vertices), outside the
    // timing: with --flatten freetype they are FreeType's own, so the two rules' work can be compared.
    std::size_t edges = 0;
    for (LoadedGlyph& g : glyphs) {
      flatten_outline(g.outline, g.place, flattening, polygons);
      edges += polygons.points.size();
    }
    for (LoadedGlyph& g : glyphs) FT_Outline_Done(font.library(), &g.outline);
    // A ratio is the median of each repetition's own ratio: the two halves of a repetition run
    // milliseconds apart, so a machine that speeds up or slows down between repetitions moves both.
    // An engine not timed has no time: NaN, printed as "-" and written as null (the loop's empty half is noise).
    auto times = [&](const std::vector<double>& v, bool timed) { return timed ? median(v) : NAN; };
    const double full_ours = times(full_ours_ns, run_ours), full_ft = times(full_ft_ns, run_ft), full_ratio = times(full_ratios, run_ours && run_ft);
    const double ours = times(ours_ns, run_ours), ft = times(ft_ns, run_ft), ratio = times(ratios, run_ours && run_ft);
    const double allocs = reps > 1 && allocations_counted() ? static_cast<double>(steady_allocations) / glyph_count : NAN;
    const double edges_per_glyph = static_cast<double>(edges) / glyph_count;
    auto cell = [](double v, int decimals) {
      char b[32];
      if (std::isnan(v)) return std::string("-");
      std::snprintf(b, sizeof b, "%.*f", decimals, v);
      return std::string(b);
    };
    const std::size_t overlapping_shown = glyph_set == "all" ? overlapping : glyph_set == "overlapping" ? glyphs.size() : 0;
    std::printf("%6s %8zu %8zu | %10s %10s %7s | %10s %10s %7s %9.0f | %12s %11.1f\n", exact_number(sizes[si]).c_str(), glyphs.size(),
                overlapping_shown, cell(full_ours, 0).c_str(), cell(full_ft, 0).c_str(), cell(full_ratio, 2).c_str(), cell(ours, 0).c_str(),
                cell(ft, 0).c_str(), cell(ratio, 2).c_str(), classify_ns, cell(allocs, 3).c_str(), edges_per_glyph);
    std::fflush(stdout);
    json.begin_object().field("font", font.name()).field("px", sizes[si]).field("glyphs", static_cast<std::int64_t>(glyphs.size()));
    json.field("ours_ns_per_glyph", full_ours).field("freetype_ns_per_glyph", full_ft).field("ratio", full_ratio);
    json.field("hoisted_ours_ns_per_glyph", ours).field("hoisted_freetype_ns_per_glyph", ft).field("hoisted_ratio", ratio);
    json.field("classify_ns_per_glyph", classify_ns);
    json.field("ours_allocations_per_glyph", allocs).field("ours_edges_per_glyph", edges_per_glyph);
    json.field("glyph_set", glyph_set).field("resolve", simd).field("hoisted_fill", hoisted == HoistedFill::Accumulate ? "accumulate" : hoisted == HoistedFill::Sweep ? "sweep" : "overlaps known");
    json.field("overlapping_glyphs", static_cast<std::int64_t>(overlapping_shown));
    json.field("freetype_overlap", name_of(ft_overlap)).end_object();
  }
  json.end_array();
  if (args.flag("--peers")) {
    std::printf("\nmean and max error: levels of 255 against the exact coverage (compare --truth's), on a sample of about\n"
                "400 glyphs per size; ink: their ink over the truth's. What each engine does:\n");
    std::printf("  %-26s %s\n", "glyphscan", "exact-area flattening (0.1 px unless --flatten/--tolerance), exact area coverage, overlaps "
                "counted once, the outline's fill rule; writes every pixel (no clearing)");
    std::printf("  %-26s %s\n", "FreeType", "FT_Outline_Render's smooth rasterizer: its own curve subdivision, area accumulated (overlaps "
                "counted twice), the outline's fill rule; into a cleared buffer (the clearing timed)");
    for (const auto& p : peers) std::printf("  %-26s %s\n", p->name(), p->does());
  }
  if (const auto path = args.value("--json")) write_text_file(*path, json.str());
  return 0;
}

}  // namespace glyphscan::cli
