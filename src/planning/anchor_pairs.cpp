#include "planning/anchor_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ranav {

void AnchorPairParams::describe(ParamTable& t) {
  t.add("check_fraction", check_fraction,
        "fraction of the control polygon examined for collisions (EGO: 2/3)", 0.05, 1);
  t.add("guide_max_expansions", guide_max_expansions,
        "expansion cap of one guide-path A* (replaces the wall-clock limit)", 1, 1e8);
  t.add("guide_corner_cutting", guide_corner_cutting,
        "the guide A*'s diagonal steps may pass between two blocked cells (EGO: true)");
  t.add("guide_requeue", guide_requeue,
        "the guide A* re-queues an open node reached more cheaply (EGO: false, it keeps its first "
        "place in the open list)");
  t.add("rebound_runs", rebound_runs,
        "a run without a guide path: goes without pairs, or as released is joined to the next run; "
        "the last dropped in a rebound, in a first build or repair no pair added (EGO: released)",
        {"keep", "released"});
  t.add("guide_failure", guide_failure,
        "when a run of colliding control points has no guide path: keep the other runs' pairs, or "
        "fail the plan (EGO: keep_pairs)", {"keep_pairs", "fail_plan"});
  t.add("new_pairs", new_pairs,
        "pairs added during a plan: for the new points only, at the first crossing; or as released, "
        "for every point of a run holding a new point, middle-first, and a repair built anew (EGO: "
        "released)", {"new_points", "released"});
  t.add("segmentation", segmentation,
        "how a plan's first build finds colliding runs: on the control polygon's edges (EGO) or at "
        "the control points", {"polygon_edges", "control_points"});
}

std::vector<CollisionSegment> find_collision_segments(const ControlPoints& q,
                                                      const OccupancyGrid& grid, int first,
                                                      int last, bool* open_run) {
  std::vector<CollisionSegment> segs;
  const int n = static_cast<int>(q.cols());
  int i = first;
  while (i <= last) {
    if (!is_blocked(grid, q.col(i))) {
      ++i;
      continue;
    }
    CollisionSegment s;
    s.in = i - 1;
    int j = i;
    while (j < n && is_blocked(grid, q.col(j))) ++j;
    if (s.in < 0 || j >= n) {  // no free point on one side: nothing to guide towards
      if (open_run) *open_run = true;
      break;
    }
    s.out = j;
    segs.push_back(s);
    i = j + 1;
  }
  return segs;
}

std::vector<CollisionSegment> find_edge_segments(const ControlPoints& q, const OccupancyGrid& grid,
                                                 int first, int last, double step,
                                                 bool* open_run) {
  constexpr int kEnoughFree = 2;  // EGO's ENOUGH_INTERVAL
  std::vector<CollisionSegment> segs;
  const int n = static_cast<int>(q.cols());
  bool open = false, ending = false, occ_last = false;
  int free_run = 0;
  CollisionSegment cur;
  for (int i = first; i <= last; ++i) {
    const Vec2 a = q.col(i - 1), b = q.col(i);
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < samples; ++k) {
      const bool occ = is_blocked(grid, a + (b - a) * (static_cast<double>(k) / samples));
      if (occ && !open) {
        // A run that starts at Q_{i-1} itself starts one edge earlier, at a
        // free point (released EGO moves its guide search's start out instead).
        open = true;
        cur.in = k == 0 ? std::max(i - 2, 0) : i - 1;
      } else if (occ && ending) {
        ending = false;  // a short free gap: the runs merge
      } else if (!occ && occ_last && open) {
        ending = true;
        free_run = 0;
        cur.out = i;
      }
      if (!occ && ending && ++free_run > kEnoughFree) {
        segs.push_back(cur);
        open = ending = false;
      }
      occ_last = occ;
    }
  }
  if (open && ending) {
    segs.push_back(cur);
  } else if (open) {
    int j = last + 1;
    while (j < n && is_blocked(grid, q.col(j))) ++j;
    if (j < n) {
      cur.out = j;
      segs.push_back(cur);
    } else if (open_run) {
      *open_run = true;
    }
  }
  return segs;
}

