// glyphscan._glyphscan: the Python binding (pybind11). The Python package around it (src/python/glyphscan/)
// gives the public names, the numpy subclass for glyph images and the docstrings' examples; everything that
// works on fonts is here, and releases the GIL while it works.
//
// Threads. A Font's FreeType face is not safe to share between threads, and the GIL is released during
// work, so each call takes a face of its own from the Font's pool of clones (made on first need, kept for
// the next call): two Python threads rendering with one Font run in parallel on two faces.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/text/atlas.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/names.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text.hpp"
#include "glyphscan/text/corpus.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/inspect.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/tools/lint.hpp"
#include "glyphscan/tools/spline.hpp"

namespace py = pybind11;
using namespace glyphscan;

namespace {

// Arrays that own glyphscan's pixel buffers: the image is moved to the heap and freed with the array.
py::array_t<std::uint8_t> rgba_array(RgbaImage&& image) {
  auto* owned = new RgbaImage(std::move(image));
  py::capsule free_it(owned, [](void* p) { delete static_cast<RgbaImage*>(p); });
  const py::ssize_t w = owned->width(), h = owned->height();
  return py::array_t<std::uint8_t>({h, w, py::ssize_t{4}}, {4 * w, py::ssize_t{4}, py::ssize_t{1}},
                                   reinterpret_cast<std::uint8_t*>(owned->pixels().data()), free_it);
}

// The option values by the tables the command line reads them with (glyphscan/raster/names.hpp).
Hinting hinting_of(const std::string& name) { return parse_name(kHintingNames, name, "hinting"); }

std::optional<FillRule> fill_of(const std::optional<std::string>& name) {
  if (!name || *name == "auto") return std::nullopt;
  return parse_name(kFillRuleNames, *name, "fill");
}

Flattening flattening_of(const std::string& mode, double tolerance) {
  Flattening f;
  f.mode = parse_name(kFlattenModeNames, mode, "flatten");
  if (!(tolerance >= kMinTolerancePx && tolerance <= kMaxTolerancePx))
    throw Error("tolerance: " + exact_number(tolerance) + " px is outside " + exact_number(kMinTolerancePx) + " to " +
                exact_number(kMaxTolerancePx));
  f.tolerance_px = tolerance;
  return f;
}

FreeTypeOverlap overlap_of(const std::string& name) { return parse_name(kFreeTypeOverlapNames, name, "freetype_overlap"); }

Align align_of(const std::string& name) {
  if (name == "start") return Align::Start;
  if (name == "end") return Align::End;
  if (name == "left") return Align::Left;
  if (name == "center") return Align::Center;
  if (name == "right") return Align::Right;
  throw Error("align: '" + name + "' is not one of start, end, left, center, right");
}

void check_size(double size) {
  if (!(size >= kMinPixelSize && size <= kMaxPixelSize))
    throw Error("size: " + exact_number(size) + " px is outside " + exact_number(kMinPixelSize) + " to " + exact_number(kMaxPixelSize));
}

// A font for Python: the face as opened (names, metrics, the source of clones) and a pool of clones for
// the calls that work, one per thread at a time.
class PyFont {
 public:
  explicit PyFont(Font font) : base_(std::move(font)) {}

  Font& base() { return base_; }
  std::mutex& mutex() { return mutex_; }

  // A clone for one call, returned to the pool when the lease ends, unless the instance changed meanwhile
  // (a render in flight on another thread while set_instance ran): then it is of the old instance, and
  // dropped.
  class Lease {
   public:
    Lease(PyFont& owner) : owner_(owner) {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      generation_ = owner_.generation_;
      if (!owner_.pool_.empty()) {
        font_ = std::move(owner_.pool_.back());
        owner_.pool_.pop_back();
      } else {
        font_ = std::make_unique<Font>(owner_.base_.clone());
      }
    }
    ~Lease() {
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      if (generation_ == owner_.generation_) owner_.pool_.push_back(std::move(font_));
    }
    Font& operator*() { return *font_; }

   private:
    PyFont& owner_;
    std::unique_ptr<Font> font_;
    std::uint64_t generation_ = 0;
  };

  // Changing the instance invalidates the clones, those in the pool and those leased.
  void set_instance(const std::optional<std::string>& variations, std::optional<int> named_instance) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (named_instance) base_.set_named_instance(*named_instance);
    if (variations) base_.set_variations(*variations);
    pool_.clear();
    ++generation_;
  }

 private:
  Font base_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Font>> pool_;
  std::uint64_t generation_ = 0;  // set_instance calls so far
};

