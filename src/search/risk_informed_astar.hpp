// Risk-informed A* (R-A*): Algorithm 1 of the RA-Nav paper, "Risk-Informed A*
// Path Search with Directional Factor" (Section V-A, eq. 9-12), with the
// corrections of paper-errata items 7-12.
//
// 8-connected grid, no corner cutting (a diagonal step needs both orthogonal
// neighbours free), Euclidean heuristic (octile as an option: tighter, also
// consistent, so a search with lambda = 0 stays optimal), standard A* semantics (only a
// strictly smaller g updates a node's parent, g and f; a closed node is never
// reopened).
//   paper mode (default):  g = path length, f = g + h + lambda R(p) + alpha G(p);
//   integrated mode:       edge cost len (1 + lambda R(mid)), f = g + h, which
//                          with a consistent heuristic is optimal for that cost.
// R(mid) is the bilinear risk at the midpoint of the step: the mean of the two
// cells of an orthogonal step, of the four cells around the corner of a diagonal.
//
// Deterministic tie-breaking: the open list (open_list.hpp) pops the smallest
// f; among equal f the largest g; then the smallest row-major cell index.
// Neighbours come from the grid graph (grid_graph.hpp: the same moves and
// corner rule as A* and D* Lite). An indexed heap that updates a node's key in
// place (indexed_open_list.hpp: the same pop order as the stale-skipping heap
// of A*, without the stale pops) and per-cell arrays reused between searches
// (node_store.hpp) keep a search as cheap as a plain A*.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "risk/risk_grid_map.hpp"
#include "search/directional_factor.hpp"
#include "search/grid_graph.hpp"
#include "search/grid_path.hpp"
#include "search/node_store.hpp"
#include "search/indexed_open_list.hpp"
#include "search/rastar_params.hpp"

namespace ranav {

/// What one R-A* search returns: the grid path (its cost is g at the goal:
/// the length in paper mode, the integrated cost otherwise) and more.
struct RAStarResult : GridPath {
  std::vector<Vec2> points;  // the cells' centres in world coordinates
  double length = 0.0;       // m, sum of the steps
  std::string message;       // why there is no path, when there is none
};

/// A reusable R-A* search (not thread-safe: one instance per thread).
class RiskInformedAStar {
 public:
  explicit RiskInformedAStar(RAStarParams params = RAStarParams());

  /// Algorithm 1 on `occupancy` (nonzero = blocked) with the risk of `risk` and
  /// the moving obstacles `dynamic`. When `risk` has the occupancy grid's
  /// geometry its cells are read directly, otherwise bilinearly at cell centres.
  /// Throws InputError for a start or goal outside the grid.
  RAStarResult search(const Grid2D<uint8_t>& occupancy, const RiskGridMap& risk,
                      const std::vector<DynamicObstacleState>& dynamic, Cell start, Cell goal);

  const RAStarParams& params() const { return params_; }
  RAStarParams& params() { return params_; }

 private:
  /// Cells, world points and length of the path found to `goal`.
  void trace_path(const Grid2D<uint8_t>& occupancy, uint32_t goal, RAStarResult& out) const;

  RAStarParams params_;
  NodeStore<double> nodes_;
  IndexedOpenList<uint64_t> open_;
  std::vector<RiskSample> resampled_;  // risk at occupancy cell centres when the geometries differ
};

}  // namespace ranav
