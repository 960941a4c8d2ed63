#include "app/batch.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "app/provenance.hpp"
#include "common/error.hpp"
#include "metrics/results_io.hpp"
#include "sim/planner_registry.hpp"
#include "sim/trial.hpp"

namespace ranav {

namespace fs = std::filesystem;

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string part = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!part.empty()) out.push_back(part);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

namespace {

nlohmann::json planner_params(const Scenario& s, const std::string& planner) {
  auto it = s.planner.find(planner);
  return it == s.planner.end() ? nlohmann::json::object() : *it;
}

/// One trial to run, in the canonical job order.
struct Job {
  size_t scenario;
  std::string planner;
  int trial;
};

using Key = std::tuple<std::string, std::string, int>;

/// Reports progress on stderr when it is a terminal; silent otherwise.
class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1),
                                 start_(std::chrono::steady_clock::now()) {}
  void tick() {
    const int done = ++done_;
    if (!tty_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = s > 0 ? done / s : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    const int width = 30;
    const int filled = total_ > 0 ? done * width / total_ : width;
    std::fprintf(stderr, "\r[%-*s] %d/%d trials  %.1f trials/s  ETA %.0f s ", width,
                 std::string(filled, '=').c_str(), done, total_, rate, eta);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  int total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<int> done_{0};
  std::mutex mutex_;
};

}  // namespace

void check_planners(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners) {
  if (planners.empty()) throw InputError("--planners: no planner given");
  for (const auto& name : planners) {
    const PlannerInfo& info = find_planner(name);
    for (const auto& s : scenarios) {
      try {
        info.make(planner_params(s, name));
      } catch (const InputError& e) {
        throw InputError(s.name + ": /planner/" + name + ": " + e.what());
      }
    }
  }
}

BatchResult run_batch(const std::vector<Scenario>& scenarios, const std::vector<std::string>& planners,
                      const BatchOptions& options) {
  check_planners(scenarios, planners);
  ensure_directory(options.out_dir);
  const std::string jsonl = (fs::path(options.out_dir) / "trials.jsonl").string();

  BatchResult result;
  std::set<Key> done;
  if (options.resume && fs::exists(jsonl)) {
    for (auto& r : read_trials_jsonl(jsonl, /*tolerate_truncated_tail=*/true)) {
      if (done.insert({r.scenario, r.planner, r.trial}).second) result.records.push_back(std::move(r));
    }
    // A truncated tail or duplicate would otherwise survive into the next append.
    write_file_atomic(jsonl, records_to_jsonl(result.records));
  } else {
    write_file_atomic(jsonl, "");
  }
  result.skipped = static_cast<int>(result.records.size());

  std::vector<Job> jobs;
  for (size_t si = 0; si < scenarios.size(); ++si) {
    const int n = options.trials >= 0 ? options.trials : scenarios[si].trials.count;
    for (const auto& p : planners)
      for (int t = 0; t < n; ++t)
        if (!done.count({scenarios[si].name, p, t})) jobs.push_back({si, p, t});
  }

  nlohmann::json config;
  config["scenarios"] = nlohmann::json::array();
  for (const auto& s : scenarios) config["scenarios"].push_back(s.source);
  config["planners"] = nlohmann::json::object();
  for (const auto& p : planners) {
    nlohmann::json per = nlohmann::json::object();
    for (const auto& s : scenarios) {
      nlohmann::json params = find_planner(p).defaults();
      for (auto& [k, v] : planner_params(s, p).items()) params[k] = v;
      per[s.name] = params;
    }
    config["planners"][p] = per;
  }
  config["trials"] = options.trials;
  config["sets"] = options.sets;
  write_file_atomic((fs::path(options.out_dir) / "provenance.json").string(),
                    make_provenance(config, options.seed, options.command_line).dump(2) + "\n");

  JsonlAppender appender(jsonl);
  Progress progress(static_cast<int>(jobs.size()));
  std::vector<TrialRecord> fresh(jobs.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      TrialOptions topt;
      topt.master_seed = options.seed;
      fresh[i] = run_trial(scenarios[jobs[i].scenario], jobs[i].planner, jobs[i].trial, topt);
      appender.append(fresh[i]);
      progress.tick();
    }
  };
  const int nthreads = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
  std::vector<std::thread> threads;
  for (int k = 1; k < nthreads; ++k) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();

  for (auto& r : fresh) result.records.push_back(std::move(r));
  result.ran = static_cast<int>(jobs.size());
  std::sort(result.records.begin(), result.records.end(), record_less);
  write_file_atomic(jsonl, records_to_jsonl(result.records));
  result.rows = summarize(result.records);
  write_file_atomic((fs::path(options.out_dir) / "summary.csv").string(), summary_csv(result.rows));
  write_file_atomic((fs::path(options.out_dir) / "table.md").string(),
                    summary_markdown_table(result.rows));
  return result;
}

}  // namespace ranav
