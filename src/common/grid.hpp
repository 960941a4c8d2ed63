// A dense 2-D grid of cells over a rectangle of the plane. Cell (x, y) covers
// [origin + (x, y) * resolution, origin + (x + 1, y + 1) * resolution); x is the
// column (east), y the row (north). Used by occupancy maps, risk maps and the
// grid searches.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/geometry.hpp"

namespace ranav {

/// Integer cell coordinates.
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
  friend bool operator<(const Cell& a, const Cell& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; }
};

template <class T>
class Grid2D {
 public:
  Grid2D() = default;
  Grid2D(int width, int height, double resolution = 1.0, Vec2 origin = Vec2::Zero(), T fill = T())
      : width_(width), height_(height), resolution_(resolution), origin_(origin),
        data_(static_cast<size_t>(width) * static_cast<size_t>(height), fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  size_t size() const { return data_.size(); }

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool in_bounds(const Cell& c) const { return in_bounds(c.x, c.y); }
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
  size_t index(const Cell& c) const { return index(c.x, c.y); }
  Cell cell_of(size_t i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }

  T& operator()(int x, int y) { return data_[index(x, y)]; }
  const T& operator()(int x, int y) const { return data_[index(x, y)]; }
  T& operator[](const Cell& c) { return data_[index(c)]; }
  const T& operator[](const Cell& c) const { return data_[index(c)]; }
  T& at_index(size_t i) { return data_[i]; }
  const T& at_index(size_t i) const { return data_[i]; }

  /// The cell containing world point p (may be out of bounds).
  Cell world_to_cell(const Vec2& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
  }
  /// The centre of cell c in world coordinates.
  Vec2 cell_center(const Cell& c) const {
    return origin_ + Vec2((c.x + 0.5) * resolution_, (c.y + 0.5) * resolution_);
  }

  void fill(const T& v) { std::fill(data_.begin(), data_.end(), v); }

  /// Moves the grid to `origin`, (dx, dy) cells from where it was: cell (x, y)
  /// takes the value of the old cell (x + dx, y + dy), and `v` where there is
  /// none. In place, rows in the order that reads each before it is overwritten
  /// (a rolling map shifts every few scans; no new grid to allocate and clear).
  void shift(int dx, int dy, const Vec2& origin, const T& v) {
    origin_ = origin;
    if (dx == 0 && dy == 0) return;
    const int x0 = std::max(0, -dx), x1 = std::min(width_, width_ - dx);
    const int y0 = std::max(0, -dy), y1 = std::min(height_, height_ - dy);
    if (x0 >= x1 || y0 >= y1) return fill(v);
    T* d = data_.data();
    const auto move_row = [&](int y) {
      T* row = d + index(0, y);
      const T* src = d + index(x0 + dx, y + dy);
      if (row + x0 < src)
        std::copy(src, src + (x1 - x0), row + x0);
      else
        std::copy_backward(src, src + (x1 - x0), row + x1);
      std::fill(row, row + x0, v);
      std::fill(row + x1, row + width_, v);
    };
    if (dy >= 0)
      for (int y = y0; y < y1; ++y) move_row(y);
    else
      for (int y = y1 - 1; y >= y0; --y) move_row(y);
    std::fill(d, d + index(0, y0), v);
    std::fill(d + index(0, y1), d + data_.size(), v);
  }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<T> data_;
};

}  // namespace ranav
