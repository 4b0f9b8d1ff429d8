#include "args.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <cstring>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <thread>

#include <sys/stat.h>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/names.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/fonts.hpp"

namespace glyphscan::cli {
namespace {

// "--output,-o" -> matches "--output" or "-o"; returns the canonical (first) name.
bool matches(const OptionSpec& o, const std::string& arg, std::string& canonical) {
  std::string names = o.name;
  const std::size_t comma = names.find(',');
  canonical = names.substr(0, comma);
  if (arg == canonical) return true;
  return comma != std::string::npos && arg == names.substr(comma + 1);
}

}  // namespace

bool Args::flag(const std::string& name) const {
  for (const auto& [n, v] : given_)
    if (n == name) return true;
  return false;
}

std::optional<std::string> Args::value(const std::string& name) const {
  std::optional<std::string> last;
  for (const auto& [n, v] : given_)
    if (n == name) last = v;
  return last;
}

std::vector<std::string> Args::values(const std::string& name) const {
  std::vector<std::string> all;
  for (const auto& [n, v] : given_)
    if (n == name) all.push_back(v);
  return all;
}

Args parse_args(std::span<const std::string> argv, const CommandSpec& spec) {
  Args args;
  bool options_done = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    std::string arg = argv[i];
    if (options_done || arg == "-" || arg.empty() || arg[0] != '-') {
      args.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      args.help = true;
      continue;
    }
    std::optional<std::string> inline_value;
    if (const std::size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    const OptionSpec* found = nullptr;
    std::string canonical;
    for (const OptionSpec& o : spec.options)
      if (matches(o, arg, canonical)) {
        found = &o;
        break;
      }
    if (!found) {
      const bool takes_text = std::any_of(spec.options.begin(), spec.options.end(), [](const OptionSpec& o) { return std::string(o.name) == "--text"; });
      // The spellings of hb-view, pango-view and ImageMagick, for people who come from them, and glyphscan's
      // own former ones (inspect's --format json is --json FILE, as on every other command).
      static const std::pair<const char*, const char*> kPeers[] = {
          {"--font-size", "--size"}, {"--foreground", "--fg"}, {"--background", "--bg"}, {"--font-file", "--font"},
          {"--output-file", "-o"},   {"--pointsize", "--pt"},  {"--fill", "--fg"},        {"--format", "--json"}};
      for (const auto& spelling : kPeers) {
        const char* ours = spelling.second;  // named, not a structured binding: clang 14 cannot capture those
        if (arg == spelling.first && std::any_of(spec.options.begin(), spec.options.end(), [&](const OptionSpec& o) {
              std::string name;
              return matches(o, ours, name);
            }))
          throw Error("unknown option '" + arg + "': glyphscan " + spec.name + " spells it " + ours + " (see glyphscan " + spec.name + " --help)");
      }
      throw Error("unknown option '" + arg + "' (see glyphscan " + spec.name + " --help" +
                  (takes_text ? "; text that starts with '-' goes after -- or in --text)" : ")"));
    }
    if (!found->value_name) {
      if (inline_value) throw Error("option " + canonical + " takes no value");
      args.given_.emplace_back(canonical, "");
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argv.size()) throw Error("option " + canonical + " needs a value (" + found->value_name + ")");
      inline_value = argv[++i];
    }
    if (found->choices) {
      std::stringstream choices(found->choices);
      bool known = false;
      for (std::string choice; std::getline(choices, choice, ',');) known |= choice == *inline_value;
      if (!known) {
        std::string list = found->choices;
        for (std::size_t at = list.find(','); at != std::string::npos; at = list.find(',', at + 2)) list.replace(at, 1, ", ");
        throw Error(canonical + ": '" + printable(*inline_value) + "' is not one of " + list);
      }
    }
    args.given_.emplace_back(canonical, *inline_value);
  }
  return args;
}

