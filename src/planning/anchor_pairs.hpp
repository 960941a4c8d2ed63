// EGO-Planner's {p, v} anchor pairs (Zhou et al., RA-L 2021, Section III-A;
// shared/notes/ego-planner.md step 2): for every run of control points that
// lie in obstacles, a collision-free guide path is searched between the free
// control points on either side, and each colliding Q_j gets a point p on the
// obstacle surface and a unit direction v towards the guide path.
#pragma once
#include <string>
#include <vector>

#include "common/params.hpp"
#include "planning/occupancy_lookup.hpp"
#include "search/astar.hpp"
#include "trajectory/cost_terms.hpp"
#include "trajectory/uniform_bspline.hpp"

namespace ranav {

/// Parameters of the anchor-pair generation.
struct AnchorPairParams {
  double check_fraction = 2.0 / 3.0;  // fraction of the control polygon examined (EGO: the nearest 2/3)
  int guide_max_expansions = 20000;   // expansion cap of one guide A* (replaces EGO's wall-clock limit)
  // The guide A* (AStarParams): diagonal steps that cut corners (released
  // EGO: true, the default), and the re-queue of an open node reached more
  // cheaply (released EGO: false; the default keeps the correct A*).
  bool guide_corner_cutting = true;
  bool guide_requeue = true;
  // A run without a guide path: "keep", it goes without pairs
  // (guide_failure decides whether the plan fails); "released", EGO's
  // initControlPoints and check_collision_and_rebound (read at 03415f5): it
  // is joined to the next run and the joined run searched again; the last
  // run is dropped in a rebound, and in a first build or a repair it ends
  // the build with no pair added (guide_failure then has no effect).
  std::string rebound_runs = "released";
  // When no guide path is found for a run: "keep_pairs" keeps the pairs of
  // the other runs and goes on (EGO), "fail_plan" fails the plan.
  std::string guide_failure = "keep_pairs";
  // How the first build of a plan finds its runs: "polygon_edges" samples
  // the control polygon's edges every half cell, merges runs apart by at most
  // two free samples, gives pairs to the bounding free points too and meets
  // the guide path middle-first (EGO's initControlPoints); "control_points"
  // tests the points only and pairs the points strictly inside a run. The
  // rebound's builds test points (as EGO's rebound does).
  std::string segmentation = "polygon_edges";
  // The pairs added during a plan: "new_points" gives pairs only to the
  // control points no pair accounts for, strictly inside their runs, at the
  // first crossing of the guide path (in the rebound and in the repair
  // after a colliding solve); "released" as EGO: the rebound pairs every
  // point of a run that holds a new point, its free ends included, meeting
  // the guide path middle-first, and the repair builds anew as the first
  // build does (segmentation), on top of the pairs already there.
  std::string new_pairs = "released";
  // Where two released runs meet (a free point ending one and starting the
  // next): "shared", both pair it, and the rebound's scan goes on at the
  // point after a run; "released", EGO (03415f5): the two ends move apart
  // around their middle, so neither pairs it (the guide searches keep the
  // original ends), and the rebound's scan resumes two points after a run's
  // free end, so a one-point run right behind it is missed.
  std::string run_ends = "released";
  // The pairs of a released run's points without a crossing of their own
  // (its ends, a point whose normal misses the guide path): "nearest", the
  // nearest paired point's; "released", EGO's chain (the points after the
  // run's last crossing copy that one's, those before it the next pair to
  // their right), and a run of one edge pairs its first end with itself,
  // towards the crossing, the second end copying it.
  std::string pair_copies = "released";
  // The last examined control point of N (at most N - 4): "fraction",
  // floor(N check_fraction); "released", EGO's N - 3 - floor((N - 6) (1 -
  // check_fraction)), for 2/3 one less than floor(2N/3) for some N.
  std::string examined_end = "released";
  // Where the rebound's scan starts: "free_points", at Q3 (the first free
  // control point), a run starting at the point before its first blocked
  // one; "released", EGO: at Q2, a run found only at a new point (blocked
  // and behind none of its pairs' planes) and its free start searched
  // backwards (Q0 when none), so that a run reaching back over known
  // points or into the fixed start still has a free end.
  std::string rebound_scan_start = "released";
  // How p is found between Q_j and its crossing of the guide path:
  // "from_point", samples a whole number of cells from Q_j, p one cell out
  // of the first blocked one met from the crossing (Q_j when none); "released",
  // EGO: samples a cell apart from the crossing towards Q_j, p one cell back
  // from the first blocked one (not clipped to the crossing), or the last
  // sample, within a cell of Q_j; no pair closer than 1e-5 m.
  std::string pair_march = "released";
  void describe(ParamTable& t);
};

/// A run of colliding control points: Q_in and Q_out are free, every Q_j with
/// in < j < out is blocked.
struct CollisionSegment {
  int in = 0;
  int out = 0;
};

/// Finds the runs of blocked control points among Q_first .. Q_last (inclusive);
/// a run reaching Q_last is closed by the first free point after it (none:
/// dropped, and *open_run set when given). After a run the scan goes on
/// `resume` points past its free end (EGO's rebound: 2). A run starts at the
/// point before its first blocked one, or with `backward_start` at the first
/// free point before it (Q0 when none; EGO's rebound). With `trigger` only a
/// blocked point whose entry is nonzero starts a run (EGO's rebound: a new
/// point), the blocked points before it joining the run.
std::vector<CollisionSegment> find_collision_segments(const ControlPoints& q,
                                                      const OccupancyGrid& grid, int first,
                                                      int last, bool* open_run = nullptr,
                                                      int resume = 1,
                                                      bool backward_start = false,
                                                      const std::vector<char>* trigger = nullptr);

/// EGO's runs on the control polygon of Q_{first-1} .. Q_last: each edge
/// (Q_{i-1}, Q_i) is sampled every `step` m; a run starts at the edge's
/// first point (the previous edge's when that point is blocked) and ends at
/// the edge's last point where the samples turn free,
/// once more than two free samples follow (fewer: the runs merge). A run still
/// open after Q_last ends at the first free control point (none: dropped,
/// *open_run set when given).
std::vector<CollisionSegment> find_edge_segments(const ControlPoints& q, const OccupancyGrid& grid,
                                                 int first, int last, double step,
                                                 bool* open_run = nullptr);

/// Builds anchor pairs with a reusable guide-path search.
class AnchorPairBuilder {
 public:
  explicit AnchorPairBuilder(AnchorPairParams params = {});

