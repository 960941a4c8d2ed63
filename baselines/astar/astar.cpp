#include "baselines/astar/astar.hpp"

#include <algorithm>
#include <limits>

namespace ranav {

namespace {

// Heap order for std::push_heap (a max-heap on this "lower priority than"
// relation): smaller f first, then larger g, then smaller index.
struct LowerPriority {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.index > b.index;
  }
};

}  // namespace

void AStarSearch::begin_search(size_t cells) {
  if (nodes_.size() != cells) {
    nodes_.assign(cells, Node{0.0, -1, 0, 0});
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: stamps from 2^32 searches ago would look current
    for (Node& n : nodes_) n.stamp = 0;
    generation_ = 1;
  }
  open_.clear();
}

GridPath AStarSearch::search(const Grid2D<uint8_t>& grid, Cell start, Cell goal, CellRule rule) {
  return search(GridGraph(grid, rule), start, goal);
}

GridPath AStarSearch::search(const GridGraph& graph, Cell start, Cell goal) {
  GridPath result;
  if (!graph.passable(start) || !graph.passable(goal)) return result;
  const Grid2D<uint8_t>& grid = graph.grid();
  begin_search(grid.size());

  const int width = grid.width();
  const double w = params_.heuristic_weight;
  const uint32_t gen = generation_;
  const uint32_t start_index = static_cast<uint32_t>(grid.index(start));
  const uint32_t goal_index = static_cast<uint32_t>(grid.index(goal));
  double step_cost[8];
  int index_offset[8];
  for (int k = 0; k < 8; ++k) {
    step_cost[k] = graph.step_cost(k);
    index_offset[k] = kGridMoves[k].dy * width + kGridMoves[k].dx;
  }

  nodes_[start_index] = Node{0.0, -1, gen, 0};
  open_.push_back({w * graph.heuristic(start, goal), 0.0, start_index});

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), LowerPriority{});
    const OpenEntry top = open_.back();
    open_.pop_back();
    Node& node = nodes_[top.index];
    // Stale entry: the node was closed or reached more cheaply after the push.
    if (node.closed || top.g > node.g) continue;
    if (result.expansions >= params_.max_expansions) {
      result.status = SearchStatus::CapReached;
      return result;
    }
    node.closed = 1;
    ++result.expansions;

    if (top.index == goal_index) {
      result.status = SearchStatus::Found;
      result.cost = node.g;
      for (int32_t i = static_cast<int32_t>(goal_index); i >= 0; i = nodes_[i].parent)
        result.cells.push_back(grid.cell_of(static_cast<size_t>(i)));
      std::reverse(result.cells.begin(), result.cells.end());
      return result;
    }

    const Cell c = grid.cell_of(top.index);
    for (int k = 0; k < 8; ++k) {
      if (!graph.can_move(c.x, c.y, k)) continue;
      const uint32_t ni = static_cast<uint32_t>(static_cast<int64_t>(top.index) + index_offset[k]);
      Node& next = nodes_[ni];
      const double g = node.g + step_cost[k];
      if (next.stamp != gen) {
        next = Node{g, static_cast<int32_t>(top.index), gen, 0};
      } else if (next.closed || g >= next.g) {
        continue;
      } else {
        next.g = g;
        next.parent = static_cast<int32_t>(top.index);
      }
      const Cell nc{c.x + kGridMoves[k].dx, c.y + kGridMoves[k].dy};
      open_.push_back({g + w * graph.heuristic(nc, goal), g, ni});
      std::push_heap(open_.begin(), open_.end(), LowerPriority{});
    }
  }
  return result;
}

GridPath astar_search(const Grid2D<uint8_t>& grid, Cell start, Cell goal, CellRule rule,
                      const AStarParams& params) {
  AStarSearch search(params);
  return search.search(grid, start, goal, rule);
}

}  // namespace ranav