std::optional<Args> parse_command(std::span<const std::string> argv, const CommandSpec& spec) {
  Args args = parse_args(argv, spec);
  if (!args.help) {
    // No output may be an input, and each must be writable where it is asked for, whatever the command:
    // checked before any work.
    std::vector<std::string> inputs;
    for (const std::string& spec : args.values("--font")) inputs.push_back(parse_font_spec(spec).first);
    for (const std::string& family : args.values("--font-family")) inputs.push_back(find_font_family(family).first);
    for (const std::string& t : args.values("--text-file")) inputs.push_back(t);
    std::vector<std::pair<std::string, std::string>> outputs;  // option, path
    for (const char* output : {"--output", "--json", "--html", "--bmfont"})
      for (const std::string& path : args.values(output)) {
        check_output_path(path);
        refuse_overwriting_inputs(path, inputs);
        // Two outputs naming one file (or both standard output): one would silently replace the other.
        for (const auto& [other, earlier] : outputs)
          if (same_output(path, earlier))
            throw Error(std::string(output) + " and " + other + " both name '" + path + "': give each output its own file");
        outputs.emplace_back(output, path);
      }
    for (const std::string& dir : args.values("--diff-dir")) check_output_path(dir, true);
    return args;
  }
  std::fputs(help_text(spec).c_str(), stdout);
  return std::nullopt;
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: " << spec.usage << "\n\n" << spec.summary << "\n\noptions:\n";
  for (const OptionSpec& o : spec.options) {
    std::string left = std::string("  ") + o.name;
    if (o.value_name) left += std::string(" ") + o.value_name;
    out << left;
    out << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << "\n";
  }
  out << "  --help, -h                  this text\n";
  return out.str();
}

double parse_number(const std::string& option, const std::string& text, double min, double max) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(option + ": '" + text + "' is not a number");
  if (v < min || v > max)
    throw Error(option + ": " + text + " is out of range (valid: " + exact_number(min) + " to " + exact_number(max) + ")");
  return v;
}

long parse_integer(const std::string& option, const std::string& text, long min, long max) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) throw Error(option + ": '" + text + "' is not a whole number");
  if (v < min || v > max)
    throw Error(option + ": " + text + " is out of range (valid: " + std::to_string(min) + " to " + std::to_string(max) + ")");
  return v;
}

std::pair<int, int> parse_dimensions(const std::string& option, const std::string& text) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw Error(option + ": '" + text + "' is not of the form WxH");
  const long w = parse_integer(option + " width", text.substr(0, x), 1, kMaxCanvasPixels);
  const long h = parse_integer(option + " height", text.substr(x + 1), 1, kMaxCanvasPixels);
  check_canvas_size(w, h);
  return {static_cast<int>(w), static_cast<int>(h)};
}

Vec2 parse_point(const std::string& option, const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw Error(option + ": '" + text + "' is not of the form X,Y");
  return {parse_number(option + " x", text.substr(0, comma), -kMaxCoordinatePx, kMaxCoordinatePx),
          parse_number(option + " y", text.substr(comma + 1), -kMaxCoordinatePx, kMaxCoordinatePx)};
}

void refuse_options(const Args& args, std::initializer_list<const char*> options, const char* what) {
  for (const char* option : options)
    if (args.value(option) || args.flag(option)) throw Error(std::string(option) + " does not go with " + what);
}

Engine engine_option(const Args& args) { return parse_name(kEngineNames, args.value("--engine").value_or("ours"), "--engine"); }

void check_engine_options(const Args& args, Engine engine) {
  if (engine != Engine::FreeType && args.value("--freetype-overlap")) throw Error("--freetype-overlap goes with --engine freetype");
  for (const char* ours_only : {"--flatten", "--tolerance"})
    if (engine != Engine::Ours && args.value(ours_only))
      throw Error(std::string(ours_only) + " sets our flattening: --engine " + name_of(engine) +
                  (engine == Engine::FreeType ? " flattens by FreeType's own rule" : " flattens to chords of " + exact_number(kTruthTolerancePx) + " px"));
}

Hinting parse_hinting(const std::string& text) { return parse_name(kHintingNames, text, "--hinting"); }