AnchorPairBuilder::AnchorPairBuilder(AnchorPairParams params) : params_(params) {
  AStarParams ap;
  ap.max_expansions = params_.guide_max_expansions;
  ap.corner_cutting = params_.guide_corner_cutting;
  ap.requeue = params_.guide_requeue;
  search_ = AStarSearch(ap);
}

int AnchorPairBuilder::last_checked(int n) const {
  const int last_free = n - 1 - kBsplineDegree;
  return std::min(last_free, static_cast<int>(std::floor(n * params_.check_fraction)));
}

bool AnchorPairBuilder::build(const ControlPoints& q, const OccupancyGrid& grid,
                              AnchorPairs& pairs, int* added, const std::vector<char>* only_new,
                              bool* open_run) {
  const int n = static_cast<int>(q.cols());
  if (static_cast<int>(pairs.size()) != n) pairs.assign(n, {});
  int count = 0;
  const bool edges = !only_new && params_.segmentation == "polygon_edges";
  auto segs =
      edges ? find_edge_segments(q, grid, kBsplineDegree, last_checked(n), 0.5 * grid.resolution(),
                                 open_run)
            : find_collision_segments(q, grid, kBsplineDegree, last_checked(n), open_run);
  const bool keep = params_.guide_failure == "keep_pairs";
  // Released EGO's rebound: a run with a new point is paired whole, as an edge run is.
  const bool whole_runs = only_new && params_.new_pairs == "released";
  const auto holds_new = [&](const CollisionSegment& s) {
    for (int j = s.in + 1; j < s.out; ++j)
      if ((*only_new)[j]) return true;
    return false;
  };
  const bool join = params_.rebound_runs == "released";
  // EGO's first build and repair search every run before pairing any: a
  // last run without a guide path leaves the pairs as they were.
  const AnchorPairs before = join && !only_new ? pairs : AnchorPairs();
  bool ok = true;
  for (size_t i = 0; i < segs.size(); ++i) {
    const CollisionSegment& s = segs[i];
    if (whole_runs && !holds_new(s)) continue;
    if (pairs_for_segment(q, grid, s, pairs, count, whole_runs ? nullptr : only_new,
                          edges || whole_runs))
      continue;
    if (join) {
      // EGO: the run may end inside a closed box; the next run's end is outside it.
      if (i + 1 < segs.size()) {
        segs[i].out = segs[i + 1].out;
        segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        --i;
      } else if (!only_new) {
        pairs = before;
        count = 0;
      }
      continue;
    }
    if (!keep) ok = false;
  }
  if (added) *added = count;
  return ok;
}

namespace {

/// Where the line through `qj` normal to `tangent` first meets the polyline.
bool intersect_normal_plane(const std::vector<Vec2>& path, const Vec2& qj, const Vec2& tangent,
                            Vec2& hit) {
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const double a = (path[k] - qj).dot(tangent);
    const double b = (path[k + 1] - qj).dot(tangent);
    if ((a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0)) {
      const double den = a - b;
      const double s = std::abs(den) > 1e-12 ? a / den : 0.0;
      hit = path[k] + s * (path[k + 1] - path[k]);
      return true;
    }
  }
  return false;
}

/// The pair of control point `qj` towards `hit` on the guide path: marching
/// from the path back towards Q_j, p is the last free sample before the first
/// blocked one (the obstacle's surface, one step out); none when hit is Q_j.
std::optional<AnchorPair> pair_towards(const OccupancyGrid& grid, const Vec2& qj, const Vec2& hit) {
  const Vec2 dir = hit - qj;
  const double len = dir.norm();
  if (len < 1e-9) return std::nullopt;
  const double res = grid.resolution();
  Vec2 p = qj;
  const int steps = static_cast<int>(std::ceil(len / res));
  for (int k = steps; k >= 0; --k) {
    const double s = std::min(len, k * res);
    if (is_blocked(grid, qj + dir * (s / len))) {
      p = qj + dir * (std::min(len, s + res) / len);
      break;
    }
  }
  return AnchorPair{p, dir / len};
}

