// Splits one scan's hits into objects. Consecutive hits (in ray order, the
// scan's last ray neighbouring its first in a full circle) join one cluster
// while the gap between their points stays under a range-dependent
// threshold; a cluster is then split where the semantic label changes (a
// person standing against a wall is a separate object). Each cluster gets
// the majority class of its hits and an extent:
//  - person, tree, unknown: a circle. A 2-D scan sees only the near side,
//    so the centroid of the points lies in front of the true centre. The
//    radius is half the chord between the first and last point; the centre
//    is the fixed-radius least-squares circle fit through the points,
//    started one radius behind the nearest point along the mean bearing.
//  - vehicle, building, wall: the oriented box of the points (closeness
//    criterion by default, see ClusteringParams::box_criterion).
//    A vehicle seen on one face gets the depth of `vehicle_half_width`
//    added away from the sensor; a building keeps the box of its visible
//    part (its back is unseen).
#pragma once
#include <string>
#include <vector>

#include "common/params.hpp"
#include "perception/perceived_object.hpp"
#include "sensing/scan.hpp"

namespace ranav {

struct ClusteringParams {
  double gap_m = 0.25;             // gap allowed between consecutive points of one object at range 0 (m)
  double gap_per_m = 0.015;        // extra gap per metre of range (rays spread with range)
  /// Adaptive breakpoint (Borges & Aldon): a surface seen at incidence down to
  /// this angle to the ray still forms one object; the allowed gap grows with
  /// r sin(d_theta) / sin(angle - d_theta). 0 disables it.
  double breakpoint_angle_deg = 10.0;
  int min_points = 2;              // clusters with fewer hits are dropped as noise
  int label_run_min = 3;           // shorter runs of a different label are absorbed (label noise)
  double min_circle_radius = 0.1;  // m, clamp of the circle model's radius
  double max_circle_radius = 2.0;  // m
  int circle_fit_iterations = 8;   // Gauss-Newton steps of the circle fit
  double vehicle_half_width = 0.9; // m, depth prior of a vehicle seen on one face
  double vehicle_half_length = 2.1; // m, length prior of a vehicle's box shape memory (ScanTracker)
  double box_yaw_step_deg = 1.0;   // angular step of the box orientation search
  /// Box orientation criterion: "closeness" (Zhang et al. 2017, L-shape
  /// fitting: points close to two box edges; right for a vehicle seen on two
  /// faces) or "area" (minimum area; aligns an L's box with its hypotenuse).
  std::string box_criterion = "closeness";
  double box_closeness_floor_m = 0.01;  // distance floor d0 of the closeness score (m)
  void describe(ParamTable& t);
};

/// One object in one scan.
struct ScanCluster {
  std::vector<int> rays;  // indices into Scan::rays, in ray order
  SemanticClass cls = SemanticClass::Unknown;
  int truth_id = -1;  // majority ScanRay::object_id (evaluation only)
  bool circle = true; // circle model (else box)
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  Vec2 half_extent = Vec2::Zero();
  double yaw = 0.0;
  /// Something nearer hides one of its ends (or it touches the edge of a
  /// limited field of view): its extent is only a lower bound.
  bool partially_occluded = false;
};

/// True for building, wall and tree (the paper's Type I classes).
bool is_static_class(SemanticClass c);
/// True for the classes modelled as circles (person, tree, unknown).
bool is_circle_class(SemanticClass c);

/// True when the scan covers the full circle (its last ray neighbours its first).
bool is_full_circle_scan(const Scan& scan);

/// Re-places circle cluster `c` with a known radius (e.g. its track's): the
/// fixed-radius least-squares fit through its points.
void refit_circle(const Scan& scan, const ClusteringParams& params, double radius, ScanCluster& c);

/// Clusters the hits of `scan` into objects, in ray order of their first ray.
std::vector<ScanCluster> cluster_scan(const Scan& scan, const ClusteringParams& params);

}  // namespace ranav
