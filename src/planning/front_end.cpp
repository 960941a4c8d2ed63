#include "planning/front_end.hpp"

#include <algorithm>
#include <cmath>

#include "planning/global_reference.hpp"
#include "planning/rebound_optimizer.hpp"
#include "trajectory/bspline_fit.hpp"

namespace ranav {

void FrontEndParams::describe(ParamTable& t) {
  t.add("ctrl_pt_dist", ctrl_pt_dist, "spacing of the initial path's samples [m] (EGO: 0.4)", 0.01,
        10);
  t.add("ts_factor", ts_factor, "knot interval = ctrl_pt_dist / v_max x this (EGO: 1.2)", 0.1, 10);
  t.add("min_segments", min_segments, "fewest segments of an initial path", 4, 1000);
  t.add("replan_sample_dt", replan_sample_dt,
        "time step when sampling the previous trajectory for a replan [s]", 1e-3, 1);
  t.add("pin_start", pin_start,
        "set Q0..Q2 so that a spline starts exactly in the start state (EGO: false, the "
        "least-squares fit only)");
  t.add("short_plan_duration", short_plan_duration,
        "duration of a fresh plan shorter than v_max^2/a_max: trapezoid 2 sqrt(d/a) or EGO's "
        "sqrt(d/a) (EGO: released)", {"trapezoid", "released"});
  t.add("replan_path", replan_path,
        "a replan's path after the remainder: straight to the target, or EGO's quintic (EGO: "
        "quintic)", {"straight", "quintic"});
  t.add("random_retry_path", random_retry_path,
        "the random retry's path: two quintics meeting at the point, or EGO's minimum-snap "
        "polynomial through it (EGO: min_snap)", {"two_quintics", "min_snap"});
  t.add("fresh_sampling", fresh_sampling,
        "samples of a fresh plan's polynomial: an even split of its duration, or EGO's every ts "
        "short of its end, ts shrunk by 1.5 until samples are 1.5 ctrl_pt_dist apart or closer "
        "(EGO: released)", {"intervals", "released"});
}

double polyline_length(const std::vector<Vec2>& pts) {
  double len = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
  return len;
}

std::vector<Vec2> resample_polyline(const std::vector<Vec2>& pts, int segments) {
  std::vector<Vec2> out;
  out.reserve(segments + 1);
  const double total = polyline_length(pts);
  out.push_back(pts.front());
  size_t k = 1;
  double acc = 0.0;  // arc length at pts[k - 1]
  for (int s = 1; s < segments; ++s) {
    const double target = total * s / segments;
    while (k + 1 < pts.size() && acc + (pts[k] - pts[k - 1]).norm() < target) {
      acc += (pts[k] - pts[k - 1]).norm();
      ++k;
    }
    const double seg = (pts[k] - pts[k - 1]).norm();
    const double u = seg > 0.0 ? std::clamp((target - acc) / seg, 0.0, 1.0) : 0.0;
    out.push_back(pts[k - 1] + u * (pts[k] - pts[k - 1]));
  }
  out.push_back(pts.back());
  return out;
}

double trapezoid_duration(double dist, double v_max, double a_max) {
  if (dist <= v_max * v_max / a_max) return 2.0 * std::sqrt(dist / a_max);
  return dist / v_max + v_max / a_max;
}

double fresh_plan_duration(double dist, double v_max, double a_max, const FrontEndParams& params) {
  if (params.short_plan_duration == "released" && dist <= v_max * v_max / a_max)
    return std::sqrt(dist / a_max);
  return trapezoid_duration(dist, v_max, a_max);
}

namespace {

/// Quintic with position, velocity and acceleration given at both ends.
struct Quintic {
  Eigen::Matrix<double, 2, 6> c;  // p(s) = sum c_k s^k, s in [0, T]
  Quintic(const Vec2& p0, const Vec2& v0, const Vec2& a0, const Vec2& p1, const Vec2& v1,
          const Vec2& a1, double T) {
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    c.col(0) = p0;
    c.col(1) = v0;
    c.col(2) = 0.5 * a0;
    const Vec2 d = p1 - p0 - v0 * T - 0.5 * a0 * T2;
    const Vec2 dv = v1 - v0 - a0 * T;
    const Vec2 da = a1 - a0;
    c.col(3) = (10.0 * d - 4.0 * dv * T + 0.5 * da * T2) / T3;
    c.col(4) = (-15.0 * d + 7.0 * dv * T - da * T2) / T4;
    c.col(5) = (6.0 * d - 3.0 * dv * T + 0.5 * da * T2) / T5;
  }
  Vec2 at(double s) const {
    Vec2 p = c.col(5);
    for (int k = 4; k >= 0; --k) p = p * s + c.col(k);
    return p;
  }
  Vec2 acceleration(double s) const {
    Vec2 a = 20.0 * c.col(5);
    for (int k = 4; k >= 2; --k) a = a * s + static_cast<double>(k * (k - 1)) * c.col(k);
    return a;
  }
};

/// A fresh plan's path: one quintic on [0, T], or two meeting at T / 2.
struct FreshPath {
  Quintic first;
  std::optional<Quintic> second;
  double T;
  Vec2 at(double s) const { return second && s > 0.5 * T ? second->at(s - 0.5 * T) : first.at(s); }
  Vec2 acceleration(double s) const {
    return second && s > 0.5 * T ? second->acceleration(s - 0.5 * T) : first.acceleration(s);
  }
};

/// Points every `spacing` of arc length along `path` (from its start), then `last`.
std::vector<Vec2> resample_every(const std::vector<Vec2>& path, double spacing, const Vec2& last) {
  std::vector<Vec2> out;
  double along = 0.0, next = 0.0;  // arc length at path[k], and of the next sample
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const double seg = (path[k + 1] - path[k]).norm();
    for (; seg > 0.0 && next < along + seg; next += spacing)
      out.push_back(path[k] + (path[k + 1] - path[k]) * ((next - along) / seg));
    along += seg;
  }
  if (out.empty() && !path.empty()) out.push_back(path.front());
  out.push_back(last);
  return out;
}

UniformBspline fit_and_pin(const std::vector<Vec2>& pts, const FrontEndRequest& req, double ts,
                           bool pin, const Vec2& end_acc = Vec2::Zero()) {
  UniformBspline s =
      fit_uniform_bspline(pts, req.start.v, req.target_vel, req.start.a, end_acc, ts, req.t0);
  if (!pin) return s;
  ControlPoints q = s.control_points();
  pin_start_state(q, ts, req.start.p, req.start.v, req.start.a);
  return UniformBspline(q, ts, req.t0);
}

/// EGO's sampling of a fresh polynomial (FrontEndParams::fresh_sampling).
UniformBspline sample_released(const FreshPath& path, const FrontEndRequest& req, double ts_nominal,
                               const FrontEndParams& params) {
  const double max_gap = 1.5 * params.ctrl_pt_dist;
  std::vector<Vec2> pts;
  double ts = 1.5 * ts_nominal, t_last = 0.0;
  bool too_far = false;
  // The floor on ts only bounds the loop for a degenerate duration.
  do {
    ts /= 1.5;
    pts.clear();
    too_far = false;
    Vec2 last = path.at(0.0);
    double t = 0.0;
    for (; t < path.T; t += ts) {
      const Vec2 p = path.at(t);
      if ((p - last).norm() > max_gap) {
        too_far = true;
        break;
      }
      last = p;
      pts.push_back(p);
    }
    t_last = t - ts;
  } while ((too_far || pts.size() < 7) && ts > 1e-6);
  return fit_and_pin(pts, req, ts, params.pin_start, path.acceleration(t_last));
}

}  // namespace

