#include "glyphscan/raster/outline.hpp"

#include <string>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

void Outline::move_to(Vec2 p) {
  contour_begins_.push_back(static_cast<std::uint32_t>(segments_.size()));
  starts_.push_back(p);
  current_ = p;
}

void Outline::clear() {
  segments_.clear();
  contour_begins_.clear();
  starts_.clear();
  current_ = {};
  fill_rule = FillRule::NonZero;
  overlap = Overlap::Unknown;
}

std::span<const Segment> Outline::contour(std::size_t i) const {
  const std::size_t begin = contour_begins_[i], end = i + 1 < contour_begins_.size() ? contour_begins_[i + 1] : segments_.size();
  return std::span<const Segment>(segments_).subspan(begin, end - begin);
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