double number_option(const Args& args, const std::string& name, double fallback, double min, double max) {
  const auto v = args.value(name);
  return v ? parse_number(name, *v, min, max) : fallback;
}

long integer_option(const Args& args, const std::string& name, long fallback, long min, long max) {
  const auto v = args.value(name);
  return v ? parse_integer(name, *v, min, max) : fallback;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text, double min, double max) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(parse_number(option, item, min, max));
  if (values.empty()) throw Error(option + ": no values given");
  return values;
}

std::optional<FillRule> parse_fill(const std::string& text) {
  if (text == "auto") return std::nullopt;  // the outline's own rule
  return parse_name(kFillRuleNames, text, "--fill");
}

int jobs_option(const Args& args) {
  const long cores = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(integer_option(args, "--jobs", cores, 1, kMaxJobs));
}

Flattening flattening_option(const Args& args) {
  Flattening f;
  f.mode = parse_name(kFlattenModeNames, args.value("--flatten").value_or(name_of(FlattenMode::Exact)), "--flatten");
  f.tolerance_px = number_option(args, "--tolerance", kDefaultTolerancePx, kMinTolerancePx, kMaxTolerancePx);
  return f;
}

unsigned glyph_option(const Args& args, const Font& font) {
  if (const auto index = args.value("--index")) {
    if (!args.positional.empty()) throw Error("give either a character or --index, not both");
    const long g = parse_integer("--index", *index, 0, 0xFFFFFF);
    font.check_glyph_index(g);
    return static_cast<unsigned>(g);
  }
  if (args.positional.size() != 1) throw Error("name one character or give --index N (see --help)");
  const Utf8Result text = decode_utf8(args.positional[0]);
  if (text.invalid_count > 0) throw Error("character argument is not valid UTF-8");
  if (text.text.size() != 1)
    throw Error("'" + args.positional[0] + "' is not one character; use --index for a glyph index");
  const unsigned g = font.glyph_index(text.text[0]);
  if (g == 0)
    throw Error("font '" + font.name() + "' has no glyph for '" + args.positional[0] + "'");
  return g;
}

void apply_instance_options(const Args& args, Font& font) {
  if (const auto v = args.value("--named-instance")) font.set_named_instance(static_cast<int>(parse_integer("--named-instance", *v, 1, 65535)));
  if (const auto v = args.value("--variations")) font.set_variations(*v);
}

// A bare file name that is not a file here may name a bundled font ("Cantarell-Regular.otf"): the folders
// of GLYPHSCAN_FONT_DIRS are searched, so that the README's examples run from anywhere.
std::string bundled_or_given(const std::string& path) {
  std::error_code error;
  if (path.find('/') != std::string::npos || std::filesystem::exists(path, error)) return path;
  std::stringstream dirs(GLYPHSCAN_FONT_DIRS);
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (const std::filesystem::path candidate = std::filesystem::path(dir) / path; std::filesystem::is_regular_file(candidate, error))
      return candidate.string();
  return path;
}

Font open_font_spec(const Args& args, const std::string& spec, FontNeeds needs) {
  auto [path, face] = parse_font_spec(spec);
  if (const auto index = args.value("--face-index")) {
    if (path != spec) throw Error("font '" + spec + "' names its face: --face-index is not needed with it");
    face = static_cast<int>(parse_integer("--face-index", *index, 0, 65535));
  }
  return Font::open(bundled_or_given(path), face, needs);
}

Font open_font_option(const Args& args, FontNeeds needs) {
  Font font = [&] {
    if (const auto family = args.value("--font-family")) {
      if (args.value("--font")) throw Error("give --font or --font-family, not both");
      const auto [path, index] = find_font_family(*family);
      return Font::open(path, index, needs);
    }
    if (const auto spec = args.value("--font")) return open_font_spec(args, *spec, needs);
    if (integer_option(args, "--face-index", 0, 0, 65535) != 0) throw Error("--face-index: the bundled font has only face 0");
    return Font::open_default();
  }();
  apply_instance_options(args, font);
  return font;
}

