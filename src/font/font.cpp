#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"

#include <filesystem>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include FT_ERRORS_H
#include FT_TRUETYPE_TABLES_H
#include FT_FONT_FORMATS_H
#include FT_MULTIPLE_MASTERS_H
#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/image.hpp"
#include "font/outline_walk.hpp"

namespace glyphscan {

namespace {

// FreeType's own table of error strings, expanded from FT_ERRORS_H (its documented idiom).
struct FtErrorText {
  int code;
  const char* text;
};
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) {e, s},
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST \
  { 0, nullptr }          \
  }                       \
  ;
const FtErrorText kFtErrors[] =
#include FT_ERRORS_H

std::string ft_error_text(FT_Error error) {
  for (const FtErrorText& e : kFtErrors)
    if (e.text && e.code == error) return e.text;
  return "FreeType error " + std::to_string(error);
}

// Whether an SFNT face carries outlines at all (glyf, CFF or CFF2), as opposed to bitmaps only.
bool sfnt_has_outline_table(FT_Face face) {
  for (FT_ULong tag : {FT_MAKE_TAG('g', 'l', 'y', 'f'), FT_MAKE_TAG('C', 'F', 'F', ' '), FT_MAKE_TAG('C', 'F', 'F', '2')}) {
    FT_ULong length = 0;
    if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) == 0 && length > 0) return true;
  }
  return false;
}

}  // namespace

GlyphOrigin GlyphOrigin::from_pixels(Vec2 p) {
  if (!is_finite(p) || std::abs(p.x) > kMaxCoordinatePx || std::abs(p.y) > kMaxCoordinatePx)
    throw Error("glyph origin (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") is out of range");
  return {std::llround(p.x * 64), std::llround(p.y * 64)};
}