  /// Adds pairs to `pairs` (size N) for every collision segment among the
  /// free control points of `q` (the first and last kBsplineDegree are fixed
  /// and only the first check_fraction is examined). Only control points in
  /// `only_new` (when not null: entry j != 0) get pairs; with new_pairs =
  /// "released" every point of a run that holds one does. Returns false when a
  /// guide path cannot be found (the plan fails), true otherwise; `added`
  /// counts the pairs added; `open_run` is set when a run has no free point
  /// after it. With guide_failure = "keep_pairs" a missing guide path only
  /// leaves its run without pairs.
  bool build(const ControlPoints& q, const OccupancyGrid& grid, AnchorPairs& pairs,
             int* added = nullptr, const std::vector<char>* only_new = nullptr,
             bool* open_run = nullptr);

  /// The last index examined for N control points.
  int last_checked(int n) const;
  /// The first index the rebound's scan examines.
  int first_rebound_checked() const { return first_rebound_; }

  const AnchorPairParams& params() const { return params_; }

 private:
  /// A run with its guide path and the points it pairs.
  struct GuidedRun {
    CollisionSegment seg;       // the guide search's ends
    int lo = 0, hi = 0;         // the points that may get a pair
    int inner_lo = 0, inner_hi = 0;  // the points that look for a crossing
    std::vector<Vec2> path;
  };

  /// The guide path between the run's free ends; false when there is none.
  bool guide_path(const ControlPoints& q, const OccupancyGrid& grid, const CollisionSegment& seg,
                  std::vector<Vec2>& path);
  /// Pairs the points of `run`. `released`: EGO's pairing of a run (an edge
  /// run of the first build, or a whole run of the released rebound): its
  /// ends get pairs too, the guide path is met middle-first, a run of one
  /// edge takes EGO's corner case.
  void pair_run(const ControlPoints& q, const OccupancyGrid& grid, const GuidedRun& run,
                AnchorPairs& pairs, int& added, const std::vector<char>* only_new,
                bool released) const;

  AnchorPairParams params_;
  AStarSearch search_;
  // The string choices read per call in the rebound's hot path, resolved once.
  int first_rebound_ = kBsplineDegree;
  bool examined_released_ = false;
  bool march_released_ = false;
};

}  // namespace ranav
