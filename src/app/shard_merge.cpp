#include "app/shard_merge.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "common/error.hpp"
#include "common/resource_limits.hpp"
#include "metrics/results_io.hpp"
#include "metrics/trial_record.hpp"

namespace ranav {

namespace fs = std::filesystem;

namespace {

/// The batch a folder belongs to: its configuration without the shard.
nlohmann::json batch_identity(const nlohmann::json& prov) {
  nlohmann::json c = prov["config"];
  c.erase("shard");
  return {{"config", c}, {"master_seed", prov["master_seed"]}};
}

/// The keys of every job in the provenance's job list (variants x planners x
/// trials), checked field by field: the list decides how much is allocated.
std::set<std::string> expected_keys(const nlohmann::json& config, const std::string& where) {
  const auto variants = config.find("variants");
  const auto planners = config.find("planner_names");
  if (variants == config.end() || planners == config.end())
    throw InputError(where + ": has no job list (config/variants, config/planner_names)");
  if (!variants->is_array() || !planners->is_array())
    throw InputError(where + ": /config/variants and /config/planner_names must be arrays");
  for (size_t i = 0; i < planners->size(); ++i)
    if (!(*planners)[i].is_string())
      throw InputError(where + ": /config/planner_names/" + std::to_string(i) + ": not a string");
  long double total = 0;
  for (size_t i = 0; i < variants->size(); ++i) {
    const nlohmann::json& v = (*variants)[i];
    const std::string at = where + ": /config/variants/" + std::to_string(i);
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string() || !v.contains("trials") ||
        !v["trials"].is_number_integer() || (v.contains("params") && !v["params"].is_object()))
      throw InputError(at + ": expected {\"name\": string, \"trials\": integer, \"params\": object}");
    const long long trials = v["trials"].get<long long>();
    if (trials < 0) throw InputError(at + "/trials: negative");
    check_limit(trials, kMaxTrials, at + "/trials", "trials");
    total += static_cast<long double>(trials) * planners->size();
  }
  check_limit(total, kMaxBatchTrials, where + ": /config/variants x planner_names", "trials");
  std::set<std::string> expected;
  for (const auto& v : *variants)
    for (const auto& p : *planners)
      for (int t = 0; t < v["trials"].get<int>(); ++t) {
        TrialRecord probe;
        probe.scenario = v["name"].get<std::string>();
        probe.planner = p.get<std::string>();
        probe.trial = t;
        if (v.contains("params") && !v["params"].empty()) probe.extra["params"] = v["params"];
        expected.insert(record_key(probe));
      }
  return expected;
}

}  // namespace

nlohmann::json read_provenance(const std::string& dir) {
  const std::string path = (fs::path(dir) / "provenance.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": missing (is " + dir + " a results folder?)");
  auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("config") || !j["config"].is_object() ||
      !j.contains("master_seed") || !j["master_seed"].is_number_unsigned())
    throw InputError(path + ": not a provenance file written by ranav");
  return j;
}

MergedShards read_shards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("merge: no results folder given");
  MergedShards out;
  nlohmann::json identity;
  std::map<std::string, std::string> seen;  // key -> folder
  std::vector<std::string> duplicates;
  for (const auto& dir : dirs) {
    const nlohmann::json prov = read_provenance(dir);
    if (identity.is_null()) {
      identity = batch_identity(prov);
      out.config = prov["config"];
      out.master_seed = prov["master_seed"].get<uint64_t>();
    } else if (batch_identity(prov) != identity) {
      throw InputError(dir + ": belongs to a different batch than " + dirs.front() +
                       " (configuration or seed differ)");
    }
    for (auto& r : read_trials_jsonl((fs::path(dir) / "trials.jsonl").string(), false)) {
      const std::string key = record_key(r);
      auto [it, inserted] = seen.emplace(key, dir);
      if (!inserted) {
        duplicates.push_back(key + " (in " + it->second + " and " + dir + ")");
        continue;
      }
      out.records.push_back(std::move(r));
    }
  }
  const std::set<std::string> expected =
      expected_keys(out.config, (fs::path(dirs.front()) / "provenance.json").string());
  std::vector<std::string> missing, unexpected;
  for (const auto& key : expected)
    if (!seen.count(key)) missing.push_back(key);
  for (const auto& [key, dir] : seen)
    if (!expected.count(key)) unexpected.push_back(key + " (in " + dir + ")");
  if (!duplicates.empty() || !missing.empty() || !unexpected.empty()) {
    // At most this many of each kind are listed: a wrong folder can miss every job.
    constexpr size_t kListed = 20;
    std::string msg = "merge: the folders do not hold every job exactly once";
    auto list = [&](const char* label, const std::vector<std::string>& items) {
      for (size_t i = 0; i < items.size() && i < kListed; ++i) msg += "\n  " + std::string(label) + ": " + items[i];
      if (items.size() > kListed)
        msg += "\n  ... and " + std::to_string(items.size() - kListed) + " more " + label;
    };
    list("duplicate", duplicates);
    list("missing", missing);
    list("not in the batch", unexpected);
    throw InputError(msg);
  }
  return out;
}

}  // namespace ranav