struct Font::Impl {
  std::shared_ptr<const std::vector<std::uint8_t>> owned;  // null for the embedded font
  std::span<const std::uint8_t> bytes;
  std::string name;
  int face_index = 0;
  int face_count = 0;
  FontNeeds needs = FontNeeds::Outlines;
  bool outlines = true;
  double pixel_size = 0;
  bool size_current = false;  // FreeType's size is pixel_size for the current instance
  double bitmap_scale = 1;
  // The instance, kept here so that clone() sets it on its own face without reading the shared one
  // (FreeType allocates a face's blend data lazily, so even FT_Get_MM_Var on it races another thread).
  std::vector<FT_Fixed> coords;  // design coordinates set by set_variations; empty: none set
  // A Type 1 font's metrics file (AFM or PFM) found beside it, attached to the face for its kerning; null: none.
  std::shared_ptr<const std::vector<std::uint8_t>> metrics;
  int named_instance = 0;        // set by set_named_instance; 0: none
  std::string instance_label = "default";
  FT_Library library = nullptr;
  FT_Face face = nullptr;

  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

Font::Font(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;
Font::~Font() = default;

std::unique_ptr<Font::Impl> Font::open_face(std::shared_ptr<const std::vector<std::uint8_t>> owned,
                                       std::span<const std::uint8_t> bytes, const std::string& name,
                                             int face_index, FontNeeds needs) {
  auto impl = std::make_unique<Font::Impl>();
  impl->owned = std::move(owned);
  impl->bytes = bytes;
  impl->name = name;
  if (bytes.empty()) throw Error("font file '" + name + "' is empty");
  if (FT_Error e = FT_Init_FreeType(&impl->library)) throw Error("cannot start FreeType: " + ft_error_text(e));

  FT_Face probe = nullptr;
  const auto size = static_cast<FT_Long>(bytes.size());
  if (FT_Error e = FT_New_Memory_Face(impl->library, bytes.data(), size, -1, &probe)) {
    const std::string why = e == FT_Err_Unknown_File_Format ? "unknown file format" : "FreeType: " + ft_error_text(e);
    throw Error("'" + name + "' is not a font (" + why + ")");
  }
  impl->face_count = static_cast<int>(probe->num_faces);
  FT_Done_Face(probe);
  if (face_index < 0 || face_index >= impl->face_count)
    throw Error("font '" + name + "': face index " + std::to_string(face_index) + " is out of range (valid: 0.." +
                std::to_string(impl->face_count - 1) + ")");
  if (FT_Error e = FT_New_Memory_Face(impl->library, bytes.data(), size, face_index, &impl->face))
    throw Error("'" + name + "' is not a readable font: " + ft_error_text(e));
  impl->face_index = face_index;

  FT_Face face = impl->face;
  const bool colour = FT_HAS_COLOR(face);
  impl->needs = needs;
  impl->outlines = FT_IS_SCALABLE(face) && !(FT_IS_SFNT(face) && !sfnt_has_outline_table(face));
  const bool colour_bitmaps = colour && FT_HAS_FIXED_SIZES(face);
  if (!impl->outlines && !(needs == FontNeeds::OutlinesOrColor && colour_bitmaps))
    throw Error("font '" + name + "' has no outlines (" + (colour ? "colour-bitmap" : "bitmap-only") + " font)");
  if (face->num_glyphs <= 0) throw Error("font '" + name + "' has no glyphs");
  return impl;
}

namespace {

// The face's kerning from an AFM or PFM file's bytes (FT_Attach_Stream reads them whole). FreeType also
// takes the file's Ascender and Descender, which URW's AFMs give as 0: then the font's own are kept, or
// every line would sit at the canvas's top.
void attach_metrics(FT_Face face, const std::vector<std::uint8_t>& metrics) {
  const FT_Short ascender = face->ascender, descender = face->descender, height = face->height;
  FT_Open_Args args{};
  args.flags = FT_OPEN_MEMORY;
  args.memory_base = const_cast<FT_Byte*>(metrics.data());
  args.memory_size = static_cast<FT_Long>(metrics.size());
  FT_Attach_Stream(face, &args);  // a file FreeType cannot read leaves the face as it was
  if (face->ascender <= face->descender) {
    face->ascender = ascender;
    face->descender = descender;
    face->height = height;
  }
}

}  // namespace

Font Font::open(const std::string& path, int face_index, FontNeeds needs) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(read_file(path, "font"));
  Font font = from_memory(std::move(bytes), path, face_index, needs);
  // A Type 1 font keeps its kerning in a metrics file beside it (NimbusSans-Regular.t1 and .afm), which
  // ftview and Ghostscript attach: "AVATAR To" is as wide as the OpenType twin's then.
  if (font.format() == "Type 1") {
    const std::filesystem::path p(path);
    for (const char* extension : {".afm", ".pfm", ".AFM", ".PFM"}) {
      std::filesystem::path beside = p;
      beside.replace_extension(extension);
      std::error_code error;
      if (beside == p || !std::filesystem::is_regular_file(beside, error)) continue;
      try {
        font.impl_->metrics = std::make_shared<const std::vector<std::uint8_t>>(read_file(beside.string(), "font metrics"));
      } catch (const Error&) {
        continue;  // unreadable: the font without its kerning, as FreeType would have it
      }
      attach_metrics(font.impl_->face, *font.impl_->metrics);
      break;
    }
  }
  return font;
}

Font Font::from_memory(std::shared_ptr<const std::vector<std::uint8_t>> bytes, const std::string& name,
                       int face_index, FontNeeds needs) {
  if (!bytes) throw Error("font '" + name + "' has no data");
  std::span<const std::uint8_t> view(*bytes);
  return Font(open_face(std::move(bytes), view, name, face_index, needs));
}

Font Font::open_default() { return Font(open_face(nullptr, default_font_bytes(), kDefaultFontName, 0, FontNeeds::Outlines)); }

Font Font::clone() const {
  Font copy(open_face(impl_->owned, impl_->bytes, impl_->name, impl_->face_index, impl_->needs));
  if (impl_->metrics) {
    copy.impl_->metrics = impl_->metrics;
    attach_metrics(copy.impl_->face, *impl_->metrics);
  }
  if (impl_->pixel_size > 0) copy.set_pixel_size(impl_->pixel_size);
  if (impl_->named_instance) copy.set_named_instance(impl_->named_instance);
  if (!impl_->coords.empty() &&
      FT_Set_Var_Design_Coordinates(copy.impl_->face, static_cast<FT_UInt>(impl_->coords.size()), impl_->coords.data()) != 0)
    throw Error("font '" + impl_->name + "': FreeType refused the instance " + impl_->instance_label + " in a copy");
  copy.impl_->coords = impl_->coords;
  copy.impl_->instance_label = impl_->instance_label;
  return copy;
}

namespace {

// The face's variation data (FreeType's own allocation, freed by the destructor); null for a static font.
struct MmVar {
  FT_Library library;
  FT_MM_Var* mm = nullptr;
  MmVar(FT_Library l, FT_Face face) : library(l) {
    if (!FT_HAS_MULTIPLE_MASTERS(face) || FT_Get_MM_Var(face, &mm) != 0) mm = nullptr;
  }
  ~MmVar() {
    if (mm) FT_Done_MM_Var(library, mm);
  }
  MmVar(const MmVar&) = delete;
  MmVar& operator=(const MmVar&) = delete;
};

std::string tag_text(FT_ULong tag) {
  std::string t;
  for (int shift = 24; shift >= 0; shift -= 8) {
    const char c = static_cast<char>((tag >> shift) & 0xFF);
    t += c >= 0x20 && c < 0x7F ? c : '?';
  }
  return t;
}

// A number as people write it: 700, 12.5, -0.25 (no exponent, no trailing zeros).
std::string plain_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  std::string s = b;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// The name table's entry `name_id`, as ASCII (other characters as '?'); empty when there is none.
std::string sfnt_name(FT_Face face, FT_UInt name_id) {
  const FT_UInt count = FT_Get_Sfnt_Name_Count(face);
  for (FT_UInt i = 0; i < count; ++i) {
    FT_SfntName n;
    if (FT_Get_Sfnt_Name(face, i, &n) != 0 || n.name_id != name_id) continue;
    std::string out;
    if (n.platform_id == TT_PLATFORM_MICROSOFT || n.platform_id == TT_PLATFORM_APPLE_UNICODE) {  // UTF-16BE
      for (FT_UInt k = 0; k + 1 < n.string_len; k += 2) {
        const unsigned c = (n.string[k] << 8) | n.string[k + 1];
        out += c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?';
      }
    } else {
      for (FT_UInt k = 0; k < n.string_len; ++k) out += n.string[k] >= 0x20 && n.string[k] < 0x7F ? static_cast<char>(n.string[k]) : '?';
    }
    if (!out.empty()) return out;
  }
  return {};
}

}  // namespace

std::vector<Font::Axis> Font::axes() const {
  const MmVar v(impl_->library, impl_->face);
  std::vector<Axis> out;
  if (v.mm)
    for (FT_UInt a = 0; a < v.mm->num_axis; ++a)
      out.push_back({tag_text(v.mm->axis[a].tag), v.mm->axis[a].minimum / 65536.0, v.mm->axis[a].def / 65536.0,
                     v.mm->axis[a].maximum / 65536.0});
  return out;
}

std::vector<std::string> Font::named_instances() const {
  const MmVar v(impl_->library, impl_->face);
  std::vector<std::string> out;
  if (v.mm)
    for (FT_UInt i = 0; i < v.mm->num_namedstyles; ++i) {
      std::string name = sfnt_name(impl_->face, v.mm->namedstyle[i].strid);
      out.push_back(name.empty() ? "instance " + std::to_string(i + 1) : name);
    }
  return out;
}

void Font::set_variations(const std::string& variations) {
  impl_->size_current = false;  // the next set_pixel_size sets the size again, for the new instance
  const MmVar v(impl_->library, impl_->face);
  if (!v.mm) throw Error("--variations: font '" + impl_->name + "' is not a variable font");
  std::string axes_list;
  for (const Axis& a : axes())
    axes_list += (axes_list.empty() ? "" : ", ") + a.tag + " " + plain_number(a.minimum) + " to " + plain_number(a.maximum);
  std::vector<FT_Fixed> coords(v.mm->num_axis);
  for (FT_UInt a = 0; a < v.mm->num_axis; ++a) coords[a] = v.mm->axis[a].def;
  std::string label;
  std::size_t begin = 0;
  while (begin <= variations.size()) {
    const std::size_t end = std::min(variations.find(',', begin), variations.size());
    const std::string item = variations.substr(begin, end - begin);
    begin = end + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq != 4)
      throw Error("--variations: '" + item + "' is not of the form tag=value (like wght=700); font '" + impl_->name + "' has " + axes_list);
    char* stop = nullptr;
    const double value = std::strtod(item.c_str() + eq + 1, &stop);
    if (*stop != '\0' || stop == item.c_str() + eq + 1 || !std::isfinite(value))
      throw Error("--variations: '" + item + "' has no number after '='");
    const FT_ULong tag = FT_MAKE_TAG(item[0], item[1], item[2], item[3]);
    FT_UInt a = 0;
    while (a < v.mm->num_axis && v.mm->axis[a].tag != tag) ++a;
    if (a == v.mm->num_axis)
      throw Error("--variations: font '" + impl_->name + "' has no axis '" + item.substr(0, 4) + "' (its axes: " + axes_list + ")");
    const double lo = v.mm->axis[a].minimum / 65536.0, hi = v.mm->axis[a].maximum / 65536.0;
    if (value < lo || value > hi)
      throw Error("--variations: " + item.substr(0, 4) + "=" + plain_number(value) + " is out of the axis range " + plain_number(lo) +
                  " to " + plain_number(hi) + " of '" + impl_->name + "'");
    coords[a] = static_cast<FT_Fixed>(std::lround(value * 65536));
    label += (label.empty() ? "" : ",") + item.substr(0, 4) + "=" + plain_number(value);
  }
  if (FT_Set_Var_Design_Coordinates(impl_->face, static_cast<FT_UInt>(coords.size()), coords.data()) != 0)
    throw Error("--variations: FreeType refused '" + variations + "' for '" + impl_->name + "'");
  impl_->coords = std::move(coords);
  impl_->named_instance = 0;
  impl_->instance_label = label;
}

