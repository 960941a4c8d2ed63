#include "app/trial_args.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "common/error.hpp"
#include "common/params.hpp"
#include "common/resource_limits.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/planner_registry.hpp"

namespace ranav {

namespace {
std::string g_command_line;

int parse_int(const std::string& text, const std::string& what) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw InputError(what + ": '" + text + "' is not an integer");
  return v;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) g_command_line += (i ? " " : "") + std::string(argv[i]);
}
std::string joined_command_line() { return g_command_line; }

void add_trial_options(CLI::App* cmd, TrialArgs& args, const std::string& default_out) {
  args.out = default_out;
  cmd->add_option("--trials", args.trials, "Trials per scenario x planner (default: the scenario's trials.count)")
      ->check(CLI::Range(0LL, kMaxTrials));
  cmd->add_option("--seed", args.seed, "Master seed; trial i depends only on (seed, scenario, i)")
      ->capture_default_str();
  cmd->add_option("--jobs,-j", args.jobs, "Worker threads (records are identical for any value)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--set", args.sets,
                  "Override a scenario or planner value: key=value, e.g. robot.v_max=3 or "
                  "planner.ranav.lambda=2 (repeatable)");
  cmd->add_option("--out", args.out, "Results folder")->capture_default_str();
  cmd->add_flag("--resume", args.resume, "Keep finished trials found in the folder and run only the rest");
  cmd->add_option("--shard", args.shard,
                  "K/N: run only the jobs whose canonical index is K mod N (default: from "
                  "SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT, else 0/1)");
  cmd->add_flag("--isolate", args.isolate,
                "Run each trial in a child process: a segfault, abort or cap reached is recorded as "
                "outcome `crash` for that trial and the run goes on (--jobs children at a time)");
  cmd->add_option("--child-mem-mb", args.isolation.memory_mb,
                  "With --isolate: address-space cap of each child (RLIMIT_AS), MB; 0 = none")
      ->check(CLI::Range(0, 1 << 24))
      ->capture_default_str();
  cmd->add_option("--child-cpu-s", args.isolation.cpu_s,
                  "With --isolate: CPU-time cap of each child (RLIMIT_CPU), s; 0 = none")
      ->check(CLI::Range(0, 1 << 30))
      ->capture_default_str();
  cmd->add_option("--child-wall-s", args.isolation.wall_s,
                  "With --isolate: wall-clock cap of each child, s (for a child that blocks without using CPU); 0 = none")
      ->check(CLI::Range(0, 1 << 30))
      ->capture_default_str();
  cmd->add_option("--call-timeout-s", args.exec.call_timeout_s,
                  "exec: planners: wall time a child may take to answer one request, s; a slower child "
                  "ends its trial as an error and is killed")
      ->check(CLI::Range(0.001, 1e6))
      ->capture_default_str();
  cmd->add_option("--trial-timeout-s", args.exec.trial_timeout_s,
                  "exec: planners: wall time a child may take over all requests of one trial, s")
      ->check(CLI::Range(0.001, 1e9))
      ->capture_default_str();
}

std::vector<std::string> expand_scenario_paths(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& path : paths) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) {
      out.push_back(path);
      continue;
    }
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(path, ec))
      if (e.is_regular_file(ec) && e.path().extension() == ".json") files.push_back(e.path().string());
    if (ec) throw InputError(path + ": cannot list the folder: " + ec.message());
    if (files.empty()) throw InputError(path + ": a folder without scenario files (*.json)");
    std::sort(files.begin(), files.end());
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

std::vector<ScenarioVariant> load_variants(const std::vector<std::string>& given,
                                           const std::vector<std::string>& sets,
                                           const std::vector<nlohmann::json>& param_sets) {
  const std::vector<std::string> paths = expand_scenario_paths(given);
  if (paths.empty()) throw InputError("no scenario given");
  const std::vector<nlohmann::json> psets =
      param_sets.empty() ? std::vector<nlohmann::json>{nlohmann::json::object()} : param_sets;
  check_limit(static_cast<long double>(paths.size()) * psets.size(), kMaxVariants,
              std::to_string(paths.size()) + " scenarios x " + std::to_string(psets.size()) + " --grid points",
              "scenario variants");
  std::vector<ScenarioVariant> out;
  std::set<std::string> names;
  for (const auto& path : paths) {
    std::string name;
    for (const auto& ps : psets) {
      std::vector<std::string> all = sets;
      for (auto it = ps.begin(); it != ps.end(); ++it) all.push_back(it.key() + "=" + it.value().dump());
      ScenarioVariant v{load_scenario_file(path, all), ps};
      name = v.scenario.name;
      out.push_back(std::move(v));
    }
    if (!names.insert(name).second)
      throw InputError(path + ": scenario name '" + name + "' is used twice");
  }
  return out;
}

