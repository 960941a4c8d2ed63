#include "perception/local_occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/cell_walk.hpp"
#include "common/error.hpp"
#include "common/resource_limits.hpp"

namespace ranav {

void OccupancyParams::describe(ParamTable& t) {
  t.add("map_mode", mode, "local map: accumulate (log-odds, ray clearing) or ego (box cleared per scan)",
        {"accumulate", "ego"});
  t.add("map_window_m", window_m, "side of the rolling local map (m)", 1, 1000);
  t.add("map_resolution", resolution, "local map cell size (m)", 0.01, 5);
  t.add("map_inflation_m", inflation_m, "obstacle inflation radius of the local map (m)", 0, 10);
  t.add("map_ego_box_half_m", ego_box_half_m, "ego mode: half side of the box cleared per scan (m)", 0, 500);
  t.add("map_l_hit", l_hit, "log-odds added where a ray ends", 0, 20);
  t.add("map_l_miss", l_miss, "log-odds added where a ray passes", -20, 0);
  t.add("map_l_min", l_min, "log-odds lower clamp", -50, 0);
  t.add("map_l_max", l_max, "log-odds upper clamp", 0, 50);
  t.add("map_l_occupied", l_occupied, "log-odds above which a cell is occupied", -50, 50);
  t.add("map_bounds", bounds,
        "xmin,ymin,xmax,ymax: a fixed map's edge, outside which the map is occupied (released EGO: "
        "its fixed map); empty: none");
}

namespace {

/// Reads "xmin,ymin,xmax,ymax" with min < max; throws InputError naming the text.
void parse_bounds(const std::string& text, Vec2& lo, Vec2& hi) {
  double v[4];
  size_t pos = 0;
  for (int i = 0; i < 4; ++i) {
    const size_t end = i < 3 ? text.find(',', pos) : text.size();
    const std::string part = end == std::string::npos ? "" : text.substr(pos, end - pos);
    char* stop = nullptr;
    v[i] = part.empty() ? std::nan("") : std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop != '\0' || !std::isfinite(v[i]))
      throw InputError("occupancy map: map_bounds must be 'xmin,ymin,xmax,ymax', not '" + text + "'");
    pos = end + 1;
  }
  lo = Vec2(v[0], v[1]);
  hi = Vec2(v[2], v[3]);
  if (!(lo.x() < hi.x() && lo.y() < hi.y()))
    throw InputError("occupancy map: map_bounds '" + text + "' needs xmin < xmax and ymin < ymax");
}

}  // namespace

LocalOccupancyMap::LocalOccupancyMap(const OccupancyParams& params) : params_(params) {
  if (params_.mode != "accumulate" && params_.mode != "ego")
    throw InputError("occupancy map: mode must be accumulate or ego, not '" + params_.mode + "'");
  if (!(params_.resolution > 0) || !(params_.window_m >= params_.resolution))
    throw InputError("occupancy map: resolution and window_m must be positive, window >= resolution");
  ego_ = params_.mode == "ego";
  bounded_ = !params_.bounds.empty();
  if (bounded_) parse_bounds(params_.bounds, bounds_lo_, bounds_hi_);
  const double side = std::round(params_.window_m / params_.resolution);
  check_limit(side * side, kMaxGridCells,
              "occupancy map: map_window_m / map_resolution = " + std::to_string(static_cast<long long>(side)) +
                  " cells a side", "cells");
  cells_ = static_cast<int>(side);
  // A float l has double(l) > l_occupied exactly when l > the largest float
  // at or below l_occupied, so the map's cells are compared in float.
  occupied_above_ = static_cast<float>(params_.l_occupied);
  if (static_cast<double>(occupied_above_) > params_.l_occupied)
    occupied_above_ = std::nextafter(occupied_above_, -std::numeric_limits<float>::infinity());
  logodds_ = Grid2D<float>(cells_, cells_, params_.resolution, Vec2::Zero(), 0.0f);
  observed_ = Grid2D<uint8_t>(cells_, cells_, params_.resolution, Vec2::Zero(), 0);
  inflated_ = Grid2D<uint8_t>(cells_, cells_, params_.resolution, Vec2::Zero(), kFree);
  const int r = static_cast<int>(std::ceil(params_.inflation_m / params_.resolution));
  const double r2 = params_.inflation_m * params_.inflation_m;
  // The disk test holds for |dx| up to a bound per row: store each row's bound.
  for (int dy = -r; dy <= r; ++dy) {
    int half = -1;
    for (int dx = 0; dx <= r; ++dx)
      if ((dx * dx + dy * dy) * params_.resolution * params_.resolution <= r2 + 1e-12) half = dx;
    if (half >= 0) disk_rows_.push_back({dy, half});
  }
}