GlyphOptions render_options(const std::string& engine, const std::string& flatten, double tolerance, const std::optional<std::string>& fill,
                       const std::string& hinting, const std::string& freetype_overlap, std::optional<std::pair<int, int>> canvas,
                       std::optional<std::pair<double, double>> origin) {
  GlyphOptions o;
  o.engine = parse_name(kEngineNames, engine, "engine");
  o.flattening = flattening_of(flatten, tolerance);
  o.fill = fill_of(fill);
  o.hinting = hinting_of(hinting);
  o.freetype_overlap = overlap_of(freetype_overlap);
  if (origin && !canvas) throw Error("origin goes with canvas=(width, height)");
  if (canvas) {
    o.canvas = canvas;
    if (origin) o.origin = {origin->first, origin->second};
  }
  return o;
}

// GlyphImage, the ndarray subclass that render and render_many return, is defined here rather than in
// Python, so that making one costs no Python call: numpy calls a subclass's __array_finalize__ for every
// new array, and a Python class would keep origin and box in a dict made per image. Its origin and box are
// kept as numbers behind ndarray's fields and made into tuples when they are read.
struct ImagePlace {
  double origin[2];
  double box[4];
  double advance;
  bool has_origin, has_box;  // false in an array viewed as a GlyphImage from a plain one: None
  // The layout they were made for: numpy changes a transpose's shape after __array_finalize__, so the
  // getters answer None once the array's rows and columns are no longer these.
  Py_intptr_t rows, columns, row_stride, column_stride;
};
PyTypeObject* glyph_image_type;  // owned by the module, which holds it as GlyphImage
Py_ssize_t place_offset;         // where ImagePlace sits in a GlyphImage: after ndarray's fields

ImagePlace& place_of(PyObject* image) { return *reinterpret_cast<ImagePlace*>(reinterpret_cast<char*>(image) + place_offset); }

void remember_layout(PyObject* image, ImagePlace& p) {
  const auto* a = py::detail::array_proxy(image);
  if (a->nd != 2) {
    p.has_origin = p.has_box = false;
    return;
  }
  p.rows = a->dimensions[0], p.columns = a->dimensions[1], p.row_stride = a->strides[0], p.column_stride = a->strides[1];
}

bool layout_kept(PyObject* image, const ImagePlace& p) {
  const auto* a = py::detail::array_proxy(image);
  return a->nd == 2 && a->dimensions[0] == p.rows && a->dimensions[1] == p.columns && a->strides[0] == p.row_stride &&
         a->strides[1] == p.column_stride;
}

PyObject* image_origin(PyObject* self, void*) {
  const ImagePlace& p = place_of(self);
  if (!p.has_origin || !layout_kept(self, p)) Py_RETURN_NONE;
  return Py_BuildValue("(dd)", p.origin[0], p.origin[1]);
}

PyObject* image_box(PyObject* self, void*) {
  const ImagePlace& p = place_of(self);
  if (!p.has_box || !layout_kept(self, p)) Py_RETURN_NONE;
  return Py_BuildValue("(dddd)", p.box[0], p.box[1], p.box[2], p.box[3]);
}

PyObject* image_bearings(PyObject* self, void*) {
  const ImagePlace& p = place_of(self);
  if (!p.has_box || !layout_kept(self, p)) Py_RETURN_NONE;
  return Py_BuildValue("(dd)", p.box[0] - p.origin[0], p.origin[1] - p.box[1]);
}

PyObject* image_advance(PyObject* self, void*) {
  const ImagePlace& p = place_of(self);
  if (!p.has_origin || !layout_kept(self, p)) Py_RETURN_NONE;
  return PyFloat_FromDouble(p.advance);
}

// Copies, whole views and ufunc results of a GlyphImage keep its origin and box; a slice that keeps rows
// and columns as they are (image[y0:y1, x0:x1]) has them moved by its corner, so that they stay where
// the pen and the ink are on it; any other array made from one (a transpose, a strided view, a reshape)
// has none.
PyObject* image_array_finalize(PyObject* self, PyObject* from) {
  if (!PyObject_TypeCheck(from, glyph_image_type)) {
    place_of(self) = ImagePlace{};
    Py_RETURN_NONE;
  }
  ImagePlace p = place_of(from);
  const auto* a = py::detail::array_proxy(self);
  const auto* b = py::detail::array_proxy(from);
  const bool same_shape = a->nd == 2 && b->nd == 2 && a->dimensions[0] == b->dimensions[0] && a->dimensions[1] == b->dimensions[1];
  if (!same_shape) {
    const bool slice = a->nd == 2 && b->nd == 2 && a->strides[0] == b->strides[0] && a->strides[1] == b->strides[1] && b->strides[1] == 1 &&
                       a->data >= b->data && a->data < b->data + b->dimensions[0] * b->strides[0];
    if (slice) {
      const std::ptrdiff_t offset = a->data - b->data;
      const double dy = static_cast<double>(offset / b->strides[0]), dx = static_cast<double>(offset % b->strides[0]);
      p.origin[0] -= dx, p.origin[1] -= dy;
      p.box[0] -= dx, p.box[2] -= dx, p.box[1] -= dy, p.box[3] -= dy;
    } else {
      p = ImagePlace{};
    }
  }
  remember_layout(self, p);
  place_of(self) = p;
  Py_RETURN_NONE;
}