std::optional<UniformBspline> EgoFrontEnd::initial_trajectory(const FrontEndRequest& req) {
  const double ts_nominal = params_.ctrl_pt_dist / req.v_max * params_.ts_factor;
  if (!req.previous) return fresh(req, ts_nominal);
  return params_.replan_path == "quintic" ? replan_quintic(req, ts_nominal)
                                          : replan_straight(req, ts_nominal);
}

std::optional<UniformBspline> EgoFrontEnd::fresh(const FrontEndRequest& req,
                                                 double ts_nominal) const {
  if (req.via) {
    // EGO's retry through a random point (FrontEndParams::random_retry_path).
    const Vec2& via = *req.via;
    const bool min_snap = params_.random_retry_path == "min_snap";
    const double dist = min_snap ? (req.target - req.start.p).norm()
                                 : (via - req.start.p).norm() + (req.target - via).norm();
    const double T = std::max(fresh_plan_duration(dist, req.v_max, req.a_max, params_), 1e-3);
    Vec2 v_via = (req.target - req.start.p) / T, a_via = Vec2::Zero();
    if (min_snap)
      for (int k = 0; k < 2; ++k)
        min_snap_via(0.5 * T, 0.5 * T, req.start.p(k), req.start.v(k), req.start.a(k), via(k),
                     req.target(k), req.target_vel(k), 0.0, v_via(k), a_via(k));
    const Quintic first(req.start.p, req.start.v, req.start.a, via, v_via, a_via, 0.5 * T);
    const Quintic second(via, v_via, a_via, req.target, req.target_vel, Vec2::Zero(), 0.5 * T);
    if (params_.fresh_sampling == "released")
      return sample_released(FreshPath{first, second, T}, req, ts_nominal, params_);
    const int k = 2 * std::max((params_.min_segments + 1) / 2, static_cast<int>(std::ceil(0.5 * T / ts_nominal)));
    const double ts = T / k;
    std::vector<Vec2> pts;
    pts.reserve(k + 1);
    for (int i = 0; i <= k / 2; ++i) pts.push_back(first.at(0.5 * T * i / (k / 2)));
    for (int i = 1; i <= k / 2; ++i) pts.push_back(second.at(0.5 * T * i / (k / 2)));
    return fit_and_pin(pts, req, ts, params_.pin_start);
  }
  const double dist = (req.target - req.start.p).norm();
  const double T = std::max(fresh_plan_duration(dist, req.v_max, req.a_max, params_), 1e-3);
  const int k = std::max(params_.min_segments, static_cast<int>(std::ceil(T / ts_nominal)));
  const double ts = T / k;
  const Quintic poly(req.start.p, req.start.v, req.start.a, req.target, req.target_vel,
                     Vec2::Zero(), T);
  if (params_.fresh_sampling == "released")
    return sample_released(FreshPath{poly, std::nullopt, T}, req, ts_nominal, params_);
  std::vector<Vec2> pts;
  pts.reserve(k + 1);
  for (int i = 0; i <= k; ++i) pts.push_back(poly.at(T * i / k));
  return fit_and_pin(pts, req, ts, params_.pin_start);
}

