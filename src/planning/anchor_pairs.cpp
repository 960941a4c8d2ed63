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
  t.add("run_ends", run_ends,
        "a free point ending one run and starting the next: paired by both, or as released by "
        "neither, and the rebound's scan resumes two points after a run (EGO: released)",
        {"shared", "released"});
  t.add("pair_copies", pair_copies,
        "a run's points without a crossing of their own copy the nearest pair, or as released "
        "EGO's chain from the run's last crossing (and its one-edge corner case) (EGO: released)",
        {"nearest", "released"});
  t.add("examined_end", examined_end,
        "the last examined control point of N: floor(N check_fraction), or as released "
        "N - 3 - floor((N - 6) (1 - check_fraction)) (EGO: released)", {"fraction", "released"});
  t.add("rebound_scan_start", rebound_scan_start,
        "the rebound's scan starts at Q3, a run at the point before its first blocked one; or as "
        "released at Q2, a run found at a new point only, its free start searched backwards (EGO: "
        "released)",
        {"free_points", "released"});
  t.add("pair_march", pair_march,
        "p found on samples a whole number of cells from Q_j, or as released a cell apart from the "
        "crossing, not clipped to it (EGO: released)", {"from_point", "released"});
}

std::vector<CollisionSegment> find_collision_segments(const ControlPoints& q,
                                                      const OccupancyGrid& grid, int first,
                                                      int last, bool* open_run, int resume,
                                                      bool backward_start,
                                                      const std::vector<char>* trigger) {
  std::vector<CollisionSegment> segs;
  const int n = static_cast<int>(q.cols());
  int i = first;
  while (i <= last) {
    if (!is_blocked(grid, q.col(i)) || (trigger && !(*trigger)[i])) {
      ++i;
      continue;
    }
    CollisionSegment s;
    s.in = i - 1;
    while (backward_start && s.in > 0 && is_blocked(grid, q.col(s.in))) --s.in;
    int j = i;
    while (j < n && is_blocked(grid, q.col(j))) ++j;
    if (s.in < 0 || j >= n) {  // no free point on one side: nothing to guide towards
      if (open_run) *open_run = true;
      break;
    }
    s.out = j;
    segs.push_back(s);
    i = j + resume;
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
  first_rebound_ = params_.rebound_scan_start == "released" ? kBsplineDegree - 1 : kBsplineDegree;
  examined_released_ = params_.examined_end == "released";
  march_released_ = params_.pair_march == "released";
}

int AnchorPairBuilder::last_checked(int n) const {
  const int last_free = n - 1 - kBsplineDegree;
  // EGO's i_end: the points between the fixed ends less the unexamined share, in integers.
  if (examined_released_)
    return std::min(last_free, n - kBsplineDegree -
                                   static_cast<int>(std::floor((n - 2 * kBsplineDegree) *
                                                               (1.0 - params_.check_fraction))));
  return std::min(last_free, static_cast<int>(std::floor(n * params_.check_fraction)));
}

bool AnchorPairBuilder::build(const ControlPoints& q, const OccupancyGrid& grid,
                              AnchorPairs& pairs, int* added, const std::vector<char>* only_new,
                              bool* open_run) {
  const int n = static_cast<int>(q.cols());
  if (static_cast<int>(pairs.size()) != n) pairs.assign(n, {});
  if (added) *added = 0;
  const bool edges = !only_new && params_.segmentation == "polygon_edges";
  const bool apart = params_.run_ends == "released";
  const bool scan_released = only_new && first_rebound_ < kBsplineDegree;
  auto segs = edges ? find_edge_segments(q, grid, kBsplineDegree, last_checked(n),
                                         0.5 * grid.resolution(), open_run)
                    : find_collision_segments(q, grid, only_new ? first_rebound_checked() : kBsplineDegree,
                                              last_checked(n), open_run, apart && only_new ? 2 : 1,
                                              scan_released, scan_released ? only_new : nullptr);
  const bool keep = params_.guide_failure == "keep_pairs";
  // Released EGO's rebound: a run with a new point is paired whole, as an edge run is.
  const bool whole_runs = only_new && params_.new_pairs == "released";
  const bool released = edges || whole_runs;
  const auto holds_new = [&](const CollisionSegment& s) {
    for (int j = s.in + 1; j < s.out; ++j)
      if ((*only_new)[j]) return true;
    return false;
  };
  const bool join = params_.rebound_runs == "released";
  // As EGO, every run's guide path is searched before any run is paired.
  std::vector<GuidedRun> runs;
  bool ok = true;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (whole_runs && !holds_new(segs[i])) continue;
    GuidedRun run;
    run.seg = segs[i];
    if (guide_path(q, grid, run.seg, run.path)) {
      runs.push_back(std::move(run));
      continue;
    }
    if (join) {
      // EGO: the run may end inside a closed box; the next run's end is outside it.
      if (i + 1 < segs.size()) {
        segs[i].out = segs[i + 1].out;
        segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        --i;
      } else if (!only_new) {
        return true;  // EGO's first build and repair return before pairing any run
      }
      continue;
    }
    if (!keep) ok = false;
  }
  for (GuidedRun& r : runs) {
    r.inner_lo = r.seg.in + 1;
    r.inner_hi = r.seg.out - 1;
    r.lo = released ? r.seg.in : r.inner_lo;
    r.hi = released ? r.seg.out : r.inner_hi;
  }
  if (apart && released) {
    for (size_t i = 1; i < runs.size(); ++i) {
      GuidedRun& a = runs[i - 1];
      GuidedRun& b = runs[i];
      if (a.hi < b.lo) continue;
      // EGO's rounding: a shared point p gives a.hi = p - 1 and b.lo = p + 1.
      const double middle = 0.5 * (a.hi + b.lo);
      a.hi = static_cast<int>(middle - 0.1);
      b.lo = static_cast<int>(middle + 1.1);
      if (whole_runs) {  // the rebound's crossings keep within the moved ends
        a.inner_hi = a.hi - 1;
        b.inner_lo = b.lo + 1;
      }
    }
  }
  int count = 0;
  for (const GuidedRun& r : runs)
    pair_run(q, grid, r, pairs, count, whole_runs ? nullptr : only_new, released);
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
/// `released`: EGO's march (AnchorPairParams::pair_march).
std::optional<AnchorPair> pair_towards(const OccupancyGrid& grid, const Vec2& qj, const Vec2& hit,
                                       bool released) {
  const Vec2 dir = hit - qj;
  const double len = dir.norm();
  if (len < (released ? 1e-5 : 1e-9)) return std::nullopt;
  const double res = grid.resolution();
  if (released) {
    // Every march ends: the last sample lies within a cell of Q_j.
    for (double a = len;; a -= res) {
      const bool occ = is_blocked(grid, qj + dir * (a / len));
      if (occ || a < res) return AnchorPair{qj + dir * ((occ ? a + res : a) / len), dir / len};
    }
  }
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

/// EGO's copies for a run's points without a pair of their own (its step 3):
/// after the last point with its own pair each copies its left neighbour's
/// (so that one's), before it each copies its right neighbour's.
void copy_along_chain(int in, int lo, int hi, const std::vector<char>& got, AnchorPairs& pairs,
                      int& added) {
  int last = -1;
  for (int j = in; j < in + static_cast<int>(got.size()); ++j)
    if (got[j - in]) last = j;
  if (last < 0) return;
  for (int j = last + 1; j <= hi; ++j) {
    pairs[j].push_back(pairs[j - 1].back());
    ++added;
  }
  for (int j = last - 1; j >= lo; --j) {
    if (got[j - in]) continue;
    pairs[j].push_back(pairs[j + 1].back());
    ++added;
  }
}

}  // namespace

bool AnchorPairBuilder::guide_path(const ControlPoints& q, const OccupancyGrid& grid,
                                   const CollisionSegment& seg, std::vector<Vec2>& path) {
  const Cell start = grid.world_to_cell(q.col(seg.in));
  const Cell goal = grid.world_to_cell(q.col(seg.out));
  if (!grid.in_bounds(start) || !grid.in_bounds(goal)) return false;
  const GridPath gp = search_.search(grid, start, goal, CellRule::Occupancy);
  if (gp.status != SearchStatus::Found) return false;
  path.reserve(gp.cells.size());
  for (const Cell& c : gp.cells) path.push_back(grid.cell_center(c));
  return true;
}

void AnchorPairBuilder::pair_run(const ControlPoints& q, const OccupancyGrid& grid,
                                 const GuidedRun& run, AnchorPairs& pairs, int& added,
                                 const std::vector<char>* only_new, bool released) const {
  const CollisionSegment& seg = run.seg;
  const std::vector<Vec2>& path = run.path;
  const bool chain = released && params_.pair_copies == "released";
  std::vector<char> got(seg.out - seg.in + 1, 0);
  const auto wanted = [&](int j) { return !only_new || (*only_new)[j]; };
  const auto add = [&](int j, const AnchorPair& ap) {
    pairs[j].push_back(ap);
    got[j - seg.in] = 1;
    ++added;
  };
  const auto add_towards = [&](int j, const Vec2& hit) {
    if (const std::optional<AnchorPair> ap =
            pair_towards(grid, q.col(j), hit, march_released_))
      add(j, *ap);
  };
  // Each point inside the run meets the guide path in its normal plane.
  for (int j = run.inner_lo; j <= run.inner_hi; ++j) {
    const Vec2 tangent = q.col(j + 1) - q.col(j - 1);
    Vec2 hit;
    if (!wanted(j) || tangent.norm() < 1e-9) continue;
    if (released ? intersect_middle_first(path, q.col(j), tangent, hit)
                 : intersect_normal_plane(path, q.col(j), tangent, hit))
      add_towards(j, hit);
  }
  // EGO's corner case: a run of one edge has no point inside; its ends take
  // the crossing of the plane through the edge's middle (released: the first
  // end is its own p, facing that crossing, and the second copies it below).
  if (released && seg.out - seg.in == 1) {
    const Vec2 mid = 0.5 * (q.col(seg.in) + q.col(seg.out));
    const Vec2 tangent = q.col(seg.out) - q.col(seg.in);
    Vec2 hit;
    if (tangent.norm() >= 1e-9 && intersect_middle_first(path, mid, tangent, hit)) {
      if (!chain) {
        for (int j : {seg.in, seg.out})
          if (wanted(j) && j >= run.lo && j <= run.hi) add_towards(j, hit);
      } else if ((hit - mid).norm() > 0.01) {
        add(seg.in, AnchorPair{q.col(seg.in), (hit - mid).normalized()});
      }
    }
  }
  if (chain) {
    copy_along_chain(seg.in, run.lo, run.hi, got, pairs, added);
    return;
  }
  // A released run's ends are paired too (EGO), by copies like the points
  // without an intersection of their own: the nearest neighbour's pair.
  for (int j = run.lo; j <= run.hi; ++j) {
    if (got[j - seg.in] || !wanted(j)) continue;
    for (int d = 1; d <= run.hi - run.lo; ++d) {
      const int cand[2] = {j - d, j + d};
      bool done = false;
      for (int c : cand) {
        if (c >= run.lo && c <= run.hi && got[c - seg.in]) {
          pairs[j].push_back(pairs[c].back());
          ++added;
          done = true;
          break;
        }
      }
      if (done) break;
    }
  }
}

}  // namespace ranav
