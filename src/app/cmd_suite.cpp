// `ranav suite [--trials 10] [--jobs J] [--out results/suite]`: the five
// closed-loop planners over the committed suite (scenarios/suite), then the
// leaderboard. OUT/run holds the full results folder (not committed);
// OUT/LEADERBOARD.md, leaderboard.csv, leaderboard.png, summary.csv and
// trials.csv (each trial's key, outcome, trajectory hash and how it flew,
// no timings) are what the repository keeps.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/leaderboard_files.hpp"
#include "app/trial_args.hpp"
#include "common/file_io.hpp"
#include "common/format.hpp"
#include "metrics/results_io.hpp"
#include "metrics/summary.hpp"

namespace ranav {

namespace {

namespace fs = std::filesystem;


/// trials.csv: the deterministic record of every trial (no timings), in canonical order.
std::string trials_csv(const std::vector<TrialRecord>& records) {
  std::ostringstream csv;
  csv << "scenario,planner,trial,outcome,collided_with,collided_was_standing,flight_s,path_length_m,"
         "path_ratio,time_ratio,jerk_sq_integral,lateral_reversals_per_10m,trajectory_hash\n";
  auto num = [](const TrialRecord& r, const char* key) {
    auto it = r.extra.find(key);
    return fmt("%.6g", it != r.extra.end() && it->is_number() ? it->get<double>() : 0.0);
  };
  for (const auto& r : records)
    csv << r.scenario << "," << r.planner << "," << r.trial << "," << to_string(r.outcome) << ","
        << r.collided_with << "," << (r.collided_was_standing ? 1 : 0) << "," << fmt("%.6g", r.flight_s) << ","
        << fmt("%.6g", r.path_length_m) << "," << num(r, "path_ratio") << "," << num(r, "time_ratio") << ","
        << num(r, "jerk_sq_integral") << "," << num(r, "lateral_reversals_per_10m") << "," << r.trajectory_hash
        << "\n";
  return csv.str();
}

/// `csv` without its timing columns (a name with "_ms", as in the records):
/// the committed summary then changes only when an outcome or a path does.
/// Splits at every comma: the suite's names and cells hold none.
std::string without_timing_columns(const std::string& csv) {
  std::istringstream in(csv);
  std::ostringstream out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (keep.empty())
      for (const auto& name : cells) keep.push_back(name.find("_ms") == std::string::npos);
    bool first = true;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i < keep.size() && !keep[i]) continue;
      out << (first ? "" : ",") << cells[i];
      first = false;
    }
    out << "\n";
  }
  return out.str();
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return in ? a + " " + b + " " + c : "unknown";
}

std::string timings(const std::vector<TrialRecord>& records, double wall_s) {
  std::ostringstream md;
  md << "\n## Timings\n\n`" << joined_command_line() << "`: " << fmt("%.0f", wall_s)
     << " s wall (load average at the end: " << load_average()
     << "). Replanning time per planned call (thread CPU), pooled over the suite:\n\n"
     << "| planner | replan calls | p50 ms | p99 ms |\n|---|---:|---:|---:|\n";
  std::map<std::string, std::vector<double>> samples;
  for (const auto& r : records) {
    auto& v = samples[r.planner];
    for (const auto& x : r.extra.value("replan_ms_samples", nlohmann::json::array())) v.push_back(x.get<double>());
  }
  for (const auto& [planner, v] : samples)
    md << "| `" << planner << "` | " << v.size() << " | " << fmt("%.3f", percentile(v, 50)) << " | "
       << fmt("%.3f", percentile(v, 99)) << " |\n";
  return md.str();
}

}  // namespace

void register_suite(CLI::App& app, int& exit_code) {
  struct Args {
    std::string scenarios = "scenarios/suite";
    std::string planners = "ego,ranav,ranav-rastar,astar,dstar";
    TrialArgs trial;
    std::string reference = "ego";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("suite", "Run the closed-loop planners over the suite and write its leaderboard");
  cmd->add_option("--scenarios", args->scenarios, "Folder (or comma-separated files) of the suite's scenes")
      ->capture_default_str();
  cmd->add_option("--planners", args->planners, "Comma-separated planners")->capture_default_str();
  cmd->add_option("--reference", args->reference, "The planner the others are compared with")->capture_default_str();
  add_trial_options(cmd, args->trial, "results/suite");
  args->trial.trials = 10;
  cmd->callback([args, &exit_code] {
    const auto t0 = std::chrono::steady_clock::now();
    const auto variants = load_variants(split_list(args->scenarios), args->trial.sets, {});
    TrialArgs run = args->trial;
    run.out = (fs::path(args->trial.out) / "run").string();
    exit_code = run_and_report(variants, split_list(args->planners), run, {{"command", "suite"}});
    if (exit_code != 0) return;
    if (parse_shard(args->trial.shard).second > 1) {
      std::cout << "a shard: merge the shards' run folders with `ranav merge`, then `ranav leaderboard`\n";
      return;
    }
    const ResultsFolder folder = read_results_folder(run.out);
    const std::string out = args->trial.out;
    write_file_atomic((fs::path(out) / "summary.csv").string(),
                      without_timing_columns(summary_csv(summarize(folder.records))));
    write_file_atomic((fs::path(out) / "trials.csv").string(), trials_csv(folder.records));
    LeaderboardParams params;
    params.reference = args->reference;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string header =
        "<!-- Written by `ranav suite` (docs/suite.md); everything above \"## Timings\" repeats bit for bit. -->\n";
    write_leaderboard(folder, params, out, "LEADERBOARD.md", header, timings(folder.records, wall));
    std::cout << "leaderboard in " << out << "/LEADERBOARD.md (full records in " << run.out << "/)\n";
  });
}

}  // namespace ranav
