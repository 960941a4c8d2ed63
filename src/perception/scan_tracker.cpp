#include "perception/scan_tracker.hpp"

#include <algorithm>
#include <tuple>

namespace ranav {

void ScanTrackerParams::describe(ParamTable& t) {
  clustering.describe(t);
  kalman.describe(t);
  types.describe(t);
  occlusion.describe(t);
  label_noise.describe(t);
  t.add("track_gate_moving_m", gate_moving_m, "association gate around a moving-class track's predicted centre (m)", 0.01, 100);
  t.add("track_gate_static_m", gate_static_m, "association gate of a static-class track beyond its radius (m)", 0.01, 100);
  t.add("track_confirm_hits", confirm_hits, "hits before a track is reported", 1, 1000);
  t.add("track_forget_after_s", forget_after_s, "a track unseen for longer is forgotten (s)", 0, 1e6);
  t.add("track_extent_smoothing", extent_smoothing, "weight of a new cluster's extent in a moving track's extent (radius, box)", 0, 1);
}

ScanTracker::ScanTracker(const ScanTrackerParams& params, RandomStream label_noise_stream)
    : params_(params), noise_rng_(label_noise_stream) {}

Vec2 ScanTracker::track_position(const Track& tr) const {
  return tr.static_kind ? tr.position : tr.kf.position();
}

void ScanTracker::absorb(Track& tr, const ScanCluster& c, const Scan& scan, bool first) {
  const double t = scan.t;
  ++tr.votes[static_cast<int>(c.cls)];
  // Majority over the track's life; a tie keeps the current class.
  int best = static_cast<int>(tr.cls);
  for (int k = 0; k < 6; ++k)
    if (tr.votes[k] > tr.votes[best]) best = k;
  tr.cls = static_cast<SemanticClass>(best);
  if (tr.static_kind) {
    tr.position = c.center;
    tr.radius = c.radius;
    tr.half_extent = c.half_extent;
    tr.yaw = c.yaw;
  } else {
    // A partly hidden cluster shows only part of the object: its extent is
    // not a measurement of the object's size.
    const double w = first ? 1.0 : c.partially_occluded ? 0.0 : params_.extent_smoothing;
    tr.radius = (1.0 - w) * tr.radius + w * c.radius;
    tr.half_extent = (1.0 - w) * tr.half_extent + w * c.half_extent;
    tr.yaw = c.yaw;
    // A circle's centre is fitted with the track's smoothed radius, so that
    // the ray-count quantisation of one scan's radius and partial occlusion
    // do not show up as motion.
    Vec2 z = c.center;
    if (c.circle && !first) {
      ScanCluster refit = c;
      refit_circle(scan, params_.clustering, tr.radius, refit);
      z = refit.center;
    }
    if (first)
      tr.kf.init(z, params_.kalman);
    else
      tr.kf.update(z, params_.kalman);
  }
  ++tr.hits;
  tr.last_seen = t;
  tr.t = t;
  tr.truth_id = c.truth_id;
}

void ScanTracker::update(const Scan& input) {
  const Scan* scan = &input;
  Scan noisy;
  if (params_.label_noise.enabled) {
    noisy = input;
    apply_label_noise(noisy, params_.label_noise, noise_rng_);
    scan = &noisy;
  }
  const double t = scan->t;
  clusters_ = cluster_scan(*scan, params_.clustering);

  // ---- predict every moving-kind track to the scan time
  for (Track& tr : tracks_) {
    if (!tr.static_kind) tr.kf.predict(t - tr.t, params_.kalman);
    tr.t = std::max(tr.t, t);
  }

  // ---- gated greedy nearest-neighbour association
  std::vector<std::tuple<double, int, int>> pairs;  // (distance, track, cluster)
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i) {
    const Track& tr = tracks_[i];
    const Vec2 p = track_position(tr);
    for (int j = 0; j < static_cast<int>(clusters_.size()); ++j) {
      const ScanCluster& c = clusters_[j];
      if (is_static_class(c.cls) != tr.static_kind) continue;
      const double d = (c.center - p).norm();
      const double gate = tr.static_kind ? params_.gate_static_m + std::max(tr.radius, c.radius)
                                         : params_.gate_moving_m;
      if (d <= gate) pairs.emplace_back(d, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> track_used(tracks_.size(), 0), cluster_used(clusters_.size(), 0);
  for (const auto& [d, i, j] : pairs) {
    if (track_used[i] || cluster_used[j]) continue;
    track_used[i] = cluster_used[j] = 1;
    absorb(tracks_[i], clusters_[j], *scan, false);
  }
  // ---- new tracks from unassociated clusters, in ray order
  for (int j = 0; j < static_cast<int>(clusters_.size()); ++j) {
    if (cluster_used[j]) continue;
    Track tr;
    tr.id = next_id_++;
    tr.static_kind = is_static_class(clusters_[j].cls);
    tr.cls = clusters_[j].cls;
    tr.first_seen = t;
    absorb(tr, clusters_[j], *scan, true);
    tracks_.push_back(tr);
  }
  // ---- forget
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) { return t - tr.last_seen > params_.forget_after_s; }),
                tracks_.end());
  // ---- types
  for (Track& tr : tracks_) {
    const double speed = tr.static_kind ? 0.0 : tr.kf.velocity().norm();
    tr.type = classify_obstacle_type(tr.cls, speed, tr.hits, tr.moving, params_.types);
  }
  corners_ = detect_occlusion_corners(*scan, params_.occlusion, seen_map_);
  publish();
}

void ScanTracker::publish() {
  objects_.clear();
  for (const Track& tr : tracks_) {
    if (tr.hits < params_.confirm_hits) continue;
    PerceivedObject o;
    o.id = tr.id;
    o.cls = tr.cls;
    o.type = tr.type;
    o.position = track_position(tr);
    o.velocity = tr.static_kind || is_static_class(tr.cls) ? Vec2::Zero() : tr.kf.velocity();
    o.radius = tr.radius;
    o.half_extent = tr.half_extent;
    o.yaw = tr.yaw;
    o.last_seen = tr.last_seen;
    o.first_seen = tr.first_seen;
    o.hits = tr.hits;
    o.truth_id = tr.truth_id;
    objects_.push_back(o);
  }
}

}  // namespace ranav