std::optional<UniformBspline> EgoFrontEnd::replan_straight(const FrontEndRequest& req,
                                                           double ts_nominal) const {
  // What is left of the previous trajectory, then straight to the target.
  std::vector<Vec2> path;
  const double t_end = req.previous->end_time();
  for (double t = req.t0; t < t_end; t += params_.replan_sample_dt)
    path.push_back(req.previous->sample_position(t));
  path.push_back(req.previous->sample_position(t_end));
  path.push_back(req.target);
  const int k = std::max(params_.min_segments,
                         static_cast<int>(std::ceil(polyline_length(path) / params_.ctrl_pt_dist)));
  return fit_and_pin(resample_polyline(path, k), req, ts_nominal, params_.pin_start);
}

std::optional<UniformBspline> EgoFrontEnd::replan_quintic(const FrontEndRequest& req,
                                                          double ts) const {
  // EGO's: the remainder sampled every ts, then a quintic from its last
  // sample's state to the target over 2 |d| / v_max, sampled every ts.
  std::vector<Vec2> path;
  const double t_end = req.previous->end_time();
  double t = req.t0;
  for (; t < t_end + 1e-3; t += ts) path.push_back(req.previous->sample_position(t));
  const TrajectoryPoint last = req.previous->sample(t - ts);
  const double poly_time = (last.p - req.target).norm() / req.v_max * 2.0;
  if (poly_time > ts) {
    const Quintic poly(last.p, last.v, last.a, req.target, req.target_vel, Vec2::Zero(), poly_time);
    for (double s = ts; s < poly_time; s += ts) path.push_back(poly.at(s));
  }
  // Resampled by arc length every ctrl_pt_dist (closer while fewer than 7
  // points), the target appended.
  std::vector<Vec2> pts;
  for (double spacing = params_.ctrl_pt_dist; pts.size() < 7 && spacing > 1e-3; spacing /= 1.5)
    pts = resample_every(path, spacing, req.target);
  if (pts.size() > params_.planning_horizon / params_.ctrl_pt_dist * 3.0) {
    FrontEndRequest fresh_req = req;  // an abnormally long path: EGO plans afresh
    fresh_req.previous = nullptr;
    return fresh(fresh_req, ts);
  }
  return fit_and_pin(pts, req, ts, params_.pin_start);
}

RiskAStarFrontEnd::RiskAStarFrontEnd(FrontEndParams params, RAStarParams rastar,
                                     RiskInitialisationParams init, bool shift)
    : params_(params), init_(init), shift_(shift), search_(rastar), fallback_(params) {}

std::optional<UniformBspline> RiskAStarFrontEnd::initial_trajectory(const FrontEndRequest& req) {
  if (!req.risk) return fallback_.initial_trajectory(req);
  const RiskSnapshot& snap = *req.risk;
  const OccupancyGrid& occ = snap.occupancy;
  const Cell start = occ.world_to_cell(req.start.p);
  const Cell goal = occ.world_to_cell(req.target);
  if (!occ.in_bounds(start) || !occ.in_bounds(goal) || occ[start] != 0 || occ[goal] != 0)
    return fallback_.initial_trajectory(req);
  const RAStarResult r = search_.search(occ, snap.risk, snap.dynamic, start, goal);
  if (r.status != SearchStatus::Found || r.points.size() < 2)
    return fallback_.initial_trajectory(req);
  std::vector<Vec2> path = r.points;
  path.front() = req.start.p;
  path.back() = req.target;
  const double ts = params_.ctrl_pt_dist / req.v_max * params_.ts_factor;
  const int k = std::max(params_.min_segments,
                         static_cast<int>(std::ceil(polyline_length(path) / params_.ctrl_pt_dist)));
  UniformBspline s = fit_and_pin(resample_polyline(path, k), req, ts, params_.pin_start);
  if (!shift_) return s;
  // eq. 13 (errata 16): shift along -grad R where R >= R_thresh.
  ControlPoints q = s.control_points();
  const RiskGridMap& risk = snap.risk;
  const RiskFn fn = [&risk](const Vec2& p, Vec2* grad) {
    if (grad) *grad = risk.gradient_at(p);
    return risk.risk_at(p);
  };
  shift_along_risk_gradient(q, fn, init_);
  return UniformBspline(q, ts, req.t0);
}

}  // namespace ranav
