// `--isolate`: a trial that segfaults, allocates without bound or spins is
// recorded as `crash` with the reason and the sweep goes on; every other
// record equals the in-process run's, for a different --jobs too.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "metrics/results_io.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {
struct CliResult {
  int code = -1;  // exit status, -1 when killed by a signal
  std::string output;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `ranav <args>` from the source tree.
CliResult run_ranav(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("ranav_isolate_output_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = std::string("cd ") + RANAV_SOURCE_DIR + " && " + RANAV_BINARY + " " + args + " > " +
                          log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(log)};
}

fs::path scratch_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("ranav_test_" + name);
  fs::remove_all(p);
  return p;
}

/// The records of a results folder by (params, trial), without the timing
/// fields (names containing "_ms" or "wall").
std::map<std::string, nlohmann::json> records_by_job(const fs::path& dir) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& r : read_trials_jsonl((dir / "trials.jsonl").string(), false)) {
    nlohmann::json j = to_json(r);
    for (auto it = j.begin(); it != j.end();)
      it = (it.key().find("_ms") != std::string::npos || it.key().find("wall") != std::string::npos)
               ? j.erase(it)
               : std::next(it);
    out[j.value("params", nlohmann::json::object()).dump() + " " + std::to_string(r.trial)] = j;
  }
  return out;
}

std::string job(const std::string& mode, int trial) {
  return nlohmann::json{{"planner.straight.fault_mode", mode}}.dump() + " " + std::to_string(trial);
}

#if defined(__SANITIZE_ADDRESS__)
// ASan reserves terabytes of shadow address space, so no RLIMIT_AS cap fits
// and a runaway allocation could not be stopped; it also reports a SEGV itself
// (and aborts), so the crash reason differs.
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
const std::vector<std::string> kKilling = kSanitized ? std::vector<std::string>{"segfault"}
                                                     : std::vector<std::string>{"segfault", "alloc"};
const std::string kKillingList = kSanitized ? "segfault" : "segfault,alloc";
const std::string kMemoryCap = kSanitized ? "0" : "1024";
}  // namespace

TEST_CASE("an isolated sweep records a segfault and a runaway allocation as crash and keeps every other record") {
  const std::string sweep =
      "sweep --scenarios scenarios/sample_standing_person.json --planners straight --trials 3 --grid "
      "planner.straight.fault_mode=";
  // Trial 1 of each variant faults; the in-process references run the same
  // variants, without the killing faults firing (fault_trial=-1) or with the
  // ones that only throw or return NaN.
  const fs::path isolated = scratch_dir("isolate_isolated");
  const CliResult run = run_ranav(sweep + kKillingList + ",throw,nan --set planner.straight.fault_trial=1 --isolate "
                                  "--child-mem-mb " + kMemoryCap + " --jobs 2 --out " + isolated.string());
  REQUIRE(run.code == 0);
  const fs::path quiet = scratch_dir("isolate_quiet");
  REQUIRE(run_ranav(sweep + kKillingList + " --set planner.straight.fault_trial=-1 --out " + quiet.string()).code == 0);
  const fs::path soft = scratch_dir("isolate_soft");
  REQUIRE(run_ranav(sweep + "throw,nan --set planner.straight.fault_trial=1 --out " + soft.string()).code == 0);

  const auto got = records_by_job(isolated);
  const size_t n = 3 * (kKilling.size() + 2);
  REQUIRE(got.size() == n);
  std::map<std::string, nlohmann::json> expected = records_by_job(quiet);
  for (const auto& [key, rec] : records_by_job(soft)) expected[key] = rec;
  REQUIRE(expected.size() == n);

  for (const std::string& mode : kKilling) {
    CAPTURE(mode);
    const nlohmann::json& crash = got.at(job(mode, 1));
    CHECK(crash["outcome"] == "crash");
    const std::string message = crash["message"];
    CHECK_FALSE(message.empty());
    if (!kSanitized)
      CHECK(message == (mode == "segfault" ? "signal SIGSEGV (Segmentation fault)"
                                           : "memory cap of 1024 MB (--child-mem-mb) reached"));
    CHECK(crash["trajectory_hash"] == "");
  }
  CHECK(got.at(job("throw", 1))["outcome"] == "error");
  CHECK(got.at(job("nan", 1))["outcome"] == "error");
  for (const auto& [key, rec] : got) {
    if (key == job("segfault", 1) || key == job("alloc", 1)) continue;  // checked above
    CAPTURE(key);
    CHECK(rec == expected.at(key));
  }

  // The crashes are counted next to the other outcomes, which still sum to n.
  const std::string csv = read_text(isolated / "summary.csv");
  CHECK(csv.find(",trials,success,collision,timeout,failure,error,crash,") != std::string::npos);
  CHECK(read_text(isolated / "table.md").find("| error | crash |") != std::string::npos);
  CHECK(run.output.find("crash") != std::string::npos);
}

TEST_CASE("the --child-cpu-s cap stops a trial that spins and the next trial still runs") {
  const fs::path dir = scratch_dir("isolate_spin");
  const CliResult run = run_ranav(
      "run scenarios/sample_standing_person.json --planner straight --trials 2 --isolate --child-cpu-s 1 "
      "--set planner.straight.fault_mode=spin --set planner.straight.fault_trial=0 --out " + dir.string());
  REQUIRE(run.code == 0);
  const auto recs = read_trials_jsonl((dir / "trials.jsonl").string(), false);
  REQUIRE(recs.size() == 2);
  CHECK(recs[0].outcome == Outcome::Crash);
  CHECK(recs[0].message == "CPU cap of 1 s (--child-cpu-s) reached (SIGXCPU)");
  CHECK(recs[1].outcome != Outcome::Crash);
  CHECK(recs[1].outcome != Outcome::Error);
}

TEST_CASE("the --child-wall-s cap stops a trial that blocks without using CPU and the next trial still runs") {
  const fs::path dir = scratch_dir("isolate_block");
  const CliResult run = run_ranav(
      "run scenarios/sample_standing_person.json --planner straight --trials 2 --isolate --child-wall-s 2 "
      "--set planner.straight.fault_mode=block --set planner.straight.fault_trial=0 --out " + dir.string());
  REQUIRE(run.code == 0);
  const auto recs = read_trials_jsonl((dir / "trials.jsonl").string(), false);
  REQUIRE(recs.size() == 2);
  CHECK(recs[0].outcome == Outcome::Crash);
  CHECK(recs[0].message == "wall-clock cap of 2 s (--child-wall-s) reached");
  CHECK(recs[1].outcome != Outcome::Crash);
  CHECK(recs[1].outcome != Outcome::Error);
}
