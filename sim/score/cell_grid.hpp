// A uniform grid over boxes in the world frame, stored as compressed rows (CSR): the scorer's
// spatial index for the drivable area and the behaviour metrics' lane lookup. Each box is listed
// in every cell that it reaches once grown by `reach_m`, so a query of the one cell under a point
// finds every box within reach_m of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/world/world.hpp"

namespace bevsim {

class CellGrid {
 public:
  struct Box {
    Vec2 lo, hi;
  };

  // Indexes `boxes` (item i is boxes[i]) in cells of `cell_m`, doubled until the grid has at
  // most `max_cells` cells whatever the map size (trading cell size for memory).
  void build(const std::vector<Box>& boxes, double cell_m, double reach_m, double max_cells = 4.0e6) {
    *this = CellGrid();
    if (boxes.empty()) return;
    reach_m_ = reach_m;
    cell_m_ = cell_m;
    Vec2 lo = boxes[0].lo, hi = boxes[0].hi;
    for (const Box& b : boxes) {
      lo = lo.cwiseMin(b.lo);
      hi = hi.cwiseMax(b.hi);
    }
    origin_ = lo - Vec2::Constant(reach_m_ + cell_m_);
    const Vec2 extent = hi - lo + Vec2::Constant(2.0 * (reach_m_ + cell_m_));
    while ((extent.x() / cell_m_) * (extent.y() / cell_m_) > max_cells) cell_m_ *= 2.0;
    nx_ = static_cast<int>(std::ceil(extent.x() / cell_m_));
    ny_ = static_cast<int>(std::ceil(extent.y() / cell_m_));
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const Box& b : boxes)
      for_cells(b, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
      for_cells(boxes[i], [&](std::size_t c) { items_[fill[c]++] = i; });
  }

  // The items listed in the cell under `p`, as [first, last); none outside the grid.
  std::pair<const std::uint32_t*, const std::uint32_t*> items_at(const Vec2& p) const {
    if (nx_ == 0 || !p.allFinite()) return {nullptr, nullptr};
    const double fx = std::floor((p.x() - origin_.x()) / cell_m_);
    const double fy = std::floor((p.y() - origin_.y()) / cell_m_);
    if (fx < 0.0 || fy < 0.0 || fx >= nx_ || fy >= ny_) return {nullptr, nullptr};
    const std::size_t c = static_cast<std::size_t>(fy) * nx_ + static_cast<std::size_t>(fx);
    return {items_.data() + start_[c], items_.data() + start_[c + 1]};
  }

 private:
  template <class F>
  void for_cells(const Box& b, F&& f) const {
    const int x0 = std::max(0, static_cast<int>(std::floor((b.lo.x() - reach_m_ - origin_.x()) / cell_m_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.lo.y() - reach_m_ - origin_.y()) / cell_m_)));
    const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.hi.x() + reach_m_ - origin_.x()) / cell_m_)));
    const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.hi.y() + reach_m_ - origin_.y()) / cell_m_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * nx_ + x);
  }

  double reach_m_ = 0.0, cell_m_ = 1.0;
  Vec2 origin_{0.0, 0.0};  // world position of the grid's lower-left corner
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // items of cell c are items_[start_[c], start_[c + 1])
  std::vector<std::uint32_t> items_;
};

}  // namespace bevsim
