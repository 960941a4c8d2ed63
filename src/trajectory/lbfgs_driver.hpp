// A guarded L-BFGS run on LBFGS++ 0.1.0 (shared/notes/libraries.md): a strong
// Wolfe line search (Nocedal-Wright or Moré-Thuente), the library's
// exceptions caught, the best point seen kept, and an early stop requested
// from inside the objective.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>

namespace ranav {

/// The strong Wolfe line search of a run.
enum class LbfgsLineSearch {
  NocedalWright,        // LBFGS++'s bracketing and zoom
  MoreThuenteReleased,  // Moré-Thuente as released EGO's liblbfgs runs it
  MoreThuentePaper      // Moré-Thuente with the paper's third-case bound
};

/// Settings of one L-BFGS run (copied into the solver's parameter block,
/// which lives as long as the run).
struct LbfgsSettings {
  int memory = 16;
  int max_iterations = 200;
  double epsilon = 0.01;      // stop when |g| <= epsilon ...
  double epsilon_rel = 0.0;   // ... or |g| <= epsilon_rel |x| (liblbfgs: = epsilon)
  int max_linesearch = 20;
  double ftol = 1e-4;   // sufficient-decrease constant
  double wolfe = 0.9;   // curvature constant
  LbfgsLineSearch line_search = LbfgsLineSearch::NocedalWright;
  // When the objective's stop request ends the run. false: at the evaluation
  // that asks. true: at the next evaluation, before it is made, as released
  // EGO's progress callback, asked before every line-search trial, ends it; a
  // run that ends in between (converged, iteration cap) ends as it would.
  bool stop_at_next_evaluation = false;
};

/// How a run ended.
enum class LbfgsStatus {
  Converged,         // gradient test met
  MaxIterations,     // iteration cap reached
  LineSearchFailed,  // the library threw std::runtime_error
  NotDescent,        // the library threw std::logic_error
  EarlyStop,         // the objective asked to stop (see LbfgsObjective)
  NonFinite,         // the objective returned NaN or infinity
  InvalidSettings    // the library rejected the settings
};

/// Name of a status, for logs and reports.
const char* to_string(LbfgsStatus s);

/// The objective: returns f(x), overwrites grad, and sets `stop` to true to
/// end the run at this x (e.g. EGO's rebound restart; see
/// LbfgsSettings::stop_at_next_evaluation for when).
using LbfgsObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& grad, bool& stop)>;

/// Result of one run.
struct LbfgsOutcome {
  LbfgsStatus status = LbfgsStatus::Converged;
  int iterations = 0;
  int evaluations = 0;
  double f_best = 0.0;          // objective at the returned x
  Eigen::VectorXd stop_x;       // the x at which the objective asked to stop
  std::string message;          // the library's message when it threw
};

/// Minimises `f` from `x`; on return `x` is the best point evaluated (lowest
/// finite f), whatever ended the run. Never throws the library's exceptions.
LbfgsOutcome run_lbfgs(const LbfgsObjective& f, Eigen::VectorXd& x, const LbfgsSettings& s);

}  // namespace ranav
