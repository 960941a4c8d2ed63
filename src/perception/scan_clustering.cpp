#include "perception/scan_clustering.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ranav {

void ClusteringParams::describe(ParamTable& t) {
  t.add("cluster_gap_m", gap_m, "largest gap between consecutive points of one object at range 0 (m)", 0.01, 5);
  t.add("cluster_gap_per_m", gap_per_m, "extra gap allowed per metre of range", 0, 1);
  t.add("cluster_breakpoint_angle_deg", breakpoint_angle_deg,
        "smallest incidence angle of a surface that still forms one cluster (adaptive breakpoint; 0: off) (deg)", 0, 89);
  t.add("cluster_min_points", min_points, "clusters with fewer hits are dropped", 1, 1000);
  t.add("cluster_label_run_min", label_run_min, "runs of a different label shorter than this are absorbed", 1, 100);
  t.add("cluster_min_circle_radius", min_circle_radius, "smallest radius of a circle-modelled object (m)", 0.01, 10);
  t.add("cluster_max_circle_radius", max_circle_radius, "largest radius of a circle-modelled object (m)", 0.01, 50);
  t.add("cluster_circle_fit_iterations", circle_fit_iterations, "Gauss-Newton steps of the circle fit", 0, 100);
  t.add("vehicle_half_width", vehicle_half_width, "depth prior of a vehicle seen on one face (m)", 0, 10);
  t.add("box_criterion", box_criterion, "box orientation criterion: closeness (L-shape fitting) or area (minimum area)", {"closeness", "area"});
  t.add("box_closeness_floor_m", box_closeness_floor_m, "distance floor of the closeness criterion (m)", 1e-4, 10);
  t.add("vehicle_half_length", vehicle_half_length, "length prior of a tracked vehicle seen in part (m)", 0, 20);
  t.add("box_yaw_step_deg", box_yaw_step_deg, "yaw step of the minimum-area box search (deg)", 0.1, 45);
}

bool is_static_class(SemanticClass c) {
  return c == SemanticClass::Building || c == SemanticClass::Wall || c == SemanticClass::Tree;
}

bool is_circle_class(SemanticClass c) {
  return c == SemanticClass::Person || c == SemanticClass::Tree || c == SemanticClass::Unknown;
}

namespace {

int class_index(SemanticClass c) { return static_cast<int>(c); }

/// Majority vote; ties go to the lower enum value so the result is defined.
SemanticClass majority_class(const Scan& scan, const std::vector<int>& rays) {
  std::array<int, kSemanticClassCount> votes{};
  for (int i : rays) ++votes[class_index(scan.rays[i].cls)];
  int best = 0;
  for (int c = 1; c < kSemanticClassCount; ++c)
    if (votes[c] > votes[best]) best = c;
  return static_cast<SemanticClass>(best);
}

int majority_truth_id(const Scan& scan, const std::vector<int>& rays) {
  std::vector<int> ids;
  ids.reserve(rays.size());
  for (int i : rays) ids.push_back(scan.rays[i].object_id);
  std::sort(ids.begin(), ids.end());
  int best = -1, best_n = 0;
  for (size_t a = 0; a < ids.size();) {
    size_t b = a;
    while (b < ids.size() && ids[b] == ids[a]) ++b;
    if (static_cast<int>(b - a) > best_n) {
      best_n = static_cast<int>(b - a);
      best = ids[a];
    }
    a = b;
  }
  return best;
}

/// Fixed-radius fit: minimises sum (|p_i - c| - r)^2 by Gauss-Newton from
/// `start`. An arc fits a circle on either side; the object's centre is
/// behind the points, and a fit that wanders off by more than a radius is a
/// degenerate arc: both fall back to the start.
Vec2 fixed_radius_fit(const Scan& scan, const std::vector<int>& rays, double radius, const Vec2& start,
                      int iterations) {
  if (rays.size() < 3) return start;
  double mean_range = 0.0;
  for (int i : rays) mean_range += (scan.rays[i].point - scan.origin).norm();
  mean_range /= static_cast<double>(rays.size());
  Vec2 center = start;
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Vec2 jtr = Vec2::Zero();
    for (int i : rays) {
      const Vec2 d = scan.rays[i].point - center;
      const double n = d.norm();
      if (n < 1e-9) continue;
      const Vec2 j = -d / n;  // d(|p - c|)/dc
      jtj += j * j.transpose();
      jtr += j * (n - radius);
    }
    if (std::abs(jtj.determinant()) < 1e-12) break;
    const Vec2 step = -(jtj.inverse() * jtr);
    center += step;
    if (step.norm() < 1e-6) break;
  }
  const bool behind = (center - scan.origin).norm() > mean_range;
  if (!behind || (center - start).norm() > radius || !std::isfinite(center.x()) ||
      !std::isfinite(center.y()))
    return start;
  return center;
}

