#include "search/risk_informed_astar.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace ranav {

namespace {

bool same_geometry(const Grid2D<uint8_t>& a, const RiskGridMap& b) {
  return a.width() == b.width() && a.height() == b.height() && a.resolution() == b.resolution() &&
         a.origin() == b.origin();
}

// O(1) risk lookups at occupancy cells: the risk map's own cells (a lazy map
// computes a cell when the search first reads it), or a one-off resampling.
struct RiskLookup {
  const RiskSample* samples = nullptr;
  const RiskGridMap* lazy = nullptr;
  const RiskSample& operator()(size_t i) const { return lazy ? lazy->sample(i) : samples[i]; }
};

RiskLookup risk_lookup(const Grid2D<uint8_t>& occ, const RiskGridMap& risk, std::vector<RiskSample>& resampled) {
  RiskLookup r;
  if (same_geometry(occ, risk)) {
    if (risk.lazy())
      r.lazy = &risk;
    else
      r.samples = &risk.sample(0);
    return r;
  }
  resampled.resize(occ.size());
  for (size_t i = 0; i < occ.size(); ++i) {
    const Vec2 p = occ.cell_center(occ.cell_of(i));
    resampled[i].risk = risk.risk_at(p);
    resampled[i].gradient = risk.gradient_at(p);
  }
  r.samples = resampled.data();
  return r;
}

// What one search prices a step with: the fixed inputs of eq. 9 (paper mode)
// or of the integrated edge cost.
struct StepPricing {
  const Grid2D<uint8_t>& occ;
  const RiskLookup& risk;
  const std::vector<DynamicObstacleState>& dynamic;
  const RAStarParams& params;
  RAStarMode mode;
  bool octile;  // the heuristic, read once: params.octile() compares strings
  Cell goal;
  Vec2 p_goal;
  double res;
  double diag;

  // The heuristic h of eq. 9: the Euclidean distance (paper) or the octile distance.
  double heuristic(int x, int y, const Vec2& p) const {
    if (!octile) return (p_goal - p).norm();
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return res * std::max(dx, dy) + (diag - res) * std::min(dx, dy);
  }

  // The g increment of move k from cell `from` at (cx, cy) to cell `to`: the
  // step's length (paper) or len (1 + lambda R(mid)), R(mid) bilinear at the
  // step's midpoint (integrated).
  double step(int k, size_t from, size_t to, int cx, int cy) const {
    const bool diagonal = kGridMoves[k].diagonal;
    const double len = diagonal ? diag : res;
    if (mode != RAStarMode::Integrated) return len;
    const int nx = cx + kGridMoves[k].dx, ny = cy + kGridMoves[k].dy;
    const size_t w = static_cast<size_t>(occ.width());
    const double r_mid = diagonal ? 0.25 * (risk(from).risk + risk(to).risk + risk(static_cast<size_t>(cy) * w + nx).risk +
                                            risk(static_cast<size_t>(ny) * w + cx).risk)
                                  : 0.5 * (risk(from).risk + risk(to).risk);
    return len * (1.0 + params.lambda * r_mid);
  }

  // f of the node p_next (cell `to` at (nx, ny)) reached from p_curr with g.
  double priority(double g, size_t to, int nx, int ny, const Vec2& p_curr, const Vec2& p_next) const {
    double f = g + heuristic(nx, ny, p_next);
    if (mode != RAStarMode::Paper) return f;
    const RiskSample& rs = risk(to);
    // Eq. 9: f = g + h + lambda R(p) + alpha G(p), G by eq. 10-12.
    double G = 0.0;
    if (params.alpha != 0.0)
      G = gradient_guidance(p_curr, p_next, rs.gradient, dynamic, params.influence_radius, params.n_ref,
                            params.epsilon)
              .value;
    return f + (params.lambda * rs.risk + params.alpha * G);
  }
};

}  // namespace

RiskInformedAStar::RiskInformedAStar(RAStarParams params) : params_(std::move(params)) {}

