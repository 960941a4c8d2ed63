// `ranav merge DIR... --out DIR`: joins the results folders of the shards of
// one batch. Every job of the batch must be present exactly once; the output
// is what the unsharded run writes (timings aside).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "app/batch.hpp"
#include "app/cli.hpp"
#include "app/provenance.hpp"
#include "app/trial_args.hpp"
#include "common/error.hpp"
#include "metrics/results_io.hpp"

namespace ranav {

namespace fs = std::filesystem;

namespace {
nlohmann::json read_provenance(const std::string& dir) {
  const std::string path = (fs::path(dir) / "provenance.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": missing (is " + dir + " a results folder?)");
  auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("config") || !j["config"].is_object() ||
      !j.contains("master_seed"))
    throw InputError(path + ": not a provenance file written by ranav");
  return j;
}

/// The batch a folder belongs to: its configuration without the shard.
nlohmann::json batch_identity(const nlohmann::json& prov) {
  nlohmann::json c = prov["config"];
  c.erase("shard");
  return {{"config", c}, {"master_seed", prov["master_seed"]}};
}
}  // namespace

void register_merge(CLI::App& app, int& exit_code) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("merge", "Merge the results folders of a sharded bench or sweep");
  cmd->add_option("dirs", args->dirs, "Results folders of the shards")->required();
  cmd->add_option("--out", args->out, "Merged results folder")->required();
  cmd->callback([args, &exit_code] {
    nlohmann::json identity, first;
    std::map<std::string, std::string> seen;  // key -> folder
    std::vector<std::string> duplicates;
    std::vector<TrialRecord> records;
    for (const auto& dir : args->dirs) {
      const nlohmann::json prov = read_provenance(dir);
      if (identity.is_null()) {
        identity = batch_identity(prov);
        first = prov;
      } else if (batch_identity(prov) != identity) {
        throw InputError(dir + ": belongs to a different batch than " + args->dirs.front() +
                         " (configuration or seed differ)");
      }
      for (auto& r : read_trials_jsonl((fs::path(dir) / "trials.jsonl").string(), false)) {
        const std::string key = record_key(r);
        auto [it, inserted] = seen.emplace(key, dir);
        if (!inserted) {
          duplicates.push_back(key + " (in " + it->second + " and " + dir + ")");
          continue;
        }
        records.push_back(std::move(r));
      }
    }
    std::vector<std::string> missing;
    std::set<std::string> expected;
    const nlohmann::json& config = first["config"];
    if (!config.contains("variants") || !config.contains("planner_names"))
      throw InputError(args->dirs.front() + "/provenance.json: has no job list");
    for (const auto& v : config["variants"])
      for (const auto& p : config["planner_names"])
        for (int t = 0; t < v.value("trials", 0); ++t) {
          TrialRecord probe;
          probe.scenario = v.value("name", "");
          probe.planner = p.get<std::string>();
          probe.trial = t;
          if (v.contains("params") && !v["params"].empty()) probe.extra["params"] = v["params"];
          const std::string key = record_key(probe);
          expected.insert(key);
          if (!seen.count(key)) missing.push_back(key);
        }
    std::vector<std::string> unexpected;
    for (const auto& [key, dir] : seen)
      if (!expected.count(key)) unexpected.push_back(key + " (in " + dir + ")");
    if (!duplicates.empty() || !missing.empty() || !unexpected.empty()) {
      std::string msg = "merge: the folders do not hold every job exactly once";
      for (const auto& d : duplicates) msg += "\n  duplicate: " + d;
      for (const auto& m : missing) msg += "\n  missing: " + m;
      for (const auto& u : unexpected) msg += "\n  not in the batch: " + u;
      throw InputError(msg);
    }
    ensure_directory(args->out);
    const auto rows = write_results(args->out, records);
    nlohmann::json merged_config = config;
    merged_config["shard"] = {{"index", 0}, {"count", 1}};
    nlohmann::json prov = make_provenance(merged_config, first["master_seed"].get<uint64_t>(),
                                          joined_command_line());
    prov["merged_from"] = args->dirs;
    write_file_atomic((fs::path(args->out) / "provenance.json").string(), prov.dump(2) + "\n");
    std::cout << summary_text_table(rows) << records.size() << " records from " << args->dirs.size()
              << " folders merged into " << args->out << "/\n";
    exit_code = 0;
  });
}

}  // namespace ranav