// A heap type's instances hold a reference to it, which ndarray's dealloc does not drop.
void image_dealloc(PyObject* self) {
  PyTypeObject* type = Py_TYPE(self);
  py::detail::npy_api::get().PyArray_Type_->tp_dealloc(self);
  Py_DECREF(type);
}

PyGetSetDef image_getset[] = {
    {"origin", image_origin, nullptr, "(x, y): the pen's position on the image, pixels, y down", nullptr},
    {"box", image_box, nullptr, "(x0, y0, x1, y1): the outline's control box on the image; None for an empty glyph", nullptr},
    {"advance", image_advance, nullptr, "the pen's horizontal advance, pixels (unrounded unless hinted)", nullptr},
    {"bearings", image_bearings, nullptr, "(x, y): the box's left edge right of the pen, its top above the baseline, pixels; None for an empty glyph",
     nullptr},
    {nullptr, nullptr, nullptr, nullptr, nullptr}};
PyMethodDef image_methods[] = {{"__array_finalize__", image_array_finalize, METH_O, nullptr}, {nullptr, nullptr, 0, nullptr}};

py::object make_glyph_image_type() {
  PyTypeObject* ndarray = py::detail::npy_api::get().PyArray_Type_;
  place_offset = (ndarray->tp_basicsize + alignof(ImagePlace) - 1) / alignof(ImagePlace) * alignof(ImagePlace);
  static PyType_Slot slots[] = {
      {Py_tp_doc, const_cast<char*>("A glyph's coverage: a numpy uint8 array (H, W) over glyphscan's own buffer (no copy), with "
                                    "origin (x, y), the pen's position on the image, and box (x0, y0, x1, y1), the outline's "
                                    "control box on it (None for an empty glyph); pixels, y down.")},
      {Py_tp_getset, image_getset},
      {Py_tp_methods, image_methods},
      {Py_tp_dealloc, reinterpret_cast<void*>(image_dealloc)},
      {0, nullptr}};
  static PyType_Spec spec = {"glyphscan.GlyphImage", static_cast<int>(place_offset + sizeof(ImagePlace)), 0, Py_TPFLAGS_DEFAULT, slots};
  auto type = py::reinterpret_steal<py::object>(PyType_FromSpecWithBases(&spec, py::make_tuple(py::handle(reinterpret_cast<PyObject*>(ndarray))).ptr()));
  if (!type) throw py::error_already_set();
  glyph_image_type = reinterpret_cast<PyTypeObject*>(type.ptr());
  return type;
}

py::object glyph_image(GlyphImage&& g) {
  auto* owned = new GrayImage(std::move(g.image));
  py::capsule free_it(owned, [](void* p) { delete static_cast<GrayImage*>(p); });
  auto& api = py::detail::npy_api::get();
  Py_intptr_t shape[2] = {owned->height(), owned->width()}, strides[2] = {owned->width(), 1};
  auto image = py::reinterpret_steal<py::object>(api.PyArray_NewFromDescr_(glyph_image_type, py::dtype::of<std::uint8_t>().release().ptr(), 2, shape,
                                                                           strides, owned->pixels().data(),
                                                                           py::detail::npy_api::NPY_ARRAY_WRITEABLE_, nullptr));
  if (!image) throw py::error_already_set();
  api.PyArray_SetBaseObject_(image.ptr(), free_it.release().ptr());  // the array owns the buffer now
  const Rect& b = g.ink_box;
  ImagePlace& p = place_of(image.ptr());
  p = {{g.origin.x, g.origin.y}, {b.x0, b.y0, b.x1, b.y1}, g.advance, true, !b.empty(), 0, 0, 0, 0};
  remember_layout(image.ptr(), p);
  return image;
}