RAStarResult RiskInformedAStar::search(const Grid2D<uint8_t>& occ, const RiskGridMap& risk,
                                       const std::vector<DynamicObstacleState>& dynamic,
                                       Cell start, Cell goal) {
  RAStarResult out;
  if (!occ.in_bounds(start) || !occ.in_bounds(goal))
    throw InputError("R-A*: start (" + std::to_string(start.x) + ", " + std::to_string(start.y) +
                     ") or goal (" + std::to_string(goal.x) + ", " + std::to_string(goal.y) +
                     ") is outside the " + std::to_string(occ.width()) + "x" +
                     std::to_string(occ.height()) + " grid");
  if (occ[start] != 0 || occ[goal] != 0) {
    out.message = occ[start] != 0 ? "start cell is blocked" : "goal cell is blocked";
    return out;
  }

  const RiskLookup lookup = risk_lookup(occ, risk, resampled_);
  const double res = occ.resolution();
  const StepPricing price{occ,  lookup, dynamic, params_, params_.mode_enum(), params_.octile(), goal,
                          occ.cell_center(goal), res, res * std::sqrt(2.0)};
  const GridGraph graph(occ, CellRule::Occupancy);
  int offset[kGridMoveCount];
  grid_move_offsets(occ.width(), offset);
  nodes_.begin_search(occ.size());
  open_.begin_search(occ.size());

  const uint32_t s_idx = static_cast<uint32_t>(occ.index(start));
  const uint32_t goal_idx = static_cast<uint32_t>(occ.index(goal));
  nodes_.reach(s_idx, 0.0, -1);
  open_.push(best_first_entry(price.heuristic(start.x, start.y, occ.cell_center(start)), 0.0, s_idx));

  while (!open_.empty()) {
    // Every entry is a reached, open node's own (its key updated in place).
    const OpenEntry<uint64_t> e = open_.pop();
    auto& cur = nodes_[e.index];
    if (e.index == goal_idx) {
      out.status = SearchStatus::Found;
      trace_path(occ, goal_idx, out);
      return out;
    }
    if (out.expansions >= params_.max_expansions) {
      out.status = SearchStatus::CapReached;
      out.message = "expansion cap " + std::to_string(params_.max_expansions) + " reached";
      return out;
    }
    cur.closed = 1;
    ++out.expansions;

    const Cell c = occ.cell_of(e.index);
    const Vec2 p_curr = occ.cell_center(c);
    const double g_cur = cur.g;
    for (int k = 0; k < kGridMoveCount; ++k) {
      if (!graph.can_move(c.x, c.y, k)) continue;
      const uint32_t ni = static_cast<uint32_t>(static_cast<int64_t>(e.index) + offset[k]);
      const bool seen = nodes_.reached(ni);
      if (seen && nodes_[ni].closed) continue;
      const double g_new = g_cur + price.step(k, e.index, ni, c.x, c.y);
      // Standard A* semantics (errata item 8): only a strictly better g updates the node.
      if (seen && !(g_new < nodes_[ni].g)) continue;
      const int nx = c.x + kGridMoves[k].dx, ny = c.y + kGridMoves[k].dy;
      const double f = price.priority(g_new, ni, nx, ny, p_curr, occ.cell_center({nx, ny}));
      nodes_.reach(ni, g_new, static_cast<int32_t>(e.index));
      // A reached node that is not closed has its entry in the list.
      if (seen)
        open_.update(best_first_entry(f, g_new, ni));
      else
        open_.push(best_first_entry(f, g_new, ni));
    }
  }
  out.message = "goal unreachable from start";
  return out;
}

void RiskInformedAStar::trace_path(const Grid2D<uint8_t>& occ, uint32_t goal, RAStarResult& out) const {
  const double res = occ.resolution();
  const double diag = res * std::sqrt(2.0);
  out.cost = nodes_[goal].g;
  out.cells = nodes_.path_to(goal, occ);
  out.points.reserve(out.cells.size());
  for (size_t i = 0; i < out.cells.size(); ++i) {
    out.points.push_back(occ.cell_center(out.cells[i]));
    if (i > 0) {
      const bool d = out.cells[i].x != out.cells[i - 1].x && out.cells[i].y != out.cells[i - 1].y;
      out.length += d ? diag : res;
    }
  }
}

}  // namespace ranav
