#pragma once
// A small streaming JSON writer for glyphscan's reports (compare, bench, inspect, lint): objects, arrays,
// numbers, strings with full escaping; non-finite numbers become null. Indented two spaces per level, with
// arrays of scalars and small objects kept on one line when `compact` is asked for.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "glyphscan/raster/names.hpp"  // exact_number

namespace glyphscan {

class JsonWriter {
 public:
  // Indented (reports), or all on one line (a JSON Lines record: compact, no spaces, one newline at the end).
  enum class Layout { Indented, OneLine };
  explicit JsonWriter(Layout layout = Layout::Indented) : one_line_(layout == Layout::OneLine) {}
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(unsigned v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b);
  JsonWriter& null();
  // key + value in one call.
  template <class T>
  JsonWriter& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }
  // The document so far; complete once every object and array is closed.
  const std::string& str() const { return out_; }

 private:
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  void before_value();
  void newline();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
  bool one_line_;
};

std::string json_escape(std::string_view s);

}  // namespace glyphscan