/// The start of a circle fit: one radius behind the nearest point, along
/// the mean bearing (the nearest point of a circle is one radius in front
/// of its centre).
Vec2 circle_start(const Scan& scan, const std::vector<int>& rays, double radius) {
  Vec2 bearing = Vec2::Zero();
  double nearest = std::numeric_limits<double>::infinity();
  for (int i : rays) {
    const Vec2 d = scan.rays[i].point - scan.origin;
    const double r = d.norm();
    if (r > 0) bearing += d / r;
    nearest = std::min(nearest, r);
  }
  bearing = bearing.norm() > 0 ? Vec2(bearing.normalized()) : Vec2(1, 0);
  return scan.origin + bearing * (nearest + radius);
}

void fit_circle(const Scan& scan, const ClusteringParams& p, ScanCluster& c) {
  const Vec2& first = scan.rays[c.rays.front()].point;
  const Vec2& last = scan.rays[c.rays.back()].point;
  // The extreme rays fall inside the silhouette by half a ray spacing each
  // on average, so the chord between them is short by about one spacing.
  const double spacing = scan.rays.size() > 1 ? std::abs(scan.rays[1].angle - scan.rays[0].angle) : 0.0;
  const double chord_range = 0.5 * (scan.rays[c.rays.front()].range + scan.rays[c.rays.back()].range);
  c.radius = std::clamp(0.5 * ((last - first).norm() + chord_range * spacing), p.min_circle_radius,
                        p.max_circle_radius);
  c.center = fixed_radius_fit(scan, c.rays, c.radius, circle_start(scan, c.rays, c.radius),
                              p.circle_fit_iterations);
  c.half_extent = Vec2(c.radius, c.radius);
  c.yaw = 0.0;
  c.circle = true;
}

/// The box axes (ax, ay) of each yaw the box search tries: 0, step, ... below
/// 90 degrees. Made once per scan and shared by its boxes.
struct YawAxes {
  double yaw;
  Vec2 ax, ay;
};

std::vector<YawAxes> box_yaws(const ClusteringParams& p) {
  const double step = deg2rad(p.box_yaw_step_deg);
  const int n_steps = std::max(1, static_cast<int>(std::floor(0.5 * kPi / step)));
  std::vector<YawAxes> out;
  out.reserve(static_cast<size_t>(n_steps));
  for (int k = 0; k < n_steps; ++k) {
    const double yaw = k * step;
    out.push_back({yaw, unit(yaw), unit(yaw + 0.5 * kPi)});
  }
  return out;
}

/// False when a closeness score that is `partial` with `left` points to go,
/// each adding at most `top` (1 / d0), cannot end above `bar`: the rest of the
/// sum, rounded, exceeds partial + left * top by a relative 1e-10 at most for
/// fewer than a million points, well inside the 1e-9 allowed here. A yaw given
/// up this way could not have been chosen: the fit is the one of the full sums.
bool can_pass(double partial, size_t left, double top, double bar) {
  return !((partial + static_cast<double>(left) * top) * (1.0 + 1e-9) < bar);
}

/// A box cluster's points as two arrays, and each point in the axes of the
/// yaw being tried, for the search to run over two points at a time. The
/// point arrays are padded to an even length with a copy of the last point:
/// a copy moves no bound, and the closeness score sums the first `n` only.
struct BoxPoints {
  size_t n = 0;
  std::vector<double> x, y, px, py;

  void gather(const Scan& scan, const std::vector<int>& rays) {
    n = rays.size();
    const size_t padded = n + n % 2;
    x.resize(padded);
    y.resize(padded);
    px.resize(padded);
    py.resize(padded);
    for (size_t i = 0; i < padded; ++i) {
      const Vec2& q = scan.rays[rays[std::min(i, n - 1)]].point;
      x[i] = q.x();
      y[i] = q.y();
    }
  }
};

