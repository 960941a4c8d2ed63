// A* on an 8-connected grid: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal
// Basis for the Heuristic Determination of Minimum Cost Paths", IEEE Trans.
// Systems Science and Cybernetics 4(2), 1968.
//
// Octile step costs, no corner cutting (see grid_graph.hpp), octile heuristic
// (consistent, so with heuristic_weight 1 the first expansion of the goal is
// optimal and no node is reopened). g is kept as counts of straight and
// diagonal steps and f is evaluated from the summed counts: two nodes on
// equally short paths then get bit-identical f (a float sum of steps would
// differ in the last bits and defeat the tie-break, widening the search).
//
// Deterministic tie-breaking: the open list (open_list.hpp) pops the smallest
// f; among equal f the largest g (the node deepest along its path, which keeps
// the search on one of the equally short paths instead of widening over all of
// them); among equal f and g the smallest cell index (row-major). Only a
// strictly smaller g updates a node. AStarParams can ask for released
// EGO-Planner's guide search instead: corner cutting and no re-queue.
#pragma once
#include <cstdint>
#include <vector>

#include "common/params.hpp"
#include "search/grid_graph.hpp"
#include "search/grid_path.hpp"
#include "search/node_store.hpp"
#include "search/open_list.hpp"

namespace ranav {

/// Parameters of the grid A*.
struct AStarParams {
  int max_expansions = 50'000'000;  // node expansions per search before giving up with CapReached
  double heuristic_weight = 1.0;    // f = g + w h; 1 is optimal A*, w > 1 is weighted A* (w-suboptimal)
  // Released EGO's guide A*: diagonal steps may cut corners (search(grid, ...)
  // reads the grid so), and a node already open that is reached more
  // cheaply takes the new g and parent but keeps its place in the open list
  // (its first entry pops it; EGO mutates the key of a node inside its
  // std::priority_queue, whose order is then undefined: this is the
  // reading where the heap does not move it).
  bool corner_cutting = false;
  bool requeue = true;

  void describe(ParamTable& t) {
    t.add("max_expansions", max_expansions, "node expansions per search before giving up", 1, 2e9);
    t.add("heuristic_weight", heuristic_weight, "f = g + w*h; 1 = optimal A*, >1 = weighted A*", 1, 100);
  }
};

/// A reusable A* search: keeps its per-cell state between calls (node_store.hpp).
class AStarSearch {
 public:
  explicit AStarSearch(AStarParams params = {}) : params_(params) {}

  /// Shortest path from start to goal on `grid` read with `rule`.
  GridPath search(const Grid2D<uint8_t>& grid, Cell start, Cell goal,
                  CellRule rule = CellRule::Occupancy);
  /// Same, on an existing graph view.
  GridPath search(const GridGraph& graph, Cell start, Cell goal);

  /// Allocates (and touches) the per-cell state for grids of `cells` cells,
  /// so that a search on such a grid allocates nothing of that size.
  void reserve(size_t cells) { nodes_.begin_search(cells); }

  const AStarParams& params() const { return params_; }
  AStarParams& params() { return params_; }

 private:
  // g as step counts, so that g and f are functions of integers: equal-length
  // paths then tie exactly and the g tie-break works.
  struct Steps {
    int32_t straight;
    int32_t diagonal;
  };

  AStarParams params_;
  NodeStore<Steps> nodes_;
  OpenList<uint64_t> open_;
};

/// One-shot A* (allocates its buffers; use AStarSearch for repeated searches).
GridPath astar_search(const Grid2D<uint8_t>& grid, Cell start, Cell goal,
                      CellRule rule = CellRule::Occupancy, const AStarParams& params = {});

}  // namespace ranav
