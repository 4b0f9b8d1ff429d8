#pragma once
// The exact sweep (src/raster/sweep.cpp): a band's edges joined into chains and swept in slabs, so that
// only the filled region's boundary is deposited, exact where contours overlap. Private to the library.
#include <cstdint>
#include <vector>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"
#include "raster/accumulator.hpp"

namespace glyphscan::raster_detail {

class ExactSweep {
 public:
  // A fill's work allowance (kExactBudget, raster.hpp), shared by its bands.
  void start_fill(double budget) { exact_budget_ = budget; }
  // Sweeps the band of `acc` at (x0, y0) of the canvas, deposits the region's boundary and resolves it.
  // `clip`: some edge may leave the band. Past the allowance the rest of the band is accumulated as it is.
  template <unsigned Mode>
  void fill_band(const Polygons& polygons, FillRule rule, Accumulator& acc, GrayImage& canvas, int x0, int y0, bool clip);

 private:
  struct SweepEdge {
    double xa, ya, xb, yb;  // ya < yb; x at ya and at yb
    double per_y;           // 1 / (yb - ya), infinite for an edge a denormal high
    double x_at(double y) const noexcept;
  };
  static constexpr std::uint32_t kOpenChain = 0xffffffff;
  struct Chain {  // edges of a contour end to end, going one way: sweep_edges_[first, end), top to bottom
    std::uint32_t first, end;  // end is kOpenChain while the chain is being built
    double ya, yb;             // its heights
    double x_lo, x_hi;         // its x span
    int dir;                   // +1 going down, -1 up
    std::uint32_t at;          // the sweep: its first edge reaching below the slab's top
    std::uint32_t run_at;      // its first edge not wholly above run_top
    double run_top;            // where its current run (of one sign) began
    int run_sign;              // +1 where it enters the filled region going right, -1 where it leaves, 0 neither
    double key;                // its x at the slab's mid-height
    // The neighbour on its right it was last found to keep its order with (kOpenChain: none), down to
    // kept_until, where its edge kept_edge and the neighbour's kept_edge_right are.
    std::uint32_t kept_with;
    double kept_until;
    std::uint32_t kept_edge, kept_edge_right;
  };
  void build_chains(const Polygons& polygons, const Accumulator& acc, int x0, int y0, bool clip);
  double chain_x(const Chain& c, double y) const noexcept;
  double first_crossing(const Chain& a, const Chain& b, double from, double top, double until, std::uint32_t& i, std::uint32_t& j,
                        bool& in_order) noexcept;
  template <unsigned Mode>
  void deposit_run(Accumulator& acc, Chain& c, double bottom) noexcept;

  // Scratch of the exact path, kept between calls.
  std::vector<SweepEdge> sweep_edges_;    // the band's edges by chain
  std::vector<Chain> chains_;
  std::vector<std::uint32_t> by_top_;     // the chains by their tops
  std::vector<std::uint32_t> active_;     // the chains spanning the slab, in x order
  double exact_budget_ = 0;               // left for this fill
};

}  // namespace glyphscan::raster_detail