/// Projects the points onto the axes of `y` (into px, py) and returns their
/// bounds: the values of folding Eigen's `cwiseMin` / `cwiseMax` over the
/// points in order. Two lanes find the same values; which of two equal zeros
/// (+0, -0) a bound keeps may differ from the ordered fold, and no fit
/// depends on it: a bound enters only through hi - lo, lo + hi and the
/// distances of points to it (floored at d0 > 0), which a zero's sign leaves
/// unchanged unless both bounds are zero, and then every point is, and both
/// folds keep the first point's.
void project_bounds(BoxPoints& b, const YawAxes& y, Vec2& lo, Vec2& hi) {
  const size_t m = b.x.size();
  constexpr double inf = std::numeric_limits<double>::infinity();
#if defined(__SSE2__)
  const __m128d axx = _mm_set1_pd(y.ax.x()), axy = _mm_set1_pd(y.ax.y());
  const __m128d ayx = _mm_set1_pd(y.ay.x()), ayy = _mm_set1_pd(y.ay.y());
  __m128d lox = _mm_set1_pd(inf), loy = lox, hix = _mm_set1_pd(-inf), hiy = hix;
  for (size_t i = 0; i < m; i += 2) {
    const __m128d qx = _mm_loadu_pd(&b.x[i]), qy = _mm_loadu_pd(&b.y[i]);
    const __m128d u = _mm_add_pd(_mm_mul_pd(qx, axx), _mm_mul_pd(qy, axy));
    const __m128d v = _mm_add_pd(_mm_mul_pd(qx, ayx), _mm_mul_pd(qy, ayy));
    _mm_storeu_pd(&b.px[i], u);
    _mm_storeu_pd(&b.py[i], v);
    // (u < lo ? u : lo): Eigen's cwiseMin, which keeps the earlier of equals.
    lox = _mm_min_pd(u, lox);
    loy = _mm_min_pd(v, loy);
    hix = _mm_max_pd(u, hix);
    hiy = _mm_max_pd(v, hiy);
  }
  double l[2][2], h[2][2];
  _mm_storeu_pd(l[0], lox);
  _mm_storeu_pd(l[1], loy);
  _mm_storeu_pd(h[0], hix);
  _mm_storeu_pd(h[1], hiy);
  lo = Vec2(std::min(l[0][0], l[0][1]), std::min(l[1][0], l[1][1]));
  hi = Vec2(std::max(h[0][0], h[0][1]), std::max(h[1][0], h[1][1]));
#else
  lo = Vec2(inf, inf);
  hi = -lo;
  for (size_t i = 0; i < m; ++i) {
    b.px[i] = b.x[i] * y.ax.x() + b.y[i] * y.ax.y();
    b.py[i] = b.x[i] * y.ay.x() + b.y[i] * y.ay.y();
    lo = Vec2(std::min(lo.x(), b.px[i]), std::min(lo.y(), b.py[i]));
    hi = Vec2(std::max(hi.x(), b.px[i]), std::max(hi.y(), b.py[i]));
  }
#endif
}

