#include "planning/risk_informed_astar.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/order_bits.hpp"

namespace ranav {

const char* to_string(RAStarResult::Status s) {
  switch (s) {
    case RAStarResult::Status::Found: return "found";
    case RAStarResult::Status::NoPath: return "no_path";
    case RAStarResult::Status::CapReached: return "cap_reached";
  }
  return "?";
}

namespace {

// The pop order: smallest f, then largest g, then smallest index. std heap
// functions keep the "largest" on top, so "a < b" means a pops after b.
struct PopsLater {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.f_key != b.f_key) return a.f_key > b.f_key;
    if (a.g_key != b.g_key) return a.g_key > b.g_key;
    return a.index > b.index;
  }
};

struct Move {
  int dx, dy;
};
constexpr Move kMoves[8] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};

bool same_geometry(const Grid2D<uint8_t>& a, const RiskGridMap& b) {
  return a.width() == b.width() && a.height() == b.height() && a.resolution() == b.resolution() &&
         a.origin() == b.origin();
}

}  // namespace

RiskInformedAStar::RiskInformedAStar(RAStarParams params) : params_(std::move(params)) {}

void RiskInformedAStar::begin_search(size_t cells) {
  // Grow only: a search on a smaller grid reads the first `cells` nodes, whose
  // stamps are all older than this search's generation. Re-filling the array
  // for every new window size cost more than some searches.
  if (nodes_.size() < cells) nodes_.resize(cells, Node{0.0, -1, 0, 0});
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 searches
    for (auto& n : nodes_) n.stamp = 0;
    generation_ = 1;
  }
  open_.clear();
}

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

  const int W = occ.width(), H = occ.height();
  const size_t N = occ.size();
  const double res = occ.resolution();
  const Vec2 origin = occ.origin();
  const RAStarMode mode = params_.mode_enum();
  const double lambda = params_.lambda, alpha = params_.alpha;
  const bool use_guidance = mode == RAStarMode::Paper && alpha != 0.0;

  // O(1) risk lookups: the risk map's own cells (a lazy map computes a cell
  // when the search first reads it), or a one-off resampling.
  const RiskSample* samples = nullptr;
  const RiskGridMap* lazy = nullptr;
  if (same_geometry(occ, risk)) {
    if (risk.lazy())
      lazy = &risk;
    else
      samples = &risk.sample(0);
  } else {
    resampled_.resize(N);
    for (size_t i = 0; i < N; ++i) {
      const Vec2 p = occ.cell_center(occ.cell_of(i));
      resampled_[i].risk = risk.risk_at(p);
      resampled_[i].gradient = risk.gradient_at(p);
    }
    samples = resampled_.data();
  }

  const auto sample = [&](size_t i) -> const RiskSample& { return lazy ? lazy->sample(i) : samples[i]; };

  begin_search(N);
  const uint8_t* blocked = occ.data().data();
  const double diag = res * std::sqrt(2.0);
  const Vec2 p_goal = occ.cell_center(goal);
  const uint32_t gen = generation_;
  auto center = [&](int x, int y) { return Vec2(origin.x() + (x + 0.5) * res, origin.y() + (y + 0.5) * res); };
  const bool octile = params_.octile();
  const double diag_extra = diag - res;
  // The heuristic h of eq. 9: the Euclidean distance (paper) or the octile distance.
  auto heuristic = [&](int x, int y, const Vec2& p) {
    if (!octile) return (p_goal - p).norm();
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return res * std::max(dx, dy) + diag_extra * std::min(dx, dy);
  };

  const uint32_t s_idx = static_cast<uint32_t>(occ.index(start));
  const uint32_t goal_idx = static_cast<uint32_t>(occ.index(goal));
  {
    Node& s = nodes_[s_idx];
    s.g = 0.0;
    s.parent = -1;
    s.stamp = gen;
    s.closed = 0;
    open_.push_back({order_bits(heuristic(start.x, start.y, occ.cell_center(start))), ~order_bits(0.0), s_idx});
  }

  const PopsLater later;
  bool found = false;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), later);
    const OpenEntry e = open_.back();
    open_.pop_back();
    Node& cur = nodes_[e.index];
    // Stale entry: closed, or the node got a strictly smaller g after this push
    // (g only ever decreases, so the live entry is the one with the node's g).
    if (cur.closed || e.g_key != ~order_bits(cur.g)) continue;
    if (e.index == goal_idx) {
      found = true;
      break;
    }
    if (out.expansions >= params_.max_expansions) {
      out.status = RAStarResult::Status::CapReached;
      out.message = "expansion cap " + std::to_string(params_.max_expansions) + " reached";
      return out;
    }
    cur.closed = 1;
    ++out.expansions;

    const int cx = static_cast<int>(e.index % static_cast<uint32_t>(W));
    const int cy = static_cast<int>(e.index / static_cast<uint32_t>(W));
    const Vec2 p_curr = center(cx, cy);
    for (int m = 0; m < 8; ++m) {
      const int nx = cx + kMoves[m].dx, ny = cy + kMoves[m].dy;
      if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
      const size_t ni = static_cast<size_t>(ny) * W + nx;
      if (blocked[ni]) continue;
      const bool diagonal = m >= 4;
      // No corner cutting: both orthogonal cells the diagonal passes between must be free.
      if (diagonal && (blocked[static_cast<size_t>(cy) * W + nx] || blocked[static_cast<size_t>(ny) * W + cx]))
        continue;
      Node& nxt = nodes_[ni];
      const bool seen = nxt.stamp == gen;
      if (seen && nxt.closed) continue;

      const double len = diagonal ? diag : res;
      double step = len;
      if (mode == RAStarMode::Integrated) {
        // Edge cost len (1 + lambda R(mid)), R(mid) bilinear at the step's midpoint.
        double r_mid;
        if (diagonal)
          r_mid = 0.25 * (sample(e.index).risk + sample(ni).risk +
                          sample(static_cast<size_t>(cy) * W + nx).risk +
                          sample(static_cast<size_t>(ny) * W + cx).risk);
        else
          r_mid = 0.5 * (sample(e.index).risk + sample(ni).risk);
        step = len * (1.0 + lambda * r_mid);
      }
      const double g_new = cur.g + step;
      // Standard A* semantics (errata item 8): only a strictly better g updates the node.
      if (seen && !(g_new < nxt.g)) continue;

      const Vec2 p_next = center(nx, ny);
      double f = g_new + heuristic(nx, ny, p_next);
      if (mode == RAStarMode::Paper) {
        const RiskSample& rs = sample(ni);
        // Eq. 9: f = g + h + lambda R(p) + alpha G(p), G by eq. 10-12.
        double G = 0.0;
        if (use_guidance)
          G = gradient_guidance(p_curr, p_next, rs.gradient, dynamic, params_.influence_radius,
                                params_.n_ref, params_.epsilon)
                  .value;
        f += lambda * rs.risk + alpha * G;
      }
      nxt.g = g_new;
      nxt.parent = static_cast<int32_t>(e.index);
      nxt.stamp = gen;
      nxt.closed = 0;
      open_.push_back({order_bits(f), ~order_bits(g_new), static_cast<uint32_t>(ni)});
      std::push_heap(open_.begin(), open_.end(), later);
    }
  }

  if (!found) {
    out.status = RAStarResult::Status::NoPath;
    out.message = "goal unreachable from start";
    return out;
  }
  out.status = RAStarResult::Status::Found;
  out.cost = nodes_[goal_idx].g;
  for (int32_t i = static_cast<int32_t>(goal_idx); i >= 0; i = nodes_[i].parent)
    out.cells.push_back(occ.cell_of(static_cast<size_t>(i)));
  std::reverse(out.cells.begin(), out.cells.end());
  out.points.reserve(out.cells.size());
  for (size_t i = 0; i < out.cells.size(); ++i) {
    out.points.push_back(occ.cell_center(out.cells[i]));
    if (i > 0) {
      const bool d = out.cells[i].x != out.cells[i - 1].x && out.cells[i].y != out.cells[i - 1].y;
      out.length += d ? diag : res;
    }
  }
  return out;
}

}  // namespace ranav