std::vector<nlohmann::json> grid_product(const std::vector<std::string>& grids) {
  std::vector<nlohmann::json> product{nlohmann::json::object()};
  std::set<std::string> keys;
  for (const auto& g : grids) {
    const size_t eq = g.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--grid " + g + ": expected key=v1,v2,...");
    const std::string key = g.substr(0, eq);
    if (!keys.insert(key).second) throw InputError("--grid " + g + ": key '" + key + "' given twice");
    std::vector<nlohmann::json> values;
    for (const auto& v : split_list(g.substr(eq + 1))) values.push_back(parse_set_value(v));
    if (values.empty()) throw InputError("--grid " + g + ": no values");
    check_limit(static_cast<long double>(product.size()) * values.size(), kMaxVariants,
                "--grid: the product of the value counts up to " + key, "parameter sets");
    std::vector<nlohmann::json> next;
    for (const auto& base : product)
      for (const auto& v : values) {
        nlohmann::json p = base;
        p[key] = v;
        next.push_back(std::move(p));
      }
    product = std::move(next);
  }
  return product;
}

std::pair<int, int> parse_shard(const std::string& text) {
  if (text.empty()) {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    if (!id || !count) return {0, 1};
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    const int k = parse_int(id, "SLURM_ARRAY_TASK_ID") - (min ? parse_int(min, "SLURM_ARRAY_TASK_MIN") : 0);
    const int n = parse_int(count, "SLURM_ARRAY_TASK_COUNT");
    if (n < 1 || k < 0 || k >= n) throw InputError("Slurm array variables give an invalid shard");
    return {k, n};
  }
  const size_t slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard " + text + ": expected K/N");
  const int k = parse_int(text.substr(0, slash), "--shard K");
  const int n = parse_int(text.substr(slash + 1), "--shard N");
  if (n < 1 || k < 0 || k >= n) throw InputError("--shard " + text + ": needs 0 <= K < N");
  return {k, n};
}

void check_batch_size(const std::vector<ScenarioVariant>& variants, size_t planners, int trials) {
  long double total = 0;
  for (const auto& v : variants) total += static_cast<long double>(trials >= 0 ? trials : v.scenario.trials.count);
  total *= planners;
  check_limit(total, kMaxBatchTrials,
              std::to_string(variants.size()) + " scenario variants x " + std::to_string(planners) +
                  " planners x " + (trials >= 0 ? "--trials " + std::to_string(trials) : std::string("trials.count")),
              "trials");
}

int run_and_report(const std::vector<ScenarioVariant>& variants,
                   const std::vector<std::string>& planners, const TrialArgs& args,
                   const nlohmann::json& describe) {
  std::vector<std::string> names;
  for (const auto& spec : planners) names.push_back(resolve_planner(spec, args.exec));
  check_batch_size(variants, names.size(), args.trials);
  BatchOptions opt;
  opt.trials = args.trials;
  opt.jobs = args.jobs;
  opt.seed = args.seed;
  opt.out_dir = args.out;
  opt.resume = args.resume;
  opt.isolate = args.isolate;
  opt.isolation = args.isolation;
  opt.trace_dir = args.trace_dir;
  std::tie(opt.shard_index, opt.shard_count) = parse_shard(args.shard);
  opt.describe = describe;
  opt.describe["sets"] = args.sets;
  opt.command_line = joined_command_line();
  const BatchResult res = run_batch(variants, names, opt);
  std::cout << summary_text_table(res.rows);
  std::cout << res.ran << " trials run";
  if (res.skipped) std::cout << ", " << res.skipped << " already finished";
  if (opt.shard_count > 1) std::cout << " (shard " << opt.shard_index << "/" << opt.shard_count << ")";
  std::cout << "; results in " << args.out
            << "/ (trials.jsonl, summary.csv, table.md, provenance.json)\n";
  for (const auto& r : res.rows) {
    if (r.failed_trials.empty()) continue;
    std::cout << "  " << r.scenario << " / " << r.planner << " not successful:";
    for (int t : r.failed_trials) std::cout << " " << t;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace ranav
