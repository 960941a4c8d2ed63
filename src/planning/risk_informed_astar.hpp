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
// Deterministic tie-breaking: the open list pops the smallest f; among equal f
// the largest g; then the smallest row-major cell index. Neighbours are
// generated E, N, W, S, NE, NW, SW, SE. A binary heap with stale-entry
// skipping and per-cell arrays (reused between searches through a generation
// stamp) keep a search as cheap as a plain A*.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "planning/directional_factor.hpp"
#include "planning/rastar_params.hpp"
#include "risk/risk_grid_map.hpp"

namespace ranav {

/// What one R-A* search returns.
struct RAStarResult {
  enum class Status { Found, NoPath, CapReached };
  Status status = Status::NoPath;
  std::vector<Cell> cells;   // start ... goal when found
  std::vector<Vec2> points;  // the cells' centres in world coordinates
  double length = 0.0;       // m, sum of the steps
  double cost = 0.0;         // g at the goal: the length (paper) or the integrated cost
  long expansions = 0;       // nodes taken from the open list and expanded
  std::string message;       // why there is no path, when there is none
};

/// The name of a status ("found", "no_path", "cap_reached").
const char* to_string(RAStarResult::Status s);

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
  struct Node {
    double g;
    int32_t parent;
    uint32_t stamp;  // == generation_ when g, parent and closed belong to this search
    uint8_t closed;
  };
  // f and g as integers that order as the doubles do (order_bits), so that
  // the heap compares integers: the same pop order, cheaper comparisons.
  struct OpenEntry {
    uint64_t f_key;
    uint64_t g_key;  // ~order_bits(g): a larger g has a smaller key and pops first
    uint32_t index;
  };

  void begin_search(size_t cells);

  RAStarParams params_;
  std::vector<Node> nodes_;
  std::vector<OpenEntry> open_;
  std::vector<RiskSample> resampled_;  // risk at occupancy cell centres when the geometries differ
  uint32_t generation_ = 0;
};

}  // namespace ranav