// A glyph as Python names it: a one-character str (through the font's character map) or a glyph index.
unsigned glyph_of(PyFont& f, py::handle glyph) {
  if (PyUnicode_Check(glyph.ptr())) {
    if (PyUnicode_GetLength(glyph.ptr()) != 1)
      throw Error("glyph: " + py::repr(glyph).cast<std::string>() + " is not one character (give a glyph index as an int)");
    const auto c = static_cast<char32_t>(PyUnicode_ReadChar(glyph.ptr(), 0));
    const unsigned index = f.base().glyph_index(c);
    if (index == 0) {  // the CLI refuses it too: .notdef drawn for a character is a silent wrong answer
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
      throw Error("glyph: " + py::repr(glyph).cast<std::string>() + " (" + code + ") is not in '" + f.base().name() +
                  "' (give glyph index 0 for its .notdef)");
    }
    return index;
  }
  if (!PyIndex_Check(glyph.ptr()))
    throw py::type_error("glyph: " + py::repr(glyph).cast<std::string>() + " is neither one character nor a glyph index");
  auto as_int = py::reinterpret_steal<py::object>(PyNumber_Index(glyph.ptr()));  // numpy's integers too
  if (!as_int) throw py::error_already_set();
  int overflow = 0;
  const long index = PyLong_AsLongAndOverflow(as_int.ptr(), &overflow);
  if (overflow) throw Error("glyph index " + py::repr(glyph).cast<std::string>() + " is out of range for '" + f.base().name() + "'");
  f.base().check_glyph_index(index);
  return static_cast<unsigned>(index);
}

std::vector<unsigned> glyphs_of(PyFont& f, const py::iterable& glyphs) {
  std::vector<unsigned> out;
  for (py::handle g : glyphs) out.push_back(glyph_of(f, g));
  return out;
}

std::vector<Font> text_fonts(std::vector<PyFont*>& fonts) {
  std::vector<Font> out;
  for (PyFont* f : fonts) {
    std::lock_guard<std::mutex> lock(f->mutex());
    out.push_back(f->base().clone());
  }
  return out;
}

std::vector<Vec2> points_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw Error("points: an array of shape (n, 2) is needed");
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1)};
  return out;
}

py::array_t<double> array_of(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = points[i].x;
    w(static_cast<py::ssize_t>(i), 1) = points[i].y;
  }
  return a;
}

Bezier bezier_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  Bezier b{points_of(a)};
  if (b.points.size() < 2 || b.degree() > kMaxBezierDegree)
    throw Error("bezier: 2 to " + std::to_string(kMaxBezierDegree + 1) + " control points are needed");
  return b;
}

// A corpus job's options from glyphscan.corpus's keyword arguments (a dict of the ones given; the rest keep
// the command line's defaults, so that the records are the CLI's).
template <class T>
std::optional<T> option(const py::dict& d, const char* key) {
  if (!d.contains(key) || d[key].is_none()) return std::nullopt;
  return d[key].cast<T>();
}

CorpusOptions corpus_options(const py::dict& d) {
  CorpusOptions o;
  if (const auto sizes = option<std::vector<double>>(d, "sizes")) {
    for (const double s : *sizes) check_size(s);
    o.compare.sizes = o.diff.sizes = *sizes;
  }
  if (const auto phases = option<int>(d, "phases")) {
    if (*phases < 1 || *phases > 64) throw Error("phases: " + std::to_string(*phases) + " is outside 1 to 64");
    o.compare.phases = *phases;
  }
  o.compare.truth = option<bool>(d, "truth").value_or(false);
  o.compare.flattening = o.diff.flattening = flattening_of(option<std::string>(d, "flatten").value_or("exact"),
                                                           option<double>(d, "tolerance").value_or(kDefaultTolerancePx));
  o.compare.fill = fill_of(option<std::string>(d, "fill"));
  o.compare.hinting = hinting_of(option<std::string>(d, "hinting").value_or("none"));
  o.compare.freetype_overlap = overlap_of(option<std::string>(d, "freetype_overlap").value_or("auto"));
  o.compare.jobs = std::clamp(option<int>(d, "jobs").value_or(1), 1, kMaxJobs);
  const auto max_diff = option<long>(d, "max_diff");
  const auto mean_diff = option<double>(d, "mean_diff");
  if (max_diff && (*max_diff < 0 || *max_diff > 255)) throw Error("max_diff: " + std::to_string(*max_diff) + " is outside 0 to 255");
  if (mean_diff && !(*mean_diff >= 0 && *mean_diff <= 255)) throw Error("mean_diff: " + exact_number(*mean_diff) + " is outside 0 to 255");
  o.compare_max_diff = max_diff;
  o.compare_mean_diff = mean_diff;
  o.diff.max_diff = static_cast<int>(max_diff.value_or(0));
  o.diff.mean_diff = mean_diff;
  if (const auto checks = option<std::vector<std::string>>(d, "checks")) {
    o.lint.checks.clear();
    for (const std::string& c : *checks) {
      if (!kLintChecks.count(c)) throw Error("checks: '" + c + "' is not a check");
      o.lint.checks.insert(c);
    }
  }
  o.lint.kink_max_deg = option<double>(d, "kink_angle").value_or(o.lint.kink_max_deg);
  o.lint.kink_min_deg = option<double>(d, "kink_min").value_or(o.lint.kink_min_deg);
  o.info_chars = option<bool>(d, "chars").value_or(false);
  if (const auto records = option<std::string>(d, "records")) {
    if (*records != "full" && *records != "summary") throw Error("records: '" + *records + "' is not one of full, summary");
    o.reports = *records == "full";
  }
  for (const std::string& w : option<std::vector<std::string>>(d, "text").value_or(std::vector<std::string>{}))
    o.diff.words.push_back(decode_utf8(w).text);
  if (const auto size = option<double>(d, "word_size")) {
    check_size(*size);
    o.diff.word_size_px = *size;
  }
  const std::string hinting = option<std::string>(d, "hinting").value_or("none");
  o.diff.old_hinting = hinting_of(option<std::string>(d, "old_hinting").value_or(hinting));
  o.diff.new_hinting = hinting_of(option<std::string>(d, "new_hinting").value_or(hinting));
  return o;
}

}  // namespace