std::vector<InstanceChoice> instances_option(const Args& args, const Font& font) {
  const auto list = args.value("--instances");
  if (!list) return {InstanceChoice{}};
  if (args.value("--variations") || args.value("--named-instance")) throw Error("--instances replaces --variations and --named-instance");
  std::vector<InstanceChoice> out;
  if (*list == "all") {
    const std::size_t count = font.named_instances().size();
    if (count == 0) throw Error("--instances all: font '" + font.name() + "' has no named instances");
    for (std::size_t i = 1; i <= count; ++i) out.push_back({static_cast<int>(i), {}});
    return out;
  }
  std::size_t begin = 0;
  while (begin <= list->size()) {
    const std::size_t end = std::min(list->find(';', begin), list->size());
    out.push_back({0, list->substr(begin, end - begin)});
    begin = end + 1;
  }
  Font probe = font.clone();  // every entry is checked before any work
  for (const InstanceChoice& choice : out) apply_instance(probe, choice);
  return out;
}

void apply_instance(Font& font, const InstanceChoice& instance) {
  if (instance.named) font.set_named_instance(instance.named);
  if (!instance.variations.empty()) font.set_variations(instance.variations);
}

bool run_instances(const Args& args, Font& font, const std::function<bool(std::size_t index, JsonWriter& json)>& one) {
  const std::vector<InstanceChoice> instances = instances_option(args, font);
  const bool several = args.value("--instances").has_value();
  JsonWriter json;
  if (several) json.begin_object().key("instances").begin_array();
  bool failed = false;
  for (std::size_t k = 0; k < instances.size(); ++k) {
    apply_instance(font, instances[k]);
    if (several) std::printf("%s== instance %s\n", k ? "\n" : "", font.instance_label().c_str());
    failed |= one(k, json);
  }
  if (several) json.end_array().end_object();
  if (const auto path = args.value("--json")) write_text_file(*path, json.str());
  return failed;
}

FreeTypeOverlap freetype_overlap_option(const Args& args) {
  return parse_name(kFreeTypeOverlapNames, args.value("--freetype-overlap").value_or("auto"), "--freetype-overlap");
}

std::string command_line(const char* command, std::span<const std::string> argv) {
  std::string out = std::string("glyphscan ") + command;
  for (const std::string& a : argv) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=+,.:/@%") == std::string::npos;
    out += ' ';
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

std::vector<unsigned> parse_glyphs(const std::string& sel, const Font& font) {
  std::vector<unsigned> glyphs;
  if (sel == "all") return glyphs;
  // Index ranges: digits, commas and dashes only ("0-99,200"); anything else is text ("text:" forces it).
  const bool ranges = !sel.empty() && sel.find_first_not_of("0123456789,-") == std::string::npos;
  if (ranges) {
    auto bad = [&] { return Error("--glyphs: '" + sel + "' is not a list of indices and ranges like 0-99,200 (text:" + sel + " for its characters)"); };
    if (!std::isdigit(static_cast<unsigned char>(sel.front())) || !std::isdigit(static_cast<unsigned char>(sel.back())) ||
        sel.find(",,") != std::string::npos || sel.find("--") != std::string::npos || sel.find(",-") != std::string::npos ||
        sel.find("-,") != std::string::npos)
      throw bad();
    const std::string of = " of '" + font.name() + "'";
    std::stringstream in(sel);
    std::string item;
    while (std::getline(in, item, ',')) {
      const std::size_t dash = item.find('-');
      if (item.find('-', dash == std::string::npos ? 0 : dash + 1) != std::string::npos) throw bad();
      const long lo = parse_integer("--glyphs (glyph indices" + of + ")", item.substr(0, dash), 0, font.num_glyphs() - 1);
      const long hi = dash == std::string::npos ? lo : parse_integer("--glyphs (glyph indices" + of + ")", item.substr(dash + 1), lo, font.num_glyphs() - 1);
      for (long g = lo; g <= hi; ++g) glyphs.push_back(static_cast<unsigned>(g));
    }
    return glyphs;
  }
  const std::string text = sel.rfind("text:", 0) == 0 ? sel.substr(5) : sel;
  const Utf8Result decoded = decode_utf8(text);
  if (decoded.invalid_count) throw Error("--glyphs: the text is not valid UTF-8");
  for (char32_t c : decoded.text) {
    const unsigned g = font.glyph_index(c);
    if (g == 0) throw Error("--glyphs: font '" + font.name() + "' has no glyph for U+" + [&] {
                              char b[16];
                              std::snprintf(b, sizeof b, "%04X", static_cast<unsigned>(c));
                              return std::string(b);
                            }());
    if (std::find(glyphs.begin(), glyphs.end(), g) == glyphs.end()) glyphs.push_back(g);
  }
  if (glyphs.empty()) throw Error("--glyphs: no glyphs selected");
  return glyphs;
}

void report_written(const char* command, const Args& args, const std::vector<std::string>& written) {
  if (written.empty()) return;
  // The reports (JSON, the page) first, by name; then the pictures, which may be hundreds.
  std::vector<std::string> files = written;
  auto report = [](const std::string& f) {
    const std::string e = std::filesystem::path(f).extension().string();
    return e == ".json" || e == ".html";
  };
  std::stable_partition(files.begin(), files.end(), report);
  constexpr std::size_t kListed = 4;
  std::string list;
  for (std::size_t i = 0; i < files.size() && i < kListed; ++i) list += (i ? ", " : "") + printable(files[i]);
  if (files.size() > kListed) list += " and " + std::to_string(files.size() - kListed) + " more";
  std::fprintf(args.value("--json") == "-" ? stderr : stdout, "glyphscan %s: wrote %s\n", command, list.c_str());
}

std::string instance_path(const std::string& path, std::size_t index, bool several) {
  if (!several) return path;
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "-instance-" + std::to_string(index + 1) + p.extension().string())).string();
}

