// Moré and Thuente's line search ("Line search algorithms with guaranteed
// sufficient decrease", ACM TOMS 20(3):286-307, 1994) in the form the
// released EGO-Planner runs it: the liblbfgs variant in EGO's lbfgs.hpp,
// with that variant's one defect as a setting.
// LBFGS++ 0.1.0 ships a Moré-Thuente search for L-BFGS-B only, and it has a
// defect (docs/deviations.md), so this one is written here.
//
// The search looks for a step a > 0 along a descent direction with
//   phi(a) <= phi(0) + ftol a phi'(0)      (sufficient decrease)
//   |phi'(a)| <= gtol |phi'(0)|            (strong curvature)
// keeping an interval of uncertainty whose ends are updated by safeguarded
// cubic and quadratic steps, on the auxiliary function
// psi(a) = phi(a) - phi(0) - ftol a phi'(0) until a step with psi <= 0 and
// phi' >= min(ftol, gtol) phi'(0) is found (the paper's first stage).
#pragma once
#include <functional>

namespace ranav {

/// Settings; the defaults are liblbfgs' (EGO leaves them unchanged).
struct MoreThuenteSettings {
  double ftol = 1e-4;       // sufficient-decrease constant (mu)
  double gtol = 0.9;        // curvature constant (eta), strong form
  double xtol = 1e-16;      // relative interval width at which the search gives up
  double min_step = 1e-20;
  double max_step = 1e20;
  int max_trials = 40;      // evaluations per search
  // Where the third case's cubic step goes when the cubic has no usable
  // minimum. true: by the sign of theta, as in liblbfgs before its 2020 fix
  // (chokkan/liblbfgs issue 28), which the released EGO's lbfgs.hpp carries;
  // false: the bound on the side of the step, as in the paper and MINPACK.
  bool liblbfgs_case3_bound = true;
};

/// How a search ended. Only Satisfied returns a step that meets both tests;
/// every other end is liblbfgs' error of the same name.
enum class MoreThuenteEnd {
  Satisfied,
  NotDescent,      // phi'(0) > 0
  InvalidStep,     // the first step is not positive
  RoundingError,   // the step left the interval, or the update found it inconsistent
  MaximumStep,     // the step reached max_step with the decrease still steep
  MinimumStep,     // the step reached min_step without sufficient decrease
  WidthTooSmall,   // the interval is narrower than xtol times its upper end
  MaximumTrials    // max_trials evaluations without a step meeting the tests
};

/// Name of an end, for messages.
const char* to_string(MoreThuenteEnd e);

/// phi and phi' at a step.
struct LineSample {
  double value = 0.0;
  double slope = 0.0;
};

/// One evaluation of phi at a step (the caller moves x there).
using LineFunction = std::function<LineSample(double step)>;

struct MoreThuenteResult {
  MoreThuenteEnd end = MoreThuenteEnd::Satisfied;
  double step = 0.0;   // the last step evaluated
  LineSample at;       // phi there
  int trials = 0;      // evaluations made
};

/// Searches from `first_step` given phi(0) and phi'(0) in `at_zero`. The last
/// evaluation is always at the returned step, so a caller that keeps the
/// point of its last evaluation holds the point of the result.
MoreThuenteResult more_thuente_search(const LineFunction& phi, LineSample at_zero, double first_step,
                                      const MoreThuenteSettings& s);

}  // namespace ranav