void Font::set_named_instance(int instance) {
  impl_->size_current = false;
  const std::vector<std::string> names = named_instances();
  if (names.empty()) throw Error("--named-instance: font '" + impl_->name + "' is not a variable font or has no named instances");
  if (instance < 1 || instance > static_cast<int>(names.size())) {
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + std::to_string(i + 1) + " " + names[i];
    throw Error("--named-instance: " + std::to_string(instance) + " is out of range for '" + impl_->name + "' (valid: " + list + ")");
  }
  if (FT_Set_Named_Instance(impl_->face, static_cast<FT_UInt>(instance)) != 0)
    throw Error("--named-instance: FreeType refused instance " + std::to_string(instance) + " of '" + impl_->name + "'");
  impl_->named_instance = instance;
  impl_->coords.clear();
  impl_->instance_label = "instance " + std::to_string(instance) + " (" + names[instance - 1] + ")";
}

std::string Font::instance_label() const { return impl_->instance_label; }

std::span<const std::uint8_t> Font::bytes() const { return impl_->bytes; }
const std::string& Font::name() const { return impl_->name; }
int Font::face_index() const { return impl_->face_index; }
int Font::face_count() const { return impl_->face_count; }
int Font::num_glyphs() const { return static_cast<int>(impl_->face->num_glyphs); }
FT_Library Font::library() const { return impl_->library; }
FT_Face Font::face() const { return impl_->face; }
double Font::pixel_size() const { return impl_->pixel_size; }

