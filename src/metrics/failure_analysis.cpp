#include "metrics/failure_analysis.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

namespace ranav {

namespace {

nlohmann::json params_of(const TrialRecord& r) {
  auto it = r.extra.find("params");
  return it != r.extra.end() ? *it : nlohmann::json::object();
}

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (int i : ids) s += (s.empty() ? "" : ", ") + std::to_string(i);
  return s.empty() ? "-" : s;
}

std::string params_suffix(const nlohmann::json& params) {
  if (params.empty()) return "";
  std::string s;
  for (auto it = params.begin(); it != params.end(); ++it)
    s += (s.empty() ? "" : ", ") + it.key() + "=" + it.value().dump();
  return " (" + s + ")";
}

}  // namespace

std::vector<FailureAnalysisRow> analyse_failures(const std::vector<TrialRecord>& records) {
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, std::vector<const TrialRecord*>> by_row;
  for (const TrialRecord& r : records) by_row[{r.scenario, r.planner, params_of(r).dump()}].push_back(&r);

  std::vector<FailureAnalysisRow> rows;
  for (auto& [key, recs] : by_row) {
    std::sort(recs.begin(), recs.end(), [](const TrialRecord* a, const TrialRecord* b) { return a->trial < b->trial; });
    FailureAnalysisRow row;
    row.scenario = std::get<0>(key);
    row.planner = std::get<1>(key);
    row.params = params_of(*recs.front());
    row.trials = static_cast<int>(recs.size());
    // (class, standing first): std::map orders false before true, so invert.
    std::map<std::pair<std::string, bool>, CollisionGroup> groups;
    std::map<std::pair<std::string, bool>, std::map<std::string, int>> ids;
    for (const TrialRecord* r : recs) {
      switch (r->outcome) {
        case Outcome::Collision: {
          ++row.collisions;
          const std::string cls = r->collided_class.empty() ? r->collided_with : r->collided_class;
          const std::pair<std::string, bool> g{cls, !r->collided_was_standing};
          CollisionGroup& cg = groups[g];
          cg.hit_class = cls;
          cg.was_standing = r->collided_was_standing;
          ++cg.count;
          cg.trials.push_back(r->trial);
          ++ids[g][r->collided_with];
          break;
        }
        case Outcome::Timeout: row.timeout_trials.push_back(r->trial); break;
        case Outcome::Failure: row.failure_trials.push_back(r->trial); break;
        case Outcome::Error: row.error_trials.push_back(r->trial); break;
        case Outcome::Crash: row.crash_trials.push_back(r->trial); break;
        case Outcome::Success: break;
      }
    }
    for (auto& [g, cg] : groups) {
      for (const auto& [id, n] : ids[g]) {
        cg.obstacles.push_back(id);
        cg.obstacle_counts.push_back(n);
      }
      row.groups.push_back(cg);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string failure_analysis_markdown(const std::vector<FailureAnalysisRow>& rows) {
  std::ostringstream os;
  os << "| Scene | Planner | Hit class | Had been standing | Collisions | Obstacles | Trials |\n"
     << "|---|---|---|---|---:|---|---|\n";
  for (const FailureAnalysisRow& r : rows) {
    const std::string planner = r.planner + params_suffix(r.params);
    if (r.groups.empty()) {
      os << "| " << r.scenario << " | " << planner << " | (none) | - | 0/" << r.trials << " | - | - |\n";
      continue;
    }
    for (const CollisionGroup& g : r.groups) {
      std::string obstacles;
      for (size_t k = 0; k < g.obstacles.size(); ++k)
        obstacles += (obstacles.empty() ? "" : ", ") + g.obstacles[k] + " (" + std::to_string(g.obstacle_counts[k]) + ")";
      os << "| " << r.scenario << " | " << planner << " | " << g.hit_class << " | " << (g.was_standing ? "yes" : "no")
         << " | " << g.count << "/" << r.trials << " | " << obstacles << " | " << id_list(g.trials) << " |\n";
    }
  }
  bool other = false;
  for (const FailureAnalysisRow& r : rows)
    other = other || !r.timeout_trials.empty() || !r.failure_trials.empty() || !r.error_trials.empty() ||
            !r.crash_trials.empty();
  if (other) {
    os << "\n| Scene | Planner | Timeouts | Planner failures | Errors | Crashes |\n|---|---|---|---|---|---|\n";
    for (const FailureAnalysisRow& r : rows) {
      if (r.timeout_trials.empty() && r.failure_trials.empty() && r.error_trials.empty() && r.crash_trials.empty())
        continue;
      os << "| " << r.scenario << " | " << r.planner + params_suffix(r.params) << " | " << id_list(r.timeout_trials)
         << " | " << id_list(r.failure_trials) << " | " << id_list(r.error_trials) << " | "
         << id_list(r.crash_trials) << " |\n";
    }
  }
  return os.str();
}

}  // namespace ranav
