// A rolling occupancy grid around the robot, built from the scans, for
// collision checking and for the grid-search baselines. The window moves
// with the robot in whole cells (its origin stays on a global lattice, so a
// cell keeps its meaning when the window moves); cells leaving the window
// are dropped, cells entering it are unknown.
//
// Two modes:
//  - accumulate: log-odds per cell; each ray lowers the cells it passes
//    through (ray clearing) and raises the cell it ends in; the map keeps
//    memory of what was seen.
//  - ego: EGO-Planner's point-cloud mode. The box of half size
//    `ego_box_half_m` around the robot is cleared on every scan and the
//    scan's hits are re-marked; nothing in the box is remembered, and
//    unknown counts as free.
// In both, the points a sensor without occlusion reports behind the beams'
// first hits (Scan::hidden) are hits too.
// Queries and the exported grid see obstacles inflated by `inflation_m`, and
// the cells outside `bounds` (when given) as occupied.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/grid.hpp"
#include "common/params.hpp"
#include "sensing/scan.hpp"

namespace ranav {

struct OccupancyParams {
  std::string mode = "accumulate";  // accumulate | ego
  double window_m = 20.0;           // side of the square window (m)
  double resolution = 0.1;          // cell size (m)
  double inflation_m = 0.2;         // obstacles grow by this radius in queries and exports (m)
  double ego_box_half_m = 10.0;     // ego mode: half side of the box cleared per scan (m)
  double l_hit = 0.85;              // log-odds added to a cell a ray ends in
  double l_miss = -0.4;             // log-odds added to a cell a ray passes through
  double l_min = -2.0;              // clamp
  double l_max = 3.5;               // clamp
  double l_occupied = 0.5;          // a cell is occupied above this log-odds
  // "xmin,ymin,xmax,ymax": a fixed map's edge, outside which every cell of
  // the window counts as occupied (released EGO's fixed map, sized per
  // application); empty: none.
  std::string bounds;
  void describe(ParamTable& t);
};

class LocalOccupancyMap {
 public:
  enum class CellState { Free, Occupied, Unknown };
  static constexpr uint8_t kFree = 0;      // exported value of a free (or unknown) cell
  static constexpr uint8_t kOccupied = 1;  // exported value of an occupied (inflated) cell

  /// Throws InputError for a bad mode or non-positive sizes.
  explicit LocalOccupancyMap(const OccupancyParams& params = OccupancyParams());

  /// Moves the window to centre on scan.origin and integrates the scan.
  void update(const Scan& scan);

  /// Raw state of the cell containing p (no inflation); outside the window: Unknown.
  CellState state(const Vec2& p) const;
  /// Occupied after inflation; unknown and outside-window points are free.
  bool occupied(const Vec2& p) const;
  /// The window as a grid: kOccupied for inflated obstacles, kFree otherwise.
  const Grid2D<uint8_t>& grid() const { return inflated_; }
  /// A copy of grid(), for a search that keeps its own map.
  Grid2D<uint8_t> to_grid() const { return inflated_; }
  const OccupancyParams& params() const { return params_; }

 private:
  void recenter(const Vec2& center);
  void integrate_accumulate(const Scan& scan);
  void integrate_ego(const Scan& scan);
  void rebuild_inflation();
  void block_outside_bounds();
  void add_logodds(int x, int y, double delta);

  OccupancyParams params_;
  bool ego_ = false;
  int cells_ = 0;                  // window side in cells
  float occupied_above_ = 0.0f;    // a cell is occupied when its log-odds exceed this (params_.l_occupied in float)
  int lattice_x_ = 0, lattice_y_ = 0;  // window origin in global lattice cells
  bool placed_ = false;
  Grid2D<float> logodds_;
  Grid2D<uint8_t> observed_;
  Grid2D<uint8_t> inflated_;
  struct DiskRow {
    int dy;    // row offset of the inflation disk
    int half;  // the row's cells run from -half to +half
  };
  std::vector<DiskRow> disk_rows_;  // inflation stencil, row by row
  bool bounded_ = false;            // params_.bounds given
  Vec2 bounds_lo_, bounds_hi_;
};

}  // namespace ranav