FaceMetrics Font::metrics() const {
  const FT_Face f = impl_->face;
  FaceMetrics m;
  m.units_per_em = f->units_per_EM;
  m.ascender = f->ascender;
  m.descender = f->descender;
  m.line_gap = f->height - f->ascender + f->descender;
  m.num_glyphs = static_cast<int>(f->num_glyphs);
  m.scalable = FT_IS_SCALABLE(f);
  return m;
}

unsigned Font::glyph_index(char32_t codepoint) const {
  return FT_Get_Char_Index(impl_->face, static_cast<FT_ULong>(codepoint));
}

void Font::check_glyph_index(long glyph) const {
  if (glyph < 0 || glyph >= num_glyphs())
    throw Error("glyph index " + std::to_string(glyph) + " is out of range for '" + impl_->name + "' (valid: 0.." +
                std::to_string(num_glyphs() - 1) + ")");
}

std::string Font::glyph_name(unsigned glyph) const {
  if (!FT_HAS_GLYPH_NAMES(impl_->face)) return {};
  char buffer[128] = {};
  if (FT_Get_Glyph_Name(impl_->face, glyph, buffer, sizeof buffer) != 0) return {};
  return buffer;
}

void Font::set_pixel_size(double px) {
  if (!std::isfinite(px) || px < kMinPixelSize || px > kMaxPixelSize)
    throw Error("pixel size " + exact_number(px) + " is out of range (valid: " + exact_number(kMinPixelSize) + " to " +
                exact_number(kMaxPixelSize) + ")");
  FT_Face face = impl_->face;
  if (!impl_->outlines) {
    // The strike nearest above px, else the largest: bitmaps are scaled down better than up.
    int best = 0;
    for (int i = 0; i < face->num_fixed_sizes; ++i) {
      const double ppem = face->available_sizes[i].y_ppem / 64.0, best_ppem = face->available_sizes[best].y_ppem / 64.0;
      if ((ppem >= px && (best_ppem < px || ppem < best_ppem)) || (best_ppem < px && ppem > best_ppem)) best = i;
    }
    if (FT_Error e = FT_Select_Size(face, best))
      throw Error("font '" + impl_->name + "' refuses its bitmap strike " + std::to_string(best) + ": " + ft_error_text(e));
    impl_->bitmap_scale = px / (face->available_sizes[best].y_ppem / 64.0);
    impl_->pixel_size = px;
    return;
  }
  if (px == impl_->pixel_size && impl_->size_current) return;  // whole-font loops set one size per glyph
  const auto size64 = static_cast<FT_F26Dot6>(std::lround(px * 64));
  if (FT_Error e = FT_Set_Char_Size(face, 0, size64, 72, 72))
    throw Error("font '" + impl_->name + "' refuses pixel size " + std::to_string(px) + ": " + ft_error_text(e));
  impl_->pixel_size = px;
  impl_->size_current = true;
  impl_->bitmap_scale = 1;
}

