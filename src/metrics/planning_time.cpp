#include "metrics/planning_time.hpp"

#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

#include "metrics/summary.hpp"

namespace ranav {

namespace {

std::string fmt(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void add_lines(const std::vector<SummaryRow>& rows, const std::string& reference,
               std::vector<PlanningTimeLine>& out) {
  std::map<std::string, double> reference_p50;  // by scenario
  for (const SummaryRow& r : rows)
    if (r.planner == reference) reference_p50[r.scenario] = r.replan_ms_p50;
  for (const SummaryRow& r : rows) {
    PlanningTimeLine l;
    l.scenario = r.scenario;
    l.planner = r.planner;
    l.trials = r.trials;
    l.replan_calls = r.replan_calls;
    l.replan_ms_p50 = r.replan_ms_p50;
    l.replan_ms_p99 = r.replan_ms_p99;
    l.plan_calls = r.plan_calls;
    l.plan_ms_p99 = r.plan_ms_p99;
    const auto it = reference_p50.find(r.scenario);
    if (it != reference_p50.end() && it->second > 0.0) l.ratio_p50 = r.replan_ms_p50 / it->second;
    out.push_back(std::move(l));
  }
}

}  // namespace

std::vector<PlanningTimeLine> planning_time_lines(const std::vector<TrialRecord>& records,
                                                  const std::string& reference) {
  std::vector<PlanningTimeLine> out;
  add_lines(summarize(records), reference, out);
  std::vector<TrialRecord> pooled = records;
  for (TrialRecord& r : pooled) {
    r.scenario = "all";
    r.extra.erase("params");
  }
  add_lines(summarize(pooled), reference, out);
  return out;
}

std::string planning_time_markdown(const std::vector<PlanningTimeLine>& lines,
                                   const std::string& reference, double max_ratio,
                                   double max_p99_ms) {
  std::ostringstream os;
  os << "Planning time: thread CPU time of the calls that ran a search or an optimisation "
        "(replan), pooled over trials; all-call p99 includes the execution checks.\n\n";
  os << "| scenario | planner | trials | replans | replan p50 (ms) | replan p99 (ms) | calls | "
        "all-call p99 (ms) | p50 / "
     << reference << " |\n";
  os << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  bool p99_ok = true, ratio_ok = true, have_ratio = false;
  for (const PlanningTimeLine& l : lines) {
    os << "| " << l.scenario << " | " << l.planner << " | " << l.trials << " | " << l.replan_calls
       << " | " << fmt(l.replan_ms_p50, 3) << " | " << fmt(l.replan_ms_p99, 3) << " | "
       << l.plan_calls << " | " << fmt(l.plan_ms_p99, 3) << " | "
       << (l.ratio_p50 > 0.0 ? fmt(l.ratio_p50, 2) : std::string("–")) << " |\n";
    if (l.replan_ms_p99 >= max_p99_ms || l.plan_ms_p99 >= max_p99_ms) p99_ok = false;
    if (l.planner != reference && l.ratio_p50 > 0.0) {
      have_ratio = true;
      if (l.ratio_p50 > max_ratio) ratio_ok = false;
    }
  }
  os << "\n- every p99 (replan and all-call) below " << fmt(max_p99_ms, 2)
     << " ms: " << (p99_ok ? "yes" : "no") << "\n";
  if (have_ratio)
    os << "- every replan p50 at most " << fmt(max_ratio, 2) << " x " << reference << "'s: "
       << (ratio_ok ? "yes" : "no") << "\n";
  return os.str();
}

}  // namespace ranav