void LocalOccupancyMap::recenter(const Vec2& center) {
  const double res = params_.resolution;
  const int lx = static_cast<int>(std::floor(center.x() / res)) - cells_ / 2;
  const int ly = static_cast<int>(std::floor(center.y() / res)) - cells_ / 2;
  const Vec2 origin(lx * res, ly * res);
  if (placed_ && lx == lattice_x_ && ly == lattice_y_) return;
  // Cell (x, y) of the new window is cell (x + dx, y + dy) of the old one
  // (the constructor's window, all unknown, before the first scan).
  const int dx = placed_ ? lx - lattice_x_ : cells_, dy = placed_ ? ly - lattice_y_ : cells_;
  logodds_.shift(dx, dy, origin, 0.0f);
  observed_.shift(dx, dy, origin, uint8_t{0});
  inflated_.shift(0, 0, origin, kFree);  // rebuild_inflation() redraws it after every update
  lattice_x_ = lx;
  lattice_y_ = ly;
  placed_ = true;
}

void LocalOccupancyMap::add_logodds(int x, int y, double delta) {
  float& l = logodds_(x, y);
  l = static_cast<float>(std::clamp(static_cast<double>(l) + delta, params_.l_min, params_.l_max));
  observed_(x, y) = 1;
}

void LocalOccupancyMap::integrate_accumulate(const Scan& scan) {
  const double res = params_.resolution;
  const Vec2 a = (scan.origin - logodds_.origin()) / res;
  // Misses first, then hits, so that a ray grazing a surface does not erase
  // the cell another ray of the same scan ends in.
  for (const ScanRay& ray : scan.rays) {
    // The cells between the origin and the end.
    CellWalk walk(a, (ray.point - logodds_.origin()) / res);
    for (int k = 0; k < walk.steps(); ++k) {
      if (!logodds_.in_bounds(walk.x(), walk.y())) break;
      add_logodds(walk.x(), walk.y(), params_.l_miss);
      walk.step();
    }
    // A ray without a hit also clears its last cell.
    if (!ray.hit && logodds_.in_bounds(walk.x(), walk.y())) add_logodds(walk.x(), walk.y(), params_.l_miss);
  }
  const auto hit = [&](const Vec2& p) {
    const Cell c = logodds_.world_to_cell(p);
    if (logodds_.in_bounds(c)) add_logodds(c.x, c.y, params_.l_hit);
  };
  for (const ScanRay& ray : scan.rays)
    if (ray.hit) hit(ray.point);
  for (const Vec2& p : scan.hidden) hit(p);
}

void LocalOccupancyMap::integrate_ego(const Scan& scan) {
  const Cell lo = logodds_.world_to_cell(scan.origin - Vec2::Constant(params_.ego_box_half_m));
  const Cell hi = logodds_.world_to_cell(scan.origin + Vec2::Constant(params_.ego_box_half_m));
  const int x0 = std::max(0, lo.x), x1 = std::min(cells_ - 1, hi.x);
  for (int y = std::max(0, lo.y); y <= std::min(cells_ - 1, hi.y) && x0 <= x1; ++y) {
    std::fill_n(logodds_.data().begin() + logodds_.index(x0, y), x1 - x0 + 1, 0.0f);
    std::fill_n(observed_.data().begin() + observed_.index(x0, y), x1 - x0 + 1, uint8_t{0});
  }
  const auto mark = [&](const Vec2& p) {
    const Cell c = logodds_.world_to_cell(p);
    if (!logodds_.in_bounds(c)) return;
    logodds_[c] = static_cast<float>(params_.l_max);
    observed_[c] = 1;
  };
  for (const ScanRay& ray : scan.rays)
    if (ray.hit) mark(ray.point);
  for (const Vec2& p : scan.hidden) mark(p);
}

