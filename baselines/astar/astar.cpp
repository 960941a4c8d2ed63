#include "baselines/astar/astar.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace ranav {

namespace {

// Heap order for std::push_heap (a max-heap on this "lower priority than"
// relation): smaller f first, then larger g, then smaller index.
// The length of s straight and d diagonal steps, in cells.
inline double octile_value(int64_t s, int64_t d) {
  return static_cast<double>(s) + kSqrt2 * static_cast<double>(d);
}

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
  // Grow only: a search on a smaller grid reads the first `cells` nodes, whose
  // stamps are all older than this search's generation. Re-filling the array
  // for every new window size cost more than some searches.
  if (nodes_.size() < cells) nodes_.resize(cells, Node{0, 0, -1, 0, 0});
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
  const bool exact_f = w == 1.0;
  const uint32_t gen = generation_;
  const uint32_t start_index = static_cast<uint32_t>(grid.index(start));
  const uint32_t goal_index = static_cast<uint32_t>(grid.index(goal));
  int index_offset[8];
  for (int k = 0; k < 8; ++k) index_offset[k] = kGridMoves[k].dy * width + kGridMoves[k].dx;
  // f from step counts (cells): h as the octile counts max - min straight, min diagonal.
  auto f_of = [&](int32_t gs, int32_t gd, const Cell& c) {
    const int dx = std::abs(c.x - goal.x);
    const int dy = std::abs(c.y - goal.y);
    const int hd = std::min(dx, dy);
    const int hs = std::max(dx, dy) - hd;
    return exact_f ? octile_value(int64_t{gs} + hs, int64_t{gd} + hd)
                   : octile_value(gs, gd) + w * octile_value(hs, hd);
  };

  nodes_[start_index] = Node{0, 0, -1, gen, 0};
  open_.push_back({f_of(0, 0, start), 0.0, start_index});

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), LowerPriority{});
    const OpenEntry top = open_.back();
    open_.pop_back();
    Node& node = nodes_[top.index];
    // Stale entry: the node was closed or reached more cheaply after the push.
    if (node.closed || top.g > octile_value(node.g_straight, node.g_diagonal)) continue;
    if (result.expansions >= params_.max_expansions) {
      result.status = SearchStatus::CapReached;
      return result;
    }
    node.closed = 1;
    ++result.expansions;

    if (top.index == goal_index) {
      result.status = SearchStatus::Found;
      result.cost = octile_value(node.g_straight, node.g_diagonal) * graph.resolution();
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
      const int32_t gs = node.g_straight + (kGridMoves[k].diagonal ? 0 : 1);
      const int32_t gd = node.g_diagonal + (kGridMoves[k].diagonal ? 1 : 0);
      const double g = octile_value(gs, gd);
      if (next.stamp != gen) {
        next = Node{gs, gd, static_cast<int32_t>(top.index), gen, 0};
      } else if (next.closed || g >= octile_value(next.g_straight, next.g_diagonal)) {
        continue;
      } else {
        next.g_straight = gs;
        next.g_diagonal = gd;
        next.parent = static_cast<int32_t>(top.index);
      }
      const Cell nc{c.x + kGridMoves[k].dx, c.y + kGridMoves[k].dy};
      open_.push_back({f_of(gs, gd, nc), g, ni});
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
