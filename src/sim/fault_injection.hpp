// Fault injection: a TEST FACILITY, off by default. It makes one chosen trial
// of any planner misbehave on purpose (throw, return a NaN trajectory, crash,
// allocate without bound, spin) so that tests can check that the trial loop
// and `--isolate` record that trial as `error` or `crash` and leave every
// other trial's record untouched. It is set like a planner parameter,
//   --set planner.<name>.fault_mode=segfault --set planner.<name>.fault_trial=3
// but the trial loop takes the fault_* keys out before the planner sees its
// parameters, so it works for every planner and no planner knows about it.
// The modes that kill the process (segfault, abort, alloc, spin) are meant
// for `--isolate` runs only.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/params.hpp"
#include "planning/planner.hpp"

namespace ranav {

struct FaultInjection {
  /// none | throw (plan() throws) | nan (plan() returns a NaN trajectory) |
  /// overflow (a finite reference so far away that the controller's command
  /// overflows) | segfault (SIGSEGV) | abort (SIGABRT) | alloc (allocates and
  /// touches memory without bound) | spin (burns CPU for ever).
  std::string mode = "none";
  /// The trial index that faults, at its first planning call; -1 = none.
  int trial = -1;
  void describe(ParamTable& t);
};

/// Removes the fault_* keys from `params` (the planner.<name> block) and
/// returns them as a FaultInjection; `where` names the block in errors
/// (InputError for an unknown fault_* key or a bad value).
FaultInjection take_fault_injection(nlohmann::json& params, const std::string& where);

/// `planner` itself when `fault` does not fire on `trial_index`, otherwise a
/// wrapper that delegates to it until its first planning call and faults there.
std::unique_ptr<Planner> inject_fault(std::unique_ptr<Planner> planner, const FaultInjection& fault,
                                      int trial_index);

}  // namespace ranav
