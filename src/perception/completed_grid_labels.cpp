#include "perception/completed_grid_labels.hpp"

#include <array>
#include <cmath>

#include "common/error.hpp"
#include "perception/ssc/scan_frame.hpp"
#include "perception/ssc/semantic_ground_truth.hpp"

namespace ranav {

void CompletedGridLabelParams::describe(ParamTable& t) {
  t.add("lmscnet_model", model, "perception_mode=lmscnet: the scene completion model file");
  t.add("lmscnet_period_s", period_s, "perception_mode=lmscnet: a 3-D scan is completed every period (s)", 0.01, 1e3);
  t.add("lmscnet_search_voxels", search_voxels,
        "perception_mode=lmscnet: a hit in a column without obstacle voxels takes the majority of this many voxels "
        "around",
        0, 8);
  t.add("lmscnet_max_age_s", max_age_s, "perception_mode=lmscnet: an older completed grid labels nothing (s)", 0,
        1e3);
}

CompletedGridLabels::CompletedGridLabels(std::shared_ptr<const SceneCompleter> completer,
                                         const CompletedGridLabelParams& params)
    : completer_(std::move(completer)), params_(params) {
  if (!completer_) throw InputError("perception_mode=lmscnet needs a scene completion model");
}

namespace {

bool is_obstacle(uint8_t c) { return c >= ssc::Building && c < ssc::kNumClasses; }

// The most frequent obstacle class of `counts` (ties: smaller id), Empty if none.
uint8_t majority(const std::array<int, ssc::kNumClasses>& counts) {
  uint8_t best = ssc::Empty;
  for (uint8_t c = ssc::Building; c < ssc::kNumClasses; ++c)
    if (counts[c] > 0 && (best == ssc::Empty || counts[c] > counts[best])) best = c;
  return best;
}

}  // namespace

void CompletedGridLabels::update(const Scan3D& cloud) {
  const ssc::GridSpec& spec = completer_->grid();
  ssc::SscFrame frame = ssc::voxelize_scan(cloud, spec, completer_->needs_free_space());
  frame.hit_class.clear();  // the simulator's labels of the returns: not the network's input
  grid_ = completer_->complete(frame);
  centre_ = cloud.origin.head<2>();
  grid_t_ = cloud.t;
  ++frames_;
  column_class_.assign(static_cast<size_t>(spec.nx) * spec.ny, ssc::Empty);
  for (int y = 0; y < spec.ny; ++y)
    for (int x = 0; x < spec.nx; ++x) {
      std::array<int, ssc::kNumClasses> counts{};
      for (int z = 0; z < spec.nz; ++z) {
        const uint8_t c = grid_[spec.index(x, y, z)];
        if (is_obstacle(c)) ++counts[c];
      }
      column_class_[static_cast<size_t>(y) * spec.nx + x] = majority(counts);
    }
}

void CompletedGridLabels::relabel(Scan& scan) const {
  const ssc::GridSpec& spec = completer_->grid();
  const bool fresh = has_grid() && scan.t - grid_t_ <= params_.max_age_s;
  const double v = spec.voxel_m;
  const Vec2 lo = centre_ - 0.5 * v * Vec2(spec.nx, spec.ny);
  const int r = params_.search_voxels;
  for (ScanRay& ray : scan.rays) {
    ray.cls = SemanticClass::Unknown;
    if (!ray.hit || !fresh) continue;
    const int cx = static_cast<int>(std::floor((ray.point.x() - lo.x()) / v));
    const int cy = static_cast<int>(std::floor((ray.point.y() - lo.y()) / v));
    if (cx < 0 || cy < 0 || cx >= spec.nx || cy >= spec.ny) continue;
    uint8_t c = column_class_[static_cast<size_t>(cy) * spec.nx + cx];
    if (c == ssc::Empty && r > 0) {
      std::array<int, ssc::kNumClasses> counts{};
      for (int y = std::max(0, cy - r); y <= std::min(spec.ny - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(spec.nx - 1, cx + r); ++x)
          ++counts[column_class_[static_cast<size_t>(y) * spec.nx + x]];
      c = majority(counts);
    }
    if (c != ssc::Empty) ray.cls = ssc::obstacle_class(c);
  }
}

}  // namespace ranav
