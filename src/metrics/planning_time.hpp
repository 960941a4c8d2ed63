// The planning-time comparison of issue 5 (item 9): per scenario and planner,
// the pooled thread CPU time of the calls that planned (record field
// replan_ms_samples) and its median as a multiple of a reference planner's,
// measured in one run so that the machine's load is the same for both.
#pragma once
#include <string>
#include <vector>

#include "metrics/trial_record.hpp"

namespace ranav {

/// One scenario x planner line; scenario "all" pools every scenario.
struct PlanningTimeLine {
  std::string scenario;
  std::string planner;
  int trials = 0;
  int replan_calls = 0;          // calls that ran a search or an optimisation
  double replan_ms_p50 = 0.0, replan_ms_p99 = 0.0;
  int plan_calls = 0;            // every call, the execution checks included
  double plan_ms_p99 = 0.0;
  double ratio_p50 = 0.0;        // replan_ms_p50 / the reference's on the same scenario; 0 without one
};

/// Lines in (scenario, planner) order, then the pooled "all" lines.
std::vector<PlanningTimeLine> planning_time_lines(const std::vector<TrialRecord>& records,
                                                  const std::string& reference);

/// Markdown: the lines, then whether every planned-call p99 is below
/// `max_p99_ms` and every ratio at most `max_ratio`.
std::string planning_time_markdown(const std::vector<PlanningTimeLine>& lines,
                                   const std::string& reference, double max_ratio,
                                   double max_p99_ms);

}  // namespace ranav
