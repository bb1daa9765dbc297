#pragma once
// Scan conversion of one triangle onto a pixel grid whose pixel centres are at
// integer coordinates (the camera's convention). A pixel is covered when its
// centre is inside the triangle; centres exactly on an edge go to one side only
// (top-left rule, edge functions evaluated in a canonical vertex order), so
// triangles sharing an edge neither overlap nor leave gaps.
//
// Barycentric coordinates are those of the pixel centre in the 2-D triangle
// (screen space), so anything interpolated with them is piecewise affine, like
// the tracker's warp.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace face::synth {

namespace detail {

// (b − a) × (p − a), computed with the lexicographically smaller endpoint first
// so that the two triangles sharing an edge get exactly opposite values.
inline double edge_function(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double px, double py) {
  const bool swapped = b.x() < a.x() || (b.x() == a.x() && b.y() < a.y());
  const Eigen::Vector2d& p0 = swapped ? b : a;
  const Eigen::Vector2d& p1 = swapped ? a : b;
  const double e = (p1.x() - p0.x()) * (py - p0.y()) - (p1.y() - p0.y()) * (px - p0.x());
  return swapped ? -e : e;
}

// Whether a centre exactly on edge a→b (triangle with positive area) is inside:
// "top" edges (horizontal, interior below in y-down) and "left" edges.
inline bool owns_edge(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return (d.y() == 0.0 && d.x() < 0.0) || d.y() > 0.0;
}

}  // namespace detail

// Calls visit(x, y, l0, l1, l2) for every covered pixel of the width×height
// grid, with l0 + l1 + l2 = 1 the barycentric weights of p0, p1, p2.
// Degenerate (zero-area) and non-finite triangles cover nothing.
template <typename Visit>
void rasterize_triangle(const Eigen::Vector2f& p0, const Eigen::Vector2f& p1, const Eigen::Vector2f& p2, int width,
                        int height, Visit&& visit) {
  Eigen::Vector2d a = p0.cast<double>(), b = p1.cast<double>(), c = p2.cast<double>();
  if (!a.allFinite() || !b.allFinite() || !c.allFinite()) return;
  double area = detail::edge_function(a, b, c.x(), c.y());
  if (area == 0.0) return;
  // Edge functions are positive inside when the triangle is counter-clockwise
  // in y-down pixel axes; flipping the other orientation keeps weights in order.
  const bool flipped = area < 0.0;
  if (flipped) {
    std::swap(b, c);
    area = -area;
  }
  const int x_begin = std::max(0, static_cast<int>(std::ceil(std::min({a.x(), b.x(), c.x()}))));
  const int x_end = std::min(width - 1, static_cast<int>(std::floor(std::max({a.x(), b.x(), c.x()}))));
  const int y_begin = std::max(0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}))));
  const int y_end = std::min(height - 1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}))));
  const bool own_bc = detail::owns_edge(b, c), own_ca = detail::owns_edge(c, a), own_ab = detail::owns_edge(a, b);
  const double inverse_area = 1.0 / area;
  for (int y = y_begin; y <= y_end; ++y) {
    const double py = y;
    for (int x = x_begin; x <= x_end; ++x) {
      const double px = x;
      const double wa = detail::edge_function(b, c, px, py);  // weight of a
      const double wb = detail::edge_function(c, a, px, py);
      const double wc = detail::edge_function(a, b, px, py);
      if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
      if ((wa == 0.0 && !own_bc) || (wb == 0.0 && !own_ca) || (wc == 0.0 && !own_ab)) continue;
      const float la = static_cast<float>(wa * inverse_area), lb = static_cast<float>(wb * inverse_area),
                  lc = static_cast<float>(wc * inverse_area);
      if (flipped)
        visit(x, y, la, lc, lb);
      else
        visit(x, y, la, lb, lc);
    }
  }
}

}  // namespace face::synth
