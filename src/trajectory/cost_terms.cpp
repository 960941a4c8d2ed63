#include "trajectory/cost_terms.hpp"

#include <cmath>
#include <stdexcept>

namespace ranav {

namespace {

int cols(const ControlPoints& q) { return static_cast<int>(q.cols()); }

// The C2 hinge of eq. 17 and 19: g(x) = max(0, x)^3, and g'(x).
double hinge3(double x) { return x > 0.0 ? x * x * x : 0.0; }
double hinge3_d(double x) { return x > 0.0 ? 3.0 * x * x : 0.0; }

double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

SmoothnessForm parse_smoothness_form(const std::string& s) {
  if (s == "ego") return SmoothnessForm::Ego;
  if (s == "paper") return SmoothnessForm::Paper;
  throw std::invalid_argument("smoothness form must be 'ego' or 'paper', got '" + s + "'");
}

FeasibilityForm parse_feasibility_form(const std::string& s) {
  if (s == "ego") return FeasibilityForm::Ego;
  if (s == "paper") return FeasibilityForm::Paper;
  throw std::invalid_argument("feasibility form must be 'ego' or 'paper', got '" + s + "'");
}

double smoothness_cost(const ControlPoints& q, double ts, SmoothnessForm form,
                       ControlPoints& grad) {
  const int n = cols(q);
  double cost = 0.0;
  if (form == SmoothnessForm::Ego) {
    // EGO-Planner: third differences of the control points, no ts scaling.
    for (int i = 0; i + 3 < n; ++i) {
      const Vec2 j = q.col(i + 3) - 3.0 * q.col(i + 2) + 3.0 * q.col(i + 1) - q.col(i);
      cost += j.squaredNorm();
      grad.col(i + 3) += 2.0 * j;
      grad.col(i + 2) -= 6.0 * j;
      grad.col(i + 1) += 6.0 * j;
      grad.col(i) -= 2.0 * j;
    }
    return cost;
  }
  // eq. 15 with the eq. 12 control points: A_i = second difference / ts^2,
  // J_i = third difference / ts^3.
  const double ia = 1.0 / (ts * ts), ij = ia / ts;
  for (int i = 0; i + 2 < n; ++i) {
    const Vec2 a = (q.col(i + 2) - 2.0 * q.col(i + 1) + q.col(i)) * ia;
    cost += a.squaredNorm();
    const Vec2 g = 2.0 * ia * a;
    grad.col(i + 2) += g;
    grad.col(i + 1) -= 2.0 * g;
    grad.col(i) += g;
  }
  for (int i = 0; i + 3 < n; ++i) {
    const Vec2 j = (q.col(i + 3) - 3.0 * q.col(i + 2) + 3.0 * q.col(i + 1) - q.col(i)) * ij;
    cost += j.squaredNorm();
    const Vec2 g = 2.0 * ij * j;
    grad.col(i + 3) += g;
    grad.col(i + 2) -= 3.0 * g;
    grad.col(i + 1) += 3.0 * g;
    grad.col(i) -= g;
  }
  return cost;
}

double collision_cost(const ControlPoints& q, const AnchorPairs& anchors, double dist0,
                      ControlPoints& grad) {
  const int n = cols(q);
  if (anchors.empty()) return 0.0;
  if (static_cast<int>(anchors.size()) != n)
    throw std::invalid_argument("collision_cost: one anchor list per control point expected");
  double cost = 0.0;
  for (int i = 0; i < n; ++i) {
    for (const AnchorPair& pair : anchors[i]) {
      // eq. 16 corrected (errata 13)
      const double d = (q.col(i) - pair.p).dot(pair.v);
      const double e = dist0 - d;
      if (e <= 0.0) continue;
      double de;  // d cost / d e
      if (e <= dist0) {
        cost += e * e * e;
        de = 3.0 * e * e;
      } else {
        cost += 3.0 * dist0 * e * e - 3.0 * dist0 * dist0 * e + dist0 * dist0 * dist0;
        de = 6.0 * dist0 * e - 3.0 * dist0 * dist0;
      }
      grad.col(i) -= de * pair.v;  // d e / d Q = -v
    }
  }
  return cost;
}

double feasibility_cost(const ControlPoints& q, double ts, double v_max, double a_max,
                        FeasibilityForm form, ControlPoints& grad) {
  const int n = cols(q);
  const double iv = 1.0 / ts, ia = iv * iv;
  double cost = 0.0;
  if (form == FeasibilityForm::Ego) {
    // EGO-Planner, per axis: the velocity excess is divided by ts^2 so that
    // it weighs like the acceleration excess.
    for (int i = 0; i + 1 < n; ++i) {
      const Vec2 v = (q.col(i + 1) - q.col(i)) * iv;
      for (int ax = 0; ax < 2; ++ax) {
        const double e = std::abs(v(ax)) - v_max;
        if (e <= 0.0) continue;
        cost += e * e * ia;
        const double dv = 2.0 * e * sign(v(ax)) * ia;  // d cost / d V_ax
        grad(ax, i + 1) += dv * iv;
        grad(ax, i) -= dv * iv;
      }
    }
    for (int i = 0; i + 2 < n; ++i) {
      const Vec2 a = (q.col(i + 2) - 2.0 * q.col(i + 1) + q.col(i)) * ia;
      for (int ax = 0; ax < 2; ++ax) {
        const double e = std::abs(a(ax)) - a_max;
        if (e <= 0.0) continue;
        cost += e * e;
        const double da = 2.0 * e * sign(a(ax)) * ia;  // d cost / d A_ax * d A / d Q
        grad(ax, i + 2) += da;
        grad(ax, i + 1) -= 2.0 * da;
        grad(ax, i) += da;
      }
    }
    return cost;
  }
  // eq. 17-18: g(|V|^2 - v_m^2) + g(|A|^2 - a_m^2)
  for (int i = 0; i + 1 < n; ++i) {
    const Vec2 v = (q.col(i + 1) - q.col(i)) * iv;
    const double x = v.squaredNorm() - v_max * v_max;
    if (x <= 0.0) continue;
    cost += hinge3(x);
    const Vec2 g = hinge3_d(x) * 2.0 * v * iv;
    grad.col(i + 1) += g;
    grad.col(i) -= g;
  }
  for (int i = 0; i + 2 < n; ++i) {
    const Vec2 a = (q.col(i + 2) - 2.0 * q.col(i + 1) + q.col(i)) * ia;
    const double x = a.squaredNorm() - a_max * a_max;
    if (x <= 0.0) continue;
    cost += hinge3(x);
    const Vec2 g = hinge3_d(x) * 2.0 * a * ia;
    grad.col(i + 2) += g;
    grad.col(i + 1) -= 2.0 * g;
    grad.col(i) += g;
  }
  return cost;
}

double fitness_cost(const ControlPoints& q, const FitReference& ref, double along_scale2,
                    double cross_scale2, ControlPoints& grad) {
  const int n = cols(q);
  if (static_cast<int>(ref.points.size()) != n - 2)
    throw std::invalid_argument("fitness_cost: reference needs N - 2 knot points");
  double cost = 0.0;
  for (int k = 1; k + 4 <= n; ++k) {
    const Vec2 x = (q.col(k) + 4.0 * q.col(k + 1) + q.col(k + 2)) / 6.0 - ref.points[k];
    Vec2 gx;
    const Vec2 chord = ref.points[k + 1] - ref.points[k - 1];
    const double len = chord.norm();
    if (len > 0.0) {
      const Vec2 t = chord / len;
      const double along = x.dot(t);
      const double across = cross2(x, t);
      cost += along * along / along_scale2 + across * across / cross_scale2;
      gx = 2.0 * along / along_scale2 * t + 2.0 * across / cross_scale2 * Vec2(t.y(), -t.x());
    } else {
      // A standing reference has no track direction: weigh the error as
      // cross-track in every direction.
      cost += x.squaredNorm() / cross_scale2;
      gx = 2.0 * x / cross_scale2;
    }
    grad.col(k) += gx / 6.0;
    grad.col(k + 1) += gx * (4.0 / 6.0);
    grad.col(k + 2) += gx / 6.0;
  }
  return cost;
}

double risk_cost(const ControlPoints& q, const PredictedObjects& objects, double start_time,
                 double ts, double clearance, ControlPoints& grad) {
  const int n = cols(q);
  if (!objects.active.empty() && static_cast<int>(objects.active.size()) != n)
    throw std::invalid_argument("risk_cost: active set needs one entry per control point");
  double cost = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!objects.active.empty() && !objects.active[i]) continue;
    const double ti = control_point_time(i, start_time, ts);
    for (const PredictedObject& o : objects.objects) {
      // eq. 20 corrected (errata 15): the predicted position at t_i
      const Vec2 pj = o.position + o.velocity * (ti - o.observed_at);
      const Vec2 r = q.col(i) - pj;
      const double dist = r.norm();
      // eq. 19 corrected (errata 14): g(C - |Q_i - P_j|), measured from the
      // object's surface
      const double e = clearance - (dist - o.radius);
      if (e <= 0.0) continue;
      cost += hinge3(e);
      // At the centre the cost has a conical peak; zero lies in its
      // generalised gradient there.
      if (dist > 0.0) grad.col(i) -= hinge3_d(e) * r / dist;
    }
  }
  return cost;
}

}  // namespace ranav