namespace {

/// The first x in [x, n) with row[x] > t, or n. Most of a window is free:
/// eight cells are tested per branch.
int next_above(const float* row, int x, int n, float t) {
  for (; x + 8 <= n; x += 8) {
    int any = 0;
    for (int k = 0; k < 8; ++k) any |= row[x + k] > t;
    if (any) break;
  }
  while (x < n && !(row[x] > t)) ++x;
  return x;
}

}  // namespace

void LocalOccupancyMap::rebuild_inflation() {
  inflated_.fill(kFree);
  uint8_t* out = inflated_.data().data();
  for (int y = 0; y < cells_; ++y) {
    const float* row = logodds_.data().data() + static_cast<size_t>(y) * cells_;
    for (int x = next_above(row, 0, cells_, occupied_above_); x < cells_;
         x = next_above(row, x + 1, cells_, occupied_above_)) {
      // A run of occupied cells [x, last] stamps the union of its cells'
      // disks: each disk row widened to the run, clipped to the window.
      int last = x;
      while (last + 1 < cells_ && row[last + 1] > occupied_above_) ++last;
      for (const DiskRow& disk : disk_rows_) {
        const int iy = y + disk.dy;
        if (iy < 0 || iy >= cells_) continue;
        const int ix0 = std::max(0, x - disk.half), ix1 = std::min(cells_ - 1, last + disk.half);
        std::fill(out + static_cast<size_t>(iy) * cells_ + ix0, out + static_cast<size_t>(iy) * cells_ + ix1 + 1,
                  kOccupied);
      }
      x = last;
    }
  }
  if (bounded_) block_outside_bounds();
}

void LocalOccupancyMap::block_outside_bounds() {
  // A cell is outside when its centre is; EGO's fixed map is not inflated at its edge.
  const double res = params_.resolution;
  const Vec2 o = inflated_.origin();
  const double n = cells_;
  const auto first_inside = [&](double lo, double origin) {
    return static_cast<int>(std::clamp(std::ceil((lo - origin) / res - 0.5), 0.0, n));
  };
  const auto last_inside = [&](double hi, double origin) {
    return static_cast<int>(std::clamp(std::floor((hi - origin) / res - 0.5), -1.0, n - 1));
  };
  const int x0 = first_inside(bounds_lo_.x(), o.x()), x1 = last_inside(bounds_hi_.x(), o.x());
  const int y0 = first_inside(bounds_lo_.y(), o.y()), y1 = last_inside(bounds_hi_.y(), o.y());
  uint8_t* out = inflated_.data().data();
  for (int y = 0; y < cells_; ++y) {
    uint8_t* row = out + static_cast<size_t>(y) * cells_;
    if (y < y0 || y > y1 || x0 > x1) {
      std::fill(row, row + cells_, kOccupied);
      continue;
    }
    std::fill(row, row + x0, kOccupied);
    std::fill(row + x1 + 1, row + cells_, kOccupied);
  }
}

void LocalOccupancyMap::update(const Scan& scan) {
  recenter(scan.origin);
  if (ego_)
    integrate_ego(scan);
  else
    integrate_accumulate(scan);
  rebuild_inflation();
}

LocalOccupancyMap::CellState LocalOccupancyMap::state(const Vec2& p) const {
  if (!placed_) return CellState::Unknown;
  const Cell c = logodds_.world_to_cell(p);
  if (!logodds_.in_bounds(c)) return CellState::Unknown;
  if (logodds_[c] > params_.l_occupied) return CellState::Occupied;
  return observed_[c] ? CellState::Free : CellState::Unknown;
}

bool LocalOccupancyMap::occupied(const Vec2& p) const {
  if (!placed_) return false;
  const Cell c = inflated_.world_to_cell(p);
  return inflated_.in_bounds(c) && inflated_[c] == kOccupied;
}

}  // namespace ranav
