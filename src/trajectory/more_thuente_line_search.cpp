#include "trajectory/more_thuente_line_search.hpp"

#include <algorithm>
#include <cmath>

namespace ranav {

namespace {

// A step with phi and phi' there.
struct Point {
  double step;
  double value;
  double slope;
};

double largest_magnitude(double a, double b, double c) {
  return std::max({std::abs(a), std::abs(b), std::abs(c)});
}

// Minimiser of the cubic that interpolates value and slope at u and v. The
// square root's argument is non-negative in the cases that use it (the
// paper's Section 4); the guard only keeps rounding from making it NaN.
double cubic_step(const Point& u, const Point& v) {
  const double d = v.step - u.step;
  const double theta = 3.0 * (u.value - v.value) / d + u.slope + v.slope;
  const double s = largest_magnitude(theta, u.slope, v.slope);
  const double a = theta / s;
  double gamma = s * std::sqrt(std::max(0.0, a * a - (u.slope / s) * (v.slope / s)));
  if (v.step < u.step) gamma = -gamma;
  const double p = gamma - u.slope + theta;
  const double q = gamma - u.slope + gamma + v.slope;
  return u.step + (p / q) * d;
}

// The cubic step of the third case (lower value, slopes of one sign, the
// slope shrinking): the cubic's minimiser when the cubic tends to infinity in
// the step's direction or its minimum lies beyond t, otherwise a bound of
// [lo, hi]: the one on the side of the step, or, with `by_theta`, the one
// liblbfgs chose before its fix (MoreThuenteSettings::liblbfgs_case3_bound).
double bounded_cubic_step(const Point& x, const Point& t, double lo, double hi, bool by_theta) {
  const double d = t.step - x.step;
  const double theta = 3.0 * (x.value - t.value) / d + x.slope + t.slope;
  const double s = largest_magnitude(theta, x.slope, t.slope);
  const double a = theta / s;
  const double discriminant = a * a - (x.slope / s) * (t.slope / s);
  double gamma = discriminant > 0.0 ? s * std::sqrt(discriminant) : 0.0;
  if (x.step < t.step) gamma = -gamma;
  const double p = gamma - t.slope + theta;
  const double q = gamma - t.slope + gamma + x.slope;
  const double r = p / q;
  if (r < 0.0 && gamma != 0.0) return t.step - r * d;
  const bool upper = by_theta ? a < 0.0 : x.step < t.step;
  return upper ? hi : lo;
}

// Minimiser of the quadratic through u's value and slope and v's value.
double quadratic_step(const Point& u, const Point& v) {
  const double d = v.step - u.step;
  return u.step + u.slope / ((u.value - v.value) / d + u.slope) / 2.0 * d;
}

// Minimiser of the quadratic through the slopes at u and v (the secant step).
double secant_step(const Point& u, const Point& v) {
  return v.step + v.slope / (v.slope - u.slope) * (u.step - v.step);
}

// The interval of uncertainty: `best` is the step with the lowest value so
// far, `other` the interval's other end.
struct Interval {
  Point best;
  Point other;
  bool bracketed = false;
};

// The trial step after t, by the paper's four cases, and the interval
// updated with t. Returns false, changing nothing, when the inputs are
// inconsistent (t outside a bracketing interval, no descent from `best`
// towards t, or lo > hi): liblbfgs then ends the search with a rounding
// error at its next evaluation.
bool update_interval(Interval& in, const Point& t, double lo, double hi, bool by_theta, double& next) {
  Point& x = in.best;
  Point& y = in.other;
  if (in.bracketed) {
    if (t.step <= std::min(x.step, y.step) || std::max(x.step, y.step) <= t.step) return false;
    if (0.0 <= x.slope * (t.step - x.step)) return false;
    if (hi < lo) return false;
  }
  const bool opposite_slopes = t.slope * (x.slope / std::abs(x.slope)) < 0.0;
  bool bounded = false;
  double step;
  if (x.value < t.value) {
    // A higher value: the minimum is bracketed.
    in.bracketed = true;
    bounded = true;
    const double c = cubic_step(x, t), q = quadratic_step(x, t);
    step = std::abs(c - x.step) < std::abs(q - x.step) ? c : c + 0.5 * (q - c);
  } else if (opposite_slopes) {
    // A lower value and slopes of opposite sign: bracketed too.
    in.bracketed = true;
    const double c = cubic_step(x, t), q = secant_step(x, t);
    step = std::abs(c - t.step) > std::abs(q - t.step) ? c : q;
  } else if (std::abs(t.slope) < std::abs(x.slope)) {
    // A lower value, one slope sign, the slope shrinking: inside a bracket the
    // step nearer t, outside it the farther one.
    bounded = true;
    const double c = bounded_cubic_step(x, t, lo, hi, by_theta), q = secant_step(x, t);
    const double dc = std::abs(t.step - c), dq = std::abs(t.step - q);
    step = (in.bracketed ? dc < dq : dc > dq) ? c : q;
  } else {
    // A lower value, one slope sign, the slope not shrinking.
    step = in.bracketed ? cubic_step(t, y) : (x.step < t.step ? hi : lo);
  }
  // The interval's ends move by the values and slopes alone.
  if (x.value < t.value) {
    y = t;
  } else {
    if (opposite_slopes) y = x;
    x = t;
  }
  if (hi < step) step = hi;
  if (step < lo) step = lo;
  // Keep a bracketed step of cases 1 and 3 off the far end of the interval.
  if (in.bracketed && bounded) {
    const double limit = x.step + 0.66 * (y.step - x.step);
    if (x.step < y.step ? limit < step : step < limit) step = limit;
  }
  next = step;
  return true;
}

// psi = phi - (phi(0) + a ftol phi'(0)) at a point of phi, and back.
Point to_psi(const Point& p, double decrease) {
  return {p.step, p.value - p.step * decrease, p.slope - decrease};
}
Point to_phi(const Point& p, double decrease) {
  return {p.step, p.value + p.step * decrease, p.slope + decrease};
}

}  // namespace

const char* to_string(MoreThuenteEnd e) {
  switch (e) {
    case MoreThuenteEnd::Satisfied: return "satisfied";
    case MoreThuenteEnd::NotDescent: return "not a descent direction";
    case MoreThuenteEnd::InvalidStep: return "the first step is not positive";
    case MoreThuenteEnd::RoundingError: return "rounding errors prevent progress";
    case MoreThuenteEnd::MaximumStep: return "the step reached max_step";
    case MoreThuenteEnd::MinimumStep: return "the step reached min_step";
    case MoreThuenteEnd::WidthTooSmall: return "the interval of uncertainty is narrower than xtol";
    case MoreThuenteEnd::MaximumTrials: return "the line search reached its maximum number of trials";
  }
  return "unknown";
}

MoreThuenteResult more_thuente_search(const LineFunction& phi, LineSample at_zero, double first_step,
                                      const MoreThuenteSettings& s) {
  MoreThuenteResult r;
  if (!(first_step > 0.0)) {
    r.end = MoreThuenteEnd::InvalidStep;
    return r;
  }
  if (0.0 < at_zero.slope) {
    r.end = MoreThuenteEnd::NotDescent;
    return r;
  }
  const double decrease = s.ftol * at_zero.slope;
  const Point origin{0.0, at_zero.value, at_zero.slope};
  Interval in{origin, origin, false};
  double width = s.max_step - s.min_step, previous_width = 2.0 * width;
  bool first_stage = true, inconsistent = false;
  double step = first_step;
  for (;;) {
    const double lo = in.bracketed ? std::min(in.best.step, in.other.step) : in.best.step;
    const double hi = in.bracketed ? std::max(in.best.step, in.other.step)
                                   : step + 4.0 * (step - in.best.step);
    if (step < s.min_step) step = s.min_step;
    if (s.max_step < step) step = s.max_step;
    // A search about to fail makes its last evaluation at the best step.
    if (in.bracketed && (step <= lo || hi <= step || s.max_trials <= r.trials + 1 || inconsistent ||
                         hi - lo <= s.xtol * hi))
      step = in.best.step;
    const LineSample at = phi(step);
    ++r.trials;
    r.step = step;
    r.at = at;
    const double sufficient = at_zero.value + step * decrease;
    auto end = [&](MoreThuenteEnd e) {
      r.end = e;
      return r;
    };
    if (in.bracketed && (step <= lo || hi <= step || inconsistent)) return end(MoreThuenteEnd::RoundingError);
    if (step == s.max_step && at.value <= sufficient && at.slope <= decrease)
      return end(MoreThuenteEnd::MaximumStep);
    if (step == s.min_step && (sufficient < at.value || decrease <= at.slope))
      return end(MoreThuenteEnd::MinimumStep);
    if (in.bracketed && hi - lo <= s.xtol * hi) return end(MoreThuenteEnd::WidthTooSmall);
    if (s.max_trials <= r.trials) return end(MoreThuenteEnd::MaximumTrials);
    if (at.value <= sufficient && std::abs(at.slope) <= s.gtol * -at_zero.slope)
      return end(MoreThuenteEnd::Satisfied);
    if (first_stage && at.value <= sufficient && std::min(s.ftol, s.gtol) * at_zero.slope <= at.slope)
      first_stage = false;
    const Point t{step, at.value, at.slope};
    if (first_stage && sufficient < at.value && at.value <= in.best.value) {
      // A lower value without sufficient decrease: step on psi instead.
      Interval shifted{to_psi(in.best, decrease), to_psi(in.other, decrease), in.bracketed};
      inconsistent = !update_interval(shifted, to_psi(t, decrease), lo, hi, s.liblbfgs_case3_bound, step);
      in = {to_phi(shifted.best, decrease), to_phi(shifted.other, decrease), shifted.bracketed};
    } else {
      inconsistent = !update_interval(in, t, lo, hi, s.liblbfgs_case3_bound, step);
    }
    if (in.bracketed) {
      // Bisect when two steps did not shrink the interval to 2/3.
      if (0.66 * previous_width <= std::abs(in.other.step - in.best.step))
        step = in.best.step + 0.5 * (in.other.step - in.best.step);
      previous_width = width;
      width = std::abs(in.other.step - in.best.step);
    }
  }
}

}  // namespace ranav