OutputFormat output_format(const std::string& path, std::initializer_list<OutputFormat> writes) {
  struct Known {
    OutputFormat format;
    const char* extension;
  };
  static constexpr Known kKnown[] = {{OutputFormat::Png, ".png"}, {OutputFormat::Svg, ".svg"}, {OutputFormat::Json, ".json"}, {OutputFormat::Text, ".txt"},
                                     {OutputFormat::Pfm, ".pfm"}, {OutputFormat::Npy, ".npy"}};
  std::string lower = path;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto writes_format = [&](OutputFormat f) { return std::find(writes.begin(), writes.end(), f) != writes.end(); };
  if (path == "-" && writes_format(OutputFormat::Png)) return OutputFormat::Png;
  // A device or a pipe (/dev/stdout, a FIFO) has no extension to say: it takes the command's first format.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return *writes.begin();
  std::string names;
  for (const Known& k : kKnown) {
    if (!writes_format(k.format)) continue;
    if (lower.size() > std::strlen(k.extension) && lower.ends_with(k.extension)) return k.format;
    names += std::string(names.empty() ? "" : ", ") + (k.extension + 1);
  }
  throw Error("output '" + path + "': the extension names no format this command writes (" + names +
              (writes_format(OutputFormat::Png) ? "; '-' for PNG on standard output)" : ")"));
}

std::FILE* status_stream(const std::string& output) { return output == "-" ? stderr : stdout; }

void warn_outside_canvas(const char* command, const char* what, const Rect& box, int width, int height) {
  if (box.empty()) return;
  const bool outside = box.x1 <= 0 || box.y1 <= 0 || box.x0 >= width || box.y0 >= height;
  if (outside || box.x0 < 0 || box.y0 < 0 || box.x1 > width || box.y1 > height)
    std::fprintf(stderr, "glyphscan %s: warning: %s (%s, %s)-(%s, %s) lies %s the %dx%d canvas\n", command, what,
                 exact_number(box.x0).c_str(), exact_number(box.y0).c_str(), exact_number(box.x1).c_str(), exact_number(box.y1).c_str(),
                 outside ? "wholly outside" : "partly outside", width, height);
}

}  // namespace glyphscan::cli
