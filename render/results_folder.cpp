#include "render/results_folder.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "metrics/results_io.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/trial.hpp"

namespace ranav {

TrialKey parse_trial_key(const std::string& text) {
  const size_t b = text.rfind(':');
  const size_t a = b == std::string::npos || b == 0 ? std::string::npos : text.rfind(':', b - 1);
  if (a == std::string::npos || a == 0 || b == a + 1 || b + 1 == text.size())
    throw InputError("--trial " + text + ": expected SCENARIO:PLANNER:INDEX");
  TrialKey k;
  k.scenario = text.substr(0, a);
  k.planner = text.substr(a + 1, b - a - 1);
  const std::string idx = text.substr(b + 1);
  size_t used = 0;
  try {
    k.index = std::stoi(idx, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != idx.size() || k.index < 0) throw InputError("--trial " + text + ": INDEX must be a non-negative integer");
  return k;
}

const ResultsVariant& find_variant(const ResultsFolder& folder, const std::string& scenario,
                                   const nlohmann::json* params) {
  std::vector<const ResultsVariant*> hits;
  std::string names;
  for (const auto& v : folder.variants) {
    names += (names.empty() ? "" : ", ") + v.scenario.name + (v.params.empty() ? "" : " " + v.params.dump());
    if (v.scenario.name == scenario && (!params || v.params == *params)) hits.push_back(&v);
  }
  if (hits.empty())
    throw InputError(folder.dir + "/provenance.json: no scenario '" + scenario +
                     (params ? "' with params " + params->dump() : "'") + " (have: " + names + ")");
  if (hits.size() > 1)
    throw InputError(folder.dir + "/provenance.json: scenario '" + scenario +
                     "' was swept; choose one with --params (have: " + names + ")");
  return *hits.front();
}

const TrialRecord* find_record(const ResultsFolder& folder, const ResultsVariant& variant,
                               const std::string& planner, int index) {
  for (const auto& r : folder.records) {
    if (r.scenario != variant.scenario.name || r.planner != planner || r.trial != index) continue;
    const auto it = r.extra.find("params");
    const nlohmann::json params = it == r.extra.end() ? nlohmann::json::object() : *it;
    if (params == variant.params) return &r;
  }
  return nullptr;
}

TrialTrace resimulate(const ResultsVariant& variant, uint64_t master_seed, const std::string& planner, int index,
                      const RenderParams& params, const TrialRecord* expected) {
  TrialOptions opt;
  opt.master_seed = master_seed;
  TraceRecorder recorder(params);
  const TrialRecord rec = run_trial(variant.scenario, planner, index, opt, &recorder);
  if (expected && expected->trajectory_hash != rec.trajectory_hash)
    throw DeterminismError("re-simulated " + variant.scenario.name + ":" + planner + ":" + std::to_string(index) +
                           " has trajectory_hash " + rec.trajectory_hash + ", its record says " +
                           expected->trajectory_hash +
                           " (a determinism bug, or the results come from another build)");
  TrialTrace t = recorder.take();
  if (t.record && !variant.params.empty()) t.record->extra["params"] = variant.params;
  return t;
}

}  // namespace ranav