double Font::bitmap_scale() const { return impl_->bitmap_scale; }
bool Font::has_outlines() const { return impl_->outlines; }
bool Font::has_color() const { return FT_HAS_COLOR(impl_->face); }

FT_Outline& Font::load_outline(unsigned glyph, Hinting hinting) {
  check_glyph_index(glyph);
  if (impl_->pixel_size <= 0) set_pixel_size(64);
  FT_Int32 flags = FT_LOAD_NO_BITMAP;
  switch (hinting) {
    case Hinting::None: flags |= FT_LOAD_NO_HINTING; break;
    case Hinting::Light: flags |= FT_LOAD_TARGET_LIGHT; break;
    case Hinting::Normal: flags |= FT_LOAD_TARGET_NORMAL; break;
  }
  if (FT_Error e = FT_Load_Glyph(impl_->face, glyph, flags))
    throw Error("font '" + impl_->name + "': glyph " + std::to_string(glyph) + " cannot be loaded: " + ft_error_text(e));
  FT_GlyphSlot slot = impl_->face->glyph;
  if (slot->format != FT_GLYPH_FORMAT_OUTLINE)
    throw Error("font '" + impl_->name + "': glyph " + std::to_string(glyph) + " has no outline");
  return slot->outline;
}

FT_Outline& Font::load_unscaled(unsigned glyph) {
  check_glyph_index(glyph);
  if (FT_Error e = FT_Load_Glyph(impl_->face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_BITMAP))
    throw Error("font '" + impl_->name + "': glyph " + std::to_string(glyph) + " cannot be loaded: " + ft_error_text(e));
  if (impl_->face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
    throw Error("font '" + impl_->name + "': glyph " + std::to_string(glyph) + " has no outline");
  return impl_->face->glyph->outline;
}

std::pair<double, double> Font::unscaled_advance_lsb() const {
  const FT_Glyph_Metrics& m = impl_->face->glyph->metrics;
  return {static_cast<double>(m.horiAdvance), static_cast<double>(m.horiBearingX)};
}

std::vector<unsigned> Font::components(unsigned glyph) {
  check_glyph_index(glyph);
  std::vector<unsigned> out;
  if (FT_Load_Glyph(impl_->face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_BITMAP | FT_LOAD_NO_RECURSE) != 0) return out;
  const FT_GlyphSlot slot = impl_->face->glyph;
  if (slot->format != FT_GLYPH_FORMAT_COMPOSITE) return out;
  for (FT_UInt i = 0; i < slot->num_subglyphs; ++i) {
    FT_Int index = 0, arg1 = 0, arg2 = 0;
    FT_UInt flags = 0;
    FT_Matrix transform;
    if (FT_Get_SubGlyph_Info(slot, i, &index, &flags, &arg1, &arg2, &transform) == 0) out.push_back(static_cast<unsigned>(index));
  }
  return out;
}

std::optional<char32_t> Font::unicode_of(unsigned glyph) const {
  FT_UInt g = 0;
  for (FT_ULong c = FT_Get_First_Char(impl_->face, &g); g != 0; c = FT_Get_Next_Char(impl_->face, c, &g))
    if (g == glyph) return static_cast<char32_t>(c);
  return std::nullopt;
}

std::string Font::format() const {
  const char* f = FT_Get_Font_Format(impl_->face);
  return f ? f : "unknown";
}

GlyphMetrics Font::loaded_metrics() const {
  const FT_GlyphSlot slot = impl_->face->glyph;
  GlyphMetrics m;
  m.advance_px = slot->linearHoriAdvance / 65536.0;
  if (slot->format == FT_GLYPH_FORMAT_OUTLINE && slot->outline.n_points > 0) m.bbox_px = outline_box_px(slot->outline);
  return m;
}

Rect outline_box_px(const FT_Outline& ft) {
  FT_BBox box;
  FT_Outline_Get_CBox(&ft, &box);
  Rect r;
  if (ft.n_points == 0) return r;
  r.include(Vec2{box.xMin / 64.0, -box.yMax / 64.0});
  r.include(Vec2{box.xMax / 64.0, -box.yMin / 64.0});
  return r;
}

Placement fit_canvas(const FT_Outline& ft, int margin_px) { return fit_canvas(outline_box_px(ft), margin_px); }

Placement fit_canvas(const Rect& box, int margin_px) {
  Placement p;
  if (box.empty()) {
    p.width = p.height = 2 * margin_px + 1;
    p.origin = GlyphOrigin::from_pixels({static_cast<double>(margin_px), static_cast<double>(margin_px)});
    return p;
  }
  const double x0 = std::floor(box.x0), y0 = std::floor(box.y0);
  const std::int64_t w = static_cast<std::int64_t>(std::ceil(box.x1) - x0) + 2 * margin_px;
  const std::int64_t h = static_cast<std::int64_t>(std::ceil(box.y1) - y0) + 2 * margin_px;
  check_canvas_size(w, h);
  p.width = static_cast<int>(w);
  p.height = static_cast<int>(h);
  p.origin = GlyphOrigin::from_pixels({margin_px - x0, margin_px - y0});
  return p;
}

FT_Vector canvas_frame_offset(GlyphOrigin origin, int canvas_height) {
  return {static_cast<FT_Pos>(origin.x64), static_cast<FT_Pos>(std::int64_t{canvas_height} * 64 - origin.y64)};
}

void convert_outline(const FT_Outline& ft, const Placement& place, Outline& out) {
  out.clear();
  out.fill_rule = fill_rule_of(ft);
  outline_walk::walk(ft, place, out);
}

void render_outline(Renderer& renderer, const FT_Outline& ft, const Placement& place, const Flattening& how, GrayImage& canvas,
                    Overlap known, std::optional<FillRule> rule) {
  flatten_outline(ft, place, how, renderer.scratch());
  renderer.render(renderer.scratch(), rule.value_or(fill_rule_of(ft)), known, canvas);
}

FillRule fill_rule_of(const FT_Outline& ft) { return (ft.flags & FT_OUTLINE_EVEN_ODD_FILL) ? FillRule::EvenOdd : FillRule::NonZero; }

}  // namespace glyphscan