/// Zhang et al. 2017: each point scores 1 / (distance to the nearer of the
/// two box edges it is closest to, floored at d0), summed in point order.
/// -inf when, checked every 16 points, the score can no longer pass `bar`.
double closeness_score(const BoxPoints& b, const Vec2& lo, const Vec2& hi, double floor_m, double bar) {
  const double top_term = 1.0 / floor_m;  // no point adds more
  const size_t n = b.n;
  auto term = [&](size_t i) {
    const double d1 = std::min(hi.x() - b.px[i], b.px[i] - lo.x());
    const double d2 = std::min(hi.y() - b.py[i], b.py[i] - lo.y());
    return 1.0 / std::max(std::min(d1, d2), floor_m);
  };
  double score = 0.0;
  size_t i = 0;
#if defined(__SSE2__)
  // The terms two at a time, added one at a time: the sum's order is kept.
  // std::min(a, b) is (b < a ? b : a), _mm_min_pd(b, a); likewise max.
  const __m128d hx = _mm_set1_pd(hi.x()), lx = _mm_set1_pd(lo.x());
  const __m128d hy = _mm_set1_pd(hi.y()), ly = _mm_set1_pd(lo.y());
  const __m128d fl = _mm_set1_pd(floor_m), one = _mm_set1_pd(1.0);
  for (; i + 1 < n; i += 2) {
    const __m128d u = _mm_loadu_pd(&b.px[i]), v = _mm_loadu_pd(&b.py[i]);
    const __m128d d1 = _mm_min_pd(_mm_sub_pd(u, lx), _mm_sub_pd(hx, u));
    const __m128d d2 = _mm_min_pd(_mm_sub_pd(v, ly), _mm_sub_pd(hy, v));
    double t[2];
    _mm_storeu_pd(t, _mm_div_pd(one, _mm_max_pd(fl, _mm_min_pd(d2, d1))));
    score += t[0];
    score += t[1];
    if ((i + 1) % 16 == 15 && !can_pass(score, n - 2 - i, top_term, bar))
      return -std::numeric_limits<double>::infinity();
  }
#endif
  for (; i < n; ++i) {
    score += term(i);
    if (i % 16 == 15 && !can_pass(score, n - 1 - i, top_term, bar)) return -std::numeric_limits<double>::infinity();
  }
  return score;
}

void fit_box(const Scan& scan, const ClusteringParams& p, const std::vector<YawAxes>& yaws, BoxPoints& points,
             ScanCluster& c) {
  Vec2 best_lo = Vec2::Zero(), best_hi = Vec2::Zero();
  double best_yaw = 0.0;
  const bool closeness = p.box_criterion == "closeness";
  double best_score = -std::numeric_limits<double>::infinity();
  points.gather(scan, c.rays);
  for (const YawAxes& y : yaws) {
    Vec2 lo, hi;
    project_bounds(points, y, lo, hi);
    const double score = closeness ? closeness_score(points, lo, hi, p.box_closeness_floor_m, best_score + 1e-12)
                                   : -(hi.x() - lo.x()) * (hi.y() - lo.y());
    if (score > best_score + 1e-12) {
      best_score = score;
      best_lo = lo;
      best_hi = hi;
      best_yaw = y.yaw;
    }
  }
  Vec2 mid = 0.5 * (best_lo + best_hi);
  Vec2 half = 0.5 * (best_hi - best_lo);
  const Vec2 ax = unit(best_yaw), ay = unit(best_yaw + 0.5 * kPi);
  if (c.cls == SemanticClass::Vehicle) {
    // Seen on one face: the unseen depth lies along the thinner axis, away
    // from the sensor.
    const int a = half.x() <= half.y() ? 0 : 1;
    if (half[a] < p.vehicle_half_width) {
      const Vec2& axis = a == 0 ? ax : ay;
      const Vec2 rel = ax * mid.x() + ay * mid.y() - scan.origin;
      const double away = rel.dot(axis) >= 0 ? 1.0 : -1.0;
      mid[a] += away * (p.vehicle_half_width - half[a]);
      half[a] = p.vehicle_half_width;
    }
  }
  c.center = ax * mid.x() + ay * mid.y();
  c.half_extent = half;
  c.yaw = best_yaw;
  c.radius = half.norm();
  c.circle = false;
}

}  // namespace

bool is_full_circle_scan(const Scan& scan) {
  const size_t n = scan.rays.size();
  if (n < 2) return false;
  const double spacing = std::abs(scan.rays[1].angle - scan.rays[0].angle);
  const double wrap = std::remainder(scan.rays[0].angle - scan.rays[n - 1].angle, 2.0 * kPi);
  return std::abs(std::abs(wrap) - spacing) < 0.5 * spacing;
}

void refit_circle(const Scan& scan, const ClusteringParams& params, double radius, ScanCluster& c) {
  c.radius = radius;
  c.center = fixed_radius_fit(scan, c.rays, radius, circle_start(scan, c.rays, radius),
                              params.circle_fit_iterations);
  c.half_extent = Vec2(radius, radius);
}

