// Learned semantics for the 2-D tracker (issue 9, `perception_mode=lmscnet`):
// the labels of the planar scan's hits come from the latest semantic grid
// completed by the network from a 3-D scan, never from the simulator.
//
// Why relabel hits rather than replace the tracker: the network runs at a
// lower rate than the 2-D scan (a frame costs ~13 ms on one core), while the
// tracker needs every scan for velocities. Objects at rest keep their voxels
// between two network frames, so a stale grid labels them correctly; a
// walker leaves its voxels and reads as `unknown`, which the type classifier
// treats like a person (never Type I), so its risk type still follows its
// speed.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "perception/scan_clustering.hpp"
#include "perception/scene_completer.hpp"
#include "sensing/lidar3d.hpp"
#include "sensing/scan.hpp"

namespace ranav {

struct CompletedGridLabelParams {
  std::string model = "results/models/lmscnet.pt";  // the completer's file (relative to the working directory)
  double period_s = 1.0;        // a 3-D scan is completed every period (s); the 2-D scans in between reuse it
  int search_voxels = 1;        // a hit whose own column holds no obstacle takes the majority of this many voxels around
  double max_age_s = 3.0;       // an older grid labels nothing (s)
  bool extent_from_grid = true; // a cluster's extent also covers the completed columns of its class joined to its hits
  double extent_max_m = 3.0;    // ... within this distance of the cluster's centre (m)
  void describe(ParamTable& t);
};

class CompletedGridLabels {
 public:
  CompletedGridLabels(std::shared_ptr<const SceneCompleter> completer, const CompletedGridLabelParams& params);

  /// Voxelises `cloud` in the completer's grid (centred on the sensor,
  /// occupancy and free space only: the returns' classes are not read) and
  /// completes it.
  void update(const Scan3D& cloud);
  /// Each hit's class from the latest grid: the most frequent obstacle class
  /// (building, wall, tree, vehicle, person) of the hit's column, else of the
  /// (2 search_voxels + 1)^2 columns around it; unknown where there is none,
  /// outside the grid, or before the first grid. Ties go to the smaller
  /// class id.
  void relabel(Scan& scan) const;
  /// Grows cluster `c` of `scan` (its class from relabel) over the completed
  /// columns of its class that are 4-connected to the columns of its hits,
  /// within extent_max_m of its centre: the parts of an object the sensor
  /// does not see (the far side of a parked car) that the network completed.
  /// A box keeps its yaw and grows to the columns' centres along its axes; a
  /// circle keeps its centre and grows its radius to the farthest column
  /// centre. Does nothing without a fresh grid or for an unknown cluster.
  void grow_extent(ScanCluster& c, const Scan& scan) const;

  /// The 3-D sensing the completer was trained with (SceneCompleter::sensor).
  CompletionSensor sensor() const { return completer_->sensor(); }

  bool has_grid() const { return !grid_.empty(); }
  const std::vector<uint8_t>& grid() const { return grid_; }
  /// World position of the grid's horizontal centre (the 3-D sensor's x, y).
  const Vec2& centre() const { return centre_; }
  double grid_time() const { return grid_t_; }
  /// Frames completed so far.
  int frames() const { return frames_; }

 private:
  std::shared_ptr<const SceneCompleter> completer_;
  CompletedGridLabelParams params_;
  std::vector<uint8_t> grid_;
  /// Column (x, y) of world point p, or false outside the grid.
  bool column_of(const Vec2& p, int& cx, int& cy) const;
  Vec2 column_centre(int cx, int cy) const;

  std::vector<uint8_t> column_class_;  // per column: its most frequent obstacle class, or Empty
  Vec2 centre_ = Vec2::Zero();
  double grid_t_ = 0.0;
  int frames_ = 0;
};

}  // namespace ranav
