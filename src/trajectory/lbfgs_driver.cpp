#include "trajectory/lbfgs_driver.hpp"

#include <LBFGS.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "trajectory/more_thuente_line_search.hpp"

namespace ranav {

namespace {

// Thrown from inside the functor to leave LBFGS++'s minimize(); private so
// that no other exception is mistaken for it.
struct StopRequested {};
struct NonFiniteValue {};

class GuardedFunctor {
 public:
  GuardedFunctor(const LbfgsObjective& f, LbfgsOutcome& out, Eigen::VectorXd& best_x, bool defer_stop)
      : f_(f), out_(out), best_x_(best_x), defer_stop_(defer_stop) {}

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    if (stop_pending_) throw StopRequested{};
    bool stop = false;
    const double fx = f_(x, grad, stop);
    ++out_.evaluations;
    if (!std::isfinite(fx) || !grad.allFinite()) throw NonFiniteValue{};
    if (!have_best_ || fx < out_.f_best) {
      out_.f_best = fx;
      best_x_ = x;
      have_best_ = true;
    }
    if (stop) {
      out_.stop_x = x;
      if (!defer_stop_) throw StopRequested{};
      stop_pending_ = true;
    }
    return fx;
  }

 private:
  const LbfgsObjective& f_;
  LbfgsOutcome& out_;
  Eigen::VectorXd& best_x_;
  const bool defer_stop_;
  bool have_best_ = false;
  bool stop_pending_ = false;
};

// more_thuente_search behind LBFGS++'s line-search interface: it moves x,
// fx and grad to the accepted step and throws, as LBFGS++'s own searches do,
// when there is none. LiblbfgsBound: MoreThuenteSettings::liblbfgs_case3_bound.
template <typename Scalar, bool LiblbfgsBound>
class MoreThuenteForLbfgspp {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  template <typename Foo>
  static void LineSearch(Foo& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Vector& drt,
                         const Vector& xp, const LBFGSpp::LBFGSParam<Scalar>& param) {
    MoreThuenteSettings s;
    s.ftol = param.ftol;
    s.gtol = param.wolfe;
    s.min_step = param.min_step;
    s.max_step = param.max_step;
    s.max_trials = param.max_linesearch;
    s.liblbfgs_case3_bound = LiblbfgsBound;
    const LineFunction phi = [&](double a) {
      x.noalias() = xp + a * drt;
      fx = f(x, grad);
      return LineSample{fx, grad.dot(drt)};
    };
    const MoreThuenteResult r = more_thuente_search(phi, {fx, grad.dot(drt)}, step, s);
    step = r.step;
    const std::string what = std::string("More-Thuente line search: ") + to_string(r.end);
    if (r.end == MoreThuenteEnd::InvalidStep) throw std::invalid_argument(what);
    if (r.end == MoreThuenteEnd::NotDescent) throw std::logic_error(what);
    if (r.end != MoreThuenteEnd::Satisfied) throw std::runtime_error(what);
  }
};

template <typename Scalar>
using MoreThuenteReleased = MoreThuenteForLbfgspp<Scalar, true>;
template <typename Scalar>
using MoreThuentePaper = MoreThuenteForLbfgspp<Scalar, false>;

template <template <class> class Search>
int minimize_with(const LBFGSpp::LBFGSParam<double>& param, GuardedFunctor& f, Eigen::VectorXd& x) {
  LBFGSpp::LBFGSSolver<double, Search> solver(param);
  double fx = 0.0;
  return solver.minimize(f, x, fx);
}

}  // namespace

const char* to_string(LbfgsStatus s) {
  switch (s) {
    case LbfgsStatus::Converged: return "converged";
    case LbfgsStatus::MaxIterations: return "max_iterations";
    case LbfgsStatus::LineSearchFailed: return "line_search_failed";
    case LbfgsStatus::NotDescent: return "not_descent";
    case LbfgsStatus::EarlyStop: return "early_stop";
    case LbfgsStatus::NonFinite: return "non_finite";
    case LbfgsStatus::InvalidSettings: return "invalid_settings";
  }
  return "unknown";
}

LbfgsOutcome run_lbfgs(const LbfgsObjective& f, Eigen::VectorXd& x, const LbfgsSettings& s) {
  LbfgsOutcome out;
  // The solver keeps a reference to its parameters: they live in this frame,
  // which outlives the solver.
  LBFGSpp::LBFGSParam<double> param;
  param.m = s.memory;
  param.max_iterations = s.max_iterations;
  param.epsilon = s.epsilon;
  param.epsilon_rel = s.epsilon_rel;
  param.max_linesearch = s.max_linesearch;
  param.ftol = s.ftol;
  param.wolfe = s.wolfe;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;

  Eigen::VectorXd best_x = x;
  GuardedFunctor functor(f, out, best_x, s.stop_at_next_evaluation);
  try {
    Eigen::VectorXd work = x;
    switch (s.line_search) {
      case LbfgsLineSearch::NocedalWright:
        out.iterations = minimize_with<LBFGSpp::LineSearchNocedalWright>(param, functor, work);
        break;
      case LbfgsLineSearch::MoreThuenteReleased:
        out.iterations = minimize_with<MoreThuenteReleased>(param, functor, work);
        break;
      case LbfgsLineSearch::MoreThuentePaper:
        out.iterations = minimize_with<MoreThuentePaper>(param, functor, work);
        break;
    }
    out.status = (s.max_iterations > 0 && out.iterations >= s.max_iterations)
                     ? LbfgsStatus::MaxIterations
                     : LbfgsStatus::Converged;
  } catch (const StopRequested&) {
    out.status = LbfgsStatus::EarlyStop;
  } catch (const NonFiniteValue&) {
    out.status = LbfgsStatus::NonFinite;
  } catch (const std::invalid_argument& e) {
    out.status = LbfgsStatus::InvalidSettings;
    out.message = e.what();
  } catch (const std::logic_error& e) {
    out.status = LbfgsStatus::NotDescent;
    out.message = e.what();
  } catch (const std::runtime_error& e) {
    out.status = LbfgsStatus::LineSearchFailed;
    out.message = e.what();
  }
  if (out.evaluations > 0) x = best_x;
  return out;
}

}  // namespace ranav
