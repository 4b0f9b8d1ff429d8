#include "glyphscan/outline.hpp"

#include <string>

#include "glyphscan/error.hpp"

namespace glyphscan {

void Outline::move_to(Vec2 p) {
  contour_ends_.push_back(static_cast<std::uint32_t>(segments_.size()));
  starts_.push_back(p);
  current_ = p;
}

// A segment before any move_to starts a contour at the current point (the origin at first): forgiving
// builders keeps them simple and the result well defined.
void Outline::append(SegmentKind kind, Vec2 a, Vec2 b, Vec2 c) {
  if (contour_ends_.empty()) {
    contour_ends_.push_back(0);
    starts_.push_back(current_);
  }
  Segment s;
  s.kind = kind;
  s.p[0] = current_;
  s.p[1] = a;
  s.p[2] = b;
  s.p[3] = c;
  segments_.push_back(s);
  contour_ends_.back() = static_cast<std::uint32_t>(segments_.size());
  current_ = s.end();
}

void Outline::line_to(Vec2 p) { append(SegmentKind::Line, p, {}, {}); }
void Outline::quad_to(Vec2 c, Vec2 p) { append(SegmentKind::Quad, c, p, {}); }
void Outline::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) { append(SegmentKind::Cubic, c1, c2, p); }

void Outline::clear() {
  segments_.clear();
  contour_ends_.clear();
  starts_.clear();
  current_ = {};
  fill_rule = FillRule::NonZero;
}

std::span<const Segment> Outline::contour(std::size_t i) const {
  const std::size_t begin = i == 0 ? 0 : contour_ends_[i - 1];
  return std::span<const Segment>(segments_).subspan(begin, contour_ends_[i] - begin);
}

Rect Outline::control_box() const {
  Rect r;
  for (Vec2 p : starts_) r.include(p);
  for (const Segment& s : segments_)
    for (int k = 1; k <= s.degree(); ++k) r.include(s.p[k]);
  return r;
}

void Outline::translate(Vec2 d) {
  for (Vec2& p : starts_) p += d;
  for (Segment& s : segments_)
    for (int k = 0; k <= s.degree(); ++k) s.p[k] += d;
  current_ += d;
}

void Outline::validate() const {
  if (segments_.size() > kMaxOutlineSegments)
    throw Error("outline has " + std::to_string(segments_.size()) + " segments, over the limit of " +
                std::to_string(kMaxOutlineSegments));
  auto check = [](Vec2 p) {
    if (!is_finite(p)) throw Error("outline has a non-finite coordinate");
    if (std::abs(p.x) > kMaxCoordinatePx || std::abs(p.y) > kMaxCoordinatePx)
      throw Error("outline coordinate (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                  ") is beyond the limit of " + std::to_string(static_cast<long>(kMaxCoordinatePx)) + " px");
  };
  for (Vec2 p : starts_) check(p);
  for (const Segment& s : segments_)
    for (int k = 0; k <= s.degree(); ++k) check(s.p[k]);
}

}  // namespace glyphscan
