#include "algorithms/ground/ground_esdf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

constexpr float kFar = 1.0e20f;

/// 1-D squared distance transform of Felzenszwalb & Huttenlocher ("Distance Transforms of
/// Sampled Functions", 2012): d[q] = min_p (q - p)^2 + f[p], exact, O(n).
void transform_1d(const std::vector<float>& f, std::vector<float>& d, std::vector<int>& v,
                  std::vector<float>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;  // no parabola from an unreachable sample
    while (k >= 0) {
      const int p = v[k];
      const float s =
          ((f[q] + float(q) * float(q)) - (f[p] + float(p) * float(p))) / (2.0f * float(q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] =
        k == 0
            ? -std::numeric_limits<float>::infinity()
            : ((f[q] + float(q) * float(q)) - (f[v[k - 1]] + float(v[k - 1]) * float(v[k - 1]))) /
                  (2.0f * float(q - v[k - 1]));
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), kFar);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1] < float(q)) ++j;
    const float dq = float(q - v[j]);
    d[q] = dq * dq + f[v[j]];
  }
}

/// Marks with 2 every 8-connected group of 0 cells that does not touch the rectangle's border
/// and spans at most `max_span` cells in x and in y.
void bridge_small_holes(std::vector<std::uint8_t>& in, int w, int h, int max_span) {
  std::vector<std::int32_t> group, stack;
  std::vector<std::uint8_t> seen(in.size(), 0);
  for (int start = 0; start < w * h; ++start) {
    if (in[start] != 0 || seen[start]) continue;
    group.clear();
    stack.assign(1, start);
    seen[start] = 1;
    bool open = false;  // reaches the border: outside the footprint, not a hole
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      group.push_back(c);
      const int x = c % w, y = c / w;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) open = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int n = nx + w * ny;
          if (in[n] == 0 && !seen[n]) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
    }
    if (!open && x1 - x0 + 1 <= max_span && y1 - y0 + 1 <= max_span)
      for (const int c : group) in[c] = 2;
  }
}

}  // namespace

GroundEsdf::GroundEsdf(std::span<const Eigen::Vector2i> footprint, double resolution_m,
                       int bridged_hole_cells) {
  if (!(resolution_m > 0.0))
    throw std::invalid_argument("GroundEsdf: resolution_m must be > 0, got " +
                                std::to_string(resolution_m));
  if (bridged_hole_cells < 0)
    throw std::invalid_argument("GroundEsdf: bridged_hole_cells must be >= 0, got " +
                                std::to_string(bridged_hole_cells));
  if (footprint.empty()) return;
  Eigen::Vector2i lo = footprint.front(), hi = footprint.front();
  for (const auto& c : footprint) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  min_ = lo;
  size_ = hi - lo + Eigen::Vector2i::Ones();
  const int w = size_.x(), h = size_.y();
  std::vector<std::uint8_t> in(static_cast<std::size_t>(w) * h, 0);
  for (const auto& c : footprint) in[local(c)] = 1;
  // in: 1 footprint, 2 a bridged hole (no edge, not in the field), 0 outside.
  if (bridged_hole_cells > 0) bridge_small_holes(in, w, h, bridged_hole_cells);
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && in[x + w * y]; };

  // Sources: edge cells (a footprint cell with an 8-neighbour outside the footprint).
  std::vector<float> grid(in.size(), kFar);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (in[x + w * y] != 1) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx)
          if ((dx != 0 || dy != 0) && !inside(x + dx, y + dy)) edge = true;
      if (edge) grid[x + w * y] = 0.0f;
    }

  // Separable exact EDT: columns, then rows.
  const int n = std::max(w, h);
  std::vector<float> f(static_cast<std::size_t>(n)), d(static_cast<std::size_t>(n)),
      z(static_cast<std::size_t>(n) + 1);
  std::vector<int> v(static_cast<std::size_t>(n));
  f.resize(h);
  d.resize(h);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = grid[x + w * y];
    transform_1d(f, d, v, z);
    for (int y = 0; y < h; ++y) grid[x + w * y] = d[y];
  }
  f.resize(w);
  d.resize(w);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f[x] = grid[x + w * y];
    transform_1d(f, d, v, z);
    for (int x = 0; x < w; ++x) grid[x + w * y] = d[x];
  }

  distance_.assign(in.size(), -1.0f);
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != 1) continue;
    const float metres = std::sqrt(grid[i]) * static_cast<float>(resolution_m);
    distance_[i] = metres;
    max_distance_ = std::max(max_distance_, static_cast<double>(metres));
  }
}

}  // namespace tabv::algorithms