PYBIND11_MODULE(_glyphscan, m) {
  m.doc() = "glyphscan's C++ core; import glyphscan instead.";
  py::register_exception<Error>(m, "Error", PyExc_ValueError);
  m.add_object("GlyphImage", make_glyph_image_type());

  py::class_<PyFont>(m, "Font")
      .def(py::init([](const std::string& path, int face_index) {
             return std::make_unique<PyFont>(Font::open(path, face_index, FontNeeds::OutlinesOrColor));
           }),
           py::arg("path"), py::arg("face_index") = 0, py::call_guard<py::gil_scoped_release>())
      .def_static("from_bytes",
                  [](py::bytes data, int face_index) {
                    const std::string bytes = data;
                    auto owned = std::make_shared<const std::vector<std::uint8_t>>(bytes.begin(), bytes.end());
                    return std::make_unique<PyFont>(Font::from_memory(owned, "<bytes>", face_index, FontNeeds::OutlinesOrColor));
                  },
                  py::arg("data"), py::arg("face_index") = 0)
      .def_static("default", [] { return std::make_unique<PyFont>(Font::open_default()); })
      .def("set_instance", &PyFont::set_instance, py::arg("variations") = py::none(), py::arg("named_instance") = py::none())
      .def_property_readonly("name", [](PyFont& f) { return f.base().name(); })
      .def_property_readonly("family", [](PyFont& f) { return std::string(f.base().face()->family_name ? f.base().face()->family_name : ""); })
      .def_property_readonly("style", [](PyFont& f) { return std::string(f.base().face()->style_name ? f.base().face()->style_name : ""); })
      .def_property_readonly("format", [](PyFont& f) { return f.base().format(); })
      .def_property_readonly("num_glyphs", [](PyFont& f) { return f.base().num_glyphs(); })
      .def_property_readonly("face_index", [](PyFont& f) { return f.base().face_index(); })
      .def_property_readonly("face_count", [](PyFont& f) { return f.base().face_count(); })
      .def_property_readonly("units_per_em", [](PyFont& f) { return f.base().metrics().units_per_em; })
      .def_property_readonly("instance", [](PyFont& f) { return f.base().instance_label(); })
      .def_property_readonly("axes",
                             [](PyFont& f) {
                               py::list out;
                               for (const Font::Axis& a : f.base().axes()) {
                                 py::dict d;
                                 d["tag"] = a.tag;
                                 d["min"] = a.minimum;
                                 d["default"] = a.default_value;
                                 d["max"] = a.maximum;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly("named_instances", [](PyFont& f) { return f.base().named_instances(); })
      .def("glyph_index", [](PyFont& f, std::uint32_t c) { return f.base().glyph_index(static_cast<char32_t>(c)); }, py::arg("codepoint"))
      .def("glyph_name",
           [](PyFont& f, long glyph) {
             f.base().check_glyph_index(glyph);
             return f.base().glyph_name(static_cast<unsigned>(glyph));
           },
           py::arg("glyph"))
      .def("_glyphs", &glyphs_of, py::arg("glyphs"))
      .def("_render",
           [](PyFont& f, py::handle glyph_name, double size, const std::string& engine, const std::string& flatten, double tolerance,
              std::optional<std::string> fill, const std::string& hinting, const std::string& freetype_overlap,
              std::optional<std::pair<int, int>> canvas, std::optional<std::pair<double, double>> origin) {
             const unsigned glyph = glyph_of(f, glyph_name);
             const GlyphOptions options = render_options(engine, flatten, tolerance, fill, hinting, freetype_overlap, canvas, origin);
             check_size(size);
             GlyphImage g;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               g = render_glyph(*font, glyph, size, options);
             }
             return glyph_image(std::move(g));
           })
      .def("_render_many",
           [](PyFont& f, const py::iterable& glyph_names, double size, const std::string& engine, const std::string& flatten,
              double tolerance, std::optional<std::string> fill, const std::string& hinting, const std::string& freetype_overlap) {
             const std::vector<unsigned> glyphs = glyphs_of(f, glyph_names);
             const GlyphOptions options = render_options(engine, flatten, tolerance, fill, hinting, freetype_overlap, std::nullopt, std::nullopt);
             check_size(size);
             std::vector<GlyphImage> images;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               images = render_glyphs(*font, glyphs, size, options);
             }
             py::list out;
             for (GlyphImage& g : images) out.append(glyph_image(std::move(g)));
             return out;
           })
      .def("_sdf",
           [](PyFont& f, py::handle glyph_name, double size, double spread, const std::string& engine, const std::string& hinting) {
             const unsigned glyph = glyph_of(f, glyph_name);
             const Engine e = parse_name(kEngineNames, engine, "engine");
             const Hinting h = hinting_of(hinting);
             check_size(size);
             GlyphField field;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               field = render_glyph_sdf(*font, glyph, size, spread, e, h);
             }
             const py::ssize_t w = field.field.width, ht = field.field.height;
             py::array_t<float> distances({ht, w});
             std::copy(field.field.distances.begin(), field.field.distances.end(), distances.mutable_data());
             py::array_t<std::uint8_t> bytes({ht, w});
             std::copy(field.bytes.pixels().begin(), field.bytes.pixels().end(), bytes.mutable_data());
             return py::make_tuple(distances, bytes, py::make_tuple(field.origin.x, field.origin.y));
           })
      .def("_outline_json",
           [](PyFont& f, py::handle glyph_name, double size, const std::string& hinting, double tolerance) {
             const unsigned glyph = glyph_of(f, glyph_name);
             check_size(size);
             const Hinting h = hinting_of(hinting);
             py::gil_scoped_release release;
             PyFont::Lease font(f);
             return inspect_json(inspect_glyph(*font, glyph, size, h, tolerance));
           })
      .def("_lint_json",
           [](PyFont& f, std::optional<std::vector<unsigned>> glyphs, std::optional<std::vector<std::string>> checks, double kink_angle,
              double kink_min, int jobs) {
             LintOptions o;
             if (checks) {
               o.checks.clear();
               for (const std::string& c : *checks) {
                 if (!kLintChecks.count(c)) throw Error("checks: '" + c + "' is not a check");
                 o.checks.insert(c);
               }
             }
             o.kink_max_deg = kink_angle;
             o.kink_min_deg = kink_min;
             py::gil_scoped_release release;
             std::lock_guard<std::mutex> lock(f.mutex());
             std::vector<unsigned> all;
             if (glyphs) {
               for (unsigned g : *glyphs) f.base().check_glyph_index(g);
               all = *glyphs;
             } else {
               for (int g = 0; g < f.base().num_glyphs(); ++g) all.push_back(static_cast<unsigned>(g));
             }
             const std::vector<LintResult> results = lint_font(f.base(), all, o, jobs);
             JsonWriter j;
             lint_report_json(j, f.base(), all, o, results);
             return j.str();
           })
      .def("_metrics",
           [](PyFont& f, py::handle glyph_name, double size, const std::string& hinting) {
             const unsigned glyph = glyph_of(f, glyph_name);
             check_size(size);
             const Hinting h = hinting_of(hinting);
             GlyphMetrics m;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               (*font).set_pixel_size(size);
               (*font).load_outline(glyph, h);
               m = (*font).loaded_metrics();
             }
             py::dict d;
             d["advance"] = m.advance_px;
             const Rect& b = m.bbox_px;
             d["bearing_x"] = b.empty() ? 0.0 : b.x0;
             d["bearing_y"] = b.empty() ? 0.0 : -b.y0;
             d["width"] = b.empty() ? 0.0 : b.width();
             d["height"] = b.empty() ? 0.0 : b.height();
             d["box"] = b.empty() ? py::object(py::none()) : py::object(py::make_tuple(b.x0, b.y0, b.x1, b.y1));
             return d;
           })
      .def("_info_json",
           [](PyFont& f, bool chars) {
             py::gil_scoped_release release;
             PyFont::Lease font(f);
             return font_info_json(*font, font_info(*font), chars);
           })
      .def("_atlas",
           [](PyFont& f, const std::u32string& chars, std::vector<unsigned> glyphs, double size, const std::string& mode, double spread,
              int padding, bool pot, int max_width, const std::string& hinting) {
             check_size(size);
             AtlasOptions o;
             o.characters = chars;
             o.glyphs = std::move(glyphs);
             o.size_px = size;
             if (mode != "gray" && mode != "sdf") throw Error("mode: '" + mode + "' is not one of gray, sdf");
             o.sdf = mode == "sdf";
             o.spread_px = spread;
             o.padding_px = padding;
             o.power_of_two = pot;
             o.max_width_px = max_width;
             o.hinting = hinting_of(hinting);
             Atlas atlas;
             std::string layout;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               atlas = build_atlas(*font, o);
               layout = atlas_json(atlas, *font, "");
             }
             const py::ssize_t w = atlas.image.width(), h = atlas.image.height();
             py::array_t<std::uint8_t> image({h, w});
             std::copy(atlas.image.pixels().begin(), atlas.image.pixels().end(), image.mutable_data());
             return py::make_tuple(image, layout);
           })
      .def("_shape",
           [](PyFont& f, const std::u32string& text, double size, const std::string& features, const std::string& direction,
              const std::string& script, const std::string& language, const std::string& hinting) {
             check_size(size);
             TextOptions o;
             o.size_px = size;
             o.features = features;
             o.direction = direction;
             o.script = script;
             o.language = language;
             o.hinting = hinting_of(hinting);
             std::vector<GlyphPosition> glyphs;
             {
               py::gil_scoped_release release;
               PyFont::Lease font(f);
               glyphs = shape_text(*font, text, o);
             }
             py::list out;
             for (const GlyphPosition& g : glyphs) {
               py::dict d;
               d["glyph_id"] = g.glyph;
               d["cluster"] = g.cluster;
               d["x_advance"] = g.x_advance;
               d["y_advance"] = g.y_advance;
               d["x_offset"] = g.x_offset;
               d["y_offset"] = g.y_offset;
               out.append(d);
             }
             return out;
           })
      .def("_compare_json", [](PyFont& f, std::vector<double> sizes, int phases, bool truth, std::optional<std::vector<unsigned>> glyphs,
                               const std::string& flatten, double tolerance, std::optional<std::string> fill, const std::string& hinting,
                               const std::string& freetype_overlap, int jobs) {
        CompareOptions o;
        if (!sizes.empty()) o.sizes = sizes;
        for (double s : o.sizes) check_size(s);
        if (phases < 1 || phases > 64) throw Error("phases: " + std::to_string(phases) + " is outside 1 to 64");
        o.phases = phases;
        o.truth = truth;
        o.flattening = flattening_of(flatten, tolerance);
        o.fill = fill_of(fill);
        o.hinting = hinting_of(hinting);
        o.freetype_overlap = overlap_of(freetype_overlap);
        o.jobs = jobs;
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(f.mutex());
        if (glyphs) {
          for (unsigned g : *glyphs) f.base().check_glyph_index(g);
          o.glyphs = *glyphs;
        }
        const CompareReport report = compare_font(f.base(), o);
        JsonWriter j;
        compare_report_json(j, f.base(), o, report);
        return j.str();
      });

  m.def("_corpus_record", [](const std::string& command, const std::string& font, const std::string& new_font, const py::dict& options) {
    const CorpusCommand c = parse_name(kCorpusCommandNames, command, "command");
    const CorpusOptions o = corpus_options(options);
    py::gil_scoped_release release;
    return corpus_record(c, CorpusFont{font, new_font}, o).json;
  });
  m.def("_corpus_fonts", [](const std::string& folder_or_list) { return corpus_fonts(folder_or_list); });
  m.def("_corpus_pairs", [](const std::string& old_folder, const std::string& new_folder) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const CorpusFont& f : corpus_pairs(old_folder, new_folder)) out.emplace_back(f.path, f.new_path);
    return out;
  });

  m.def("_render_text",
        [](const std::u32string& text, std::vector<PyFont*> fonts, const py::dict& options) {
          TextOptions o;
          auto get = [&](const char* key) { return options[key]; };
          o.size_px = get("size").cast<double>();
          check_size(o.size_px);
          if (!get("width").is_none()) o.width = get("width").cast<double>();
          if (!get("height").is_none()) o.height = get("height").cast<double>();
          o.align = align_of(get("align").cast<std::string>());
          o.line_height = get("line_height").cast<double>();
          o.features = get("features").cast<std::string>();
          o.direction = get("direction").cast<std::string>();
          o.script = get("script").cast<std::string>();
          o.language = get("language").cast<std::string>();
          o.hinting = hinting_of(get("hinting").cast<std::string>());
          o.tab_width = get("tab_width").cast<double>();
          const std::vector<double> margin = get("margin").cast<std::vector<double>>();
          if (margin.empty() || margin.size() > 4) throw Error("margin: 1 to 4 numbers are needed (CSS order: top right bottom left)");
          const double top = margin[0], right = margin.size() > 1 ? margin[1] : top, bottom = margin.size() > 2 ? margin[2] : top,
                       left = margin.size() > 3 ? margin[3] : right;
          o.margin[0] = top, o.margin[1] = right, o.margin[2] = bottom, o.margin[3] = left;
          if (!get("canvas").is_none()) o.canvas = get("canvas").cast<std::pair<int, int>>();
          o.fg = parse_color(get("fg").cast<std::string>());
          o.bg = parse_color(get("bg").cast<std::string>());
          const std::string blend = get("blend").cast<std::string>();
          if (blend == "linear") o.blend = Blend::Linear;
          else if (blend != "srgb") throw Error("blend: '" + blend + "' is not one of srgb, linear");
          o.darken = get("darken").cast<bool>();
          o.palette = get("palette").cast<int>();
          o.jobs = get("jobs").cast<int>();
          const bool fallback = get("fallback").cast<bool>();
          RgbaImage image;
          TextLayout layout;
          std::vector<char32_t> without;
          {
            py::gil_scoped_release release;
            std::vector<Font> chain = text_fonts(fonts);
            if (chain.empty()) chain.push_back(Font::open_default());
            // Characters the fonts given do not have: the system's fonts join the chain, as render does.
            without = fallback ? add_fallback_fonts(chain, text) : characters_without_font(chain, text);
            layout = layout_text(chain, text, o);
            image = render_text(chain, layout, o).to_rgba();
          }
          py::list glyphs;
          for (const PlacedGlyph& g : layout.glyphs) {
            py::dict d;
            d["font"] = g.font;
            d["glyph_id"] = g.glyph;
            d["x"] = g.x;
            d["y"] = g.y;
            d["cluster"] = g.cluster;
            d["rotated"] = g.rotated;
            glyphs.append(d);
          }
          py::dict info;
          info["glyphs"] = glyphs;
          info["line_widths"] = layout.line_widths;
          info["line_x"] = layout.line_x;
          py::list boxes;
          for (const Rect& b : layout.line_boxes) boxes.append(py::make_tuple(b.x0, b.y0, b.x1, b.y1));
          info["line_boxes"] = boxes;
          info["line_spacing"] = layout.line_spacing;
          info["width"] = layout.width;
          info["height"] = layout.height;
          info["missing"] = layout.missing;
          info["controls"] = layout.controls;
          info["missing_characters"] = without.empty() ? std::string() : describe_characters(without);
          return py::make_tuple(rgba_array(std::move(image)), info);
        });

  py::module_ curves = m.def_submodule("curves", "The lecture's curve toolkit on numpy arrays of points (shape (n, 2)).");
  curves.def("bezier", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& control, const std::vector<double>& ts) {
    const Bezier b = bezier_of(control);
    std::vector<Vec2> out;
    for (double t : ts) out.push_back(eval(b, t));
    return array_of(out);
  });
  curves.def("de_casteljau", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& control, double t) {
    py::list levels;
    for (const std::vector<Vec2>& level : de_casteljau_pyramid(bezier_of(control), t)) levels.append(array_of(level));
    return levels;
  });
  curves.def("split", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& control, double t) {
    const auto [a, b] = split(bezier_of(control), t);
    return py::make_tuple(array_of(a.points), array_of(b.points));
  });
  curves.def("hermite", [](std::pair<double, double> p0, std::pair<double, double> p1, std::pair<double, double> t0,
                           std::pair<double, double> t1, const std::vector<double>& ts) {
    const Hermite h{{p0.first, p0.second}, {p1.first, p1.second}, {t0.first, t0.second}, {t1.first, t1.second}};
    std::vector<Vec2> out;
    for (double t : ts) out.push_back(eval(h, t));
    return array_of(out);
  });
  curves.def("catmull_rom", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& points, double tension, bool closed,
                               int samples) {
    if (samples < 2 || samples > 100000) throw Error("samples: " + std::to_string(samples) + " is outside 2 to 100000");
    std::vector<Vec2> out;
    for (const Hermite& h : catmull_rom(points_of(points), tension, closed))
      for (int i = out.empty() ? 0 : 1; i < samples; ++i) out.push_back(eval(h, static_cast<double>(i) / (samples - 1)));
    return array_of(out);
  });
  curves.def("chaikin", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& points, int iterations, bool closed) {
    if (iterations < 0 || iterations > 10) throw Error("iterations: " + std::to_string(iterations) + " is outside 0 to 10");
    return array_of(chaikin(points_of(points), iterations, closed));
  });
  curves.def("intersect", [](const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                             const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
    const std::vector<Intersection> hits = intersect(bezier_of(a), bezier_of(b));
    py::array_t<double> out({static_cast<py::ssize_t>(hits.size()), py::ssize_t{4}});
    auto w = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < hits.size(); ++i) {
      const auto k = static_cast<py::ssize_t>(i);
      w(k, 0) = hits[i].t;
      w(k, 1) = hits[i].u;
      w(k, 2) = hits[i].point.x;
      w(k, 3) = hits[i].point.y;
    }
    return out;
  });
}