/// EGO's search for that point: from the path's middle towards the sign change.
bool intersect_middle_first(const std::vector<Vec2>& path, const Vec2& qj, const Vec2& tangent,
                            Vec2& hit) {
  int k = static_cast<int>(path.size()) / 2;
  double val = (path[k] - qj).dot(tangent);
  for (;;) {
    const int prev = k;
    const double prev_val = val;
    k += val >= 0.0 ? -1 : 1;
    if (k < 0 || k >= static_cast<int>(path.size())) return false;
    val = (path[k] - qj).dot(tangent);
    if (val * prev_val <= 0.0 && (val != 0.0 || prev_val != 0.0)) {
      const double s = prev_val / (prev_val - val);
      hit = path[prev] + s * (path[k] - path[prev]);
      return true;
    }
  }
}

}  // namespace

bool AnchorPairBuilder::pairs_for_segment(const ControlPoints& q, const OccupancyGrid& grid,
                                          const CollisionSegment& seg, AnchorPairs& pairs,
                                          int& added, const std::vector<char>* only_new,
                                          bool released) {
  const Cell start = grid.world_to_cell(q.col(seg.in));
  const Cell goal = grid.world_to_cell(q.col(seg.out));
  if (!grid.in_bounds(start) || !grid.in_bounds(goal)) return false;
  const GridPath gp = search_.search(grid, start, goal, CellRule::Occupancy);
  if (gp.status != SearchStatus::Found) return false;
  std::vector<Vec2> path;
  path.reserve(gp.cells.size());
  for (const Cell& c : gp.cells) path.push_back(grid.cell_center(c));

  std::vector<char> got(seg.out - seg.in + 1, 0);
  const auto wanted = [&](int j) { return !only_new || (*only_new)[j]; };
  const auto add = [&](int j, const Vec2& hit) {
    const std::optional<AnchorPair> ap = pair_towards(grid, q.col(j), hit);
    if (!ap) return;
    pairs[j].push_back(*ap);
    got[j - seg.in] = 1;
    ++added;
  };
  // Each point inside the run meets the guide path in its normal plane.
  for (int j = seg.in + 1; j < seg.out; ++j) {
    const Vec2 tangent = q.col(j + 1) - q.col(j - 1);
    Vec2 hit;
    if (!wanted(j) || tangent.norm() < 1e-9) continue;
    if (released ? intersect_middle_first(path, q.col(j), tangent, hit)
              : intersect_normal_plane(path, q.col(j), tangent, hit))
      add(j, hit);
  }
  // EGO's corner case: a run of one edge has no point inside; both its ends
  // take the crossing of the plane through the edge's middle.
  if (released && seg.out - seg.in == 1) {
    const Vec2 mid = 0.5 * (q.col(seg.in) + q.col(seg.out));
    const Vec2 tangent = q.col(seg.out) - q.col(seg.in);
    Vec2 hit;
    if (tangent.norm() >= 1e-9 && intersect_middle_first(path, mid, tangent, hit))
      for (int j : {seg.in, seg.out})
        if (wanted(j)) add(j, hit);
  }
  // A released run's ends are paired too (EGO), by copies like the points
  // without an intersection of their own: the nearest neighbour's pair.
  const int lo = released ? seg.in : seg.in + 1;
  const int hi = released ? seg.out : seg.out - 1;
  for (int j = lo; j <= hi; ++j) {
    if (got[j - seg.in] || !wanted(j)) continue;
    for (int d = 1; d <= hi - lo; ++d) {
      const int cand[2] = {j - d, j + d};
      bool done = false;
      for (int c : cand) {
        if (c >= lo && c <= hi && got[c - seg.in]) {
          pairs[j].push_back(pairs[c].back());
          ++added;
          done = true;
          break;
        }
      }
      if (done) break;
    }
  }
  return true;
}

}  // namespace ranav