std::vector<ScanCluster> cluster_scan(const Scan& scan, const ClusteringParams& p) {
  const int n = static_cast<int>(scan.rays.size());
  std::vector<int> hits;
  hits.reserve(n);
  for (int i = 0; i < n; ++i)
    if (scan.rays[i].hit) hits.push_back(i);
  std::vector<std::vector<int>> groups;
  if (hits.empty()) return {};

  const double spacing = n > 1 ? std::abs(scan.rays[1].angle - scan.rays[0].angle) : 0.0;
  const double lambda = deg2rad(p.breakpoint_angle_deg);
  const double breakpoint_factor =
      lambda > spacing ? std::sin(spacing) / std::sin(lambda - spacing) : 0.0;
  auto joined = [&](int a, int b) {
    const ScanRay& ra = scan.rays[a];
    const ScanRay& rb = scan.rays[b];
    const double r = std::min(ra.range, rb.range);
    // Consecutive rays (one spacing apart) only: across a missed ray the
    // breakpoint model does not hold.
    const bool neighbours = std::abs(a - b) == 1 || std::abs(a - b) == n - 1;
    const double gap = p.gap_m + std::max(p.gap_per_m * r, neighbours ? r * breakpoint_factor : 0.0);
    return (ra.point - rb.point).norm() <= gap;
  };

  // ---- geometric groups of consecutive hits
  groups.push_back({hits[0]});
  for (size_t k = 1; k < hits.size(); ++k) {
    if (joined(hits[k - 1], hits[k]))
      groups.back().push_back(hits[k]);
    else
      groups.push_back({hits[k]});
  }
  // A full-circle scan: the last ray neighbours the first.
  const bool full = is_full_circle_scan(scan);
  if (groups.size() > 1 && full && joined(groups.back().back(), groups.front().front())) {
    std::vector<int> merged = groups.back();
    merged.insert(merged.end(), groups.front().begin(), groups.front().end());
    groups.front() = std::move(merged);
    groups.pop_back();
  }

  // An end is hidden when its outer neighbour ray hits something nearer.
  auto end_hidden = [&](int end, int step) {
    int j = end + step;
    if (full)
      j = (j + n) % n;
    else if (j < 0 || j >= n)
      return true;  // the edge of the field of view
    const ScanRay& r = scan.rays[j];
    return r.hit && r.range < scan.rays[end].range - p.gap_m;
  };

  // ---- split each group where the label changes for long enough
  std::vector<ScanCluster> clusters;
  std::vector<YawAxes> yaws;  // made when the first box is fitted
  BoxPoints box_points;       // the boxes' scratch arrays
  for (const auto& g : groups) {
    // Runs of equal labels; short runs take their predecessor's label.
    std::vector<std::pair<SemanticClass, std::vector<int>>> runs;
    for (int i : g) {
      const SemanticClass c = scan.rays[i].cls;
      if (runs.empty() || runs.back().first != c)
        runs.push_back({c, {i}});
      else
        runs.back().second.push_back(i);
    }
    std::vector<std::vector<int>> parts;
    std::vector<SemanticClass> part_label;
    for (size_t r = 0; r < runs.size(); ++r) {
      const bool short_run = static_cast<int>(runs[r].second.size()) < p.label_run_min;
      if (!parts.empty() && (short_run || runs[r].first == part_label.back())) {
        parts.back().insert(parts.back().end(), runs[r].second.begin(), runs[r].second.end());
      } else if (parts.empty() && short_run && r + 1 < runs.size()) {
        // A leading short run joins the next run.
        runs[r + 1].second.insert(runs[r + 1].second.begin(), runs[r].second.begin(),
                                  runs[r].second.end());
      } else {
        parts.push_back(runs[r].second);
        part_label.push_back(runs[r].first);
      }
    }
    for (auto& part : parts) {
      if (static_cast<int>(part.size()) < p.min_points) continue;
      ScanCluster c;
      c.rays = std::move(part);
      c.cls = majority_class(scan, c.rays);
      c.truth_id = majority_truth_id(scan, c.rays);
      c.partially_occluded = end_hidden(c.rays.front(), -1) || end_hidden(c.rays.back(), +1);
      if (is_circle_class(c.cls))
        fit_circle(scan, p, c);
      else {
        if (yaws.empty()) yaws = box_yaws(p);
        fit_box(scan, p, yaws, box_points, c);
      }
      clusters.push_back(std::move(c));
    }
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const ScanCluster& a, const ScanCluster& b) { return a.rays.front() < b.rays.front(); });
  return clusters;
}

}  // namespace ranav
