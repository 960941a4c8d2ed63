// A bench killed with SIGKILL in the middle of its run, or stopped by a disk
// that filled up, and rerun with --resume ends with every trial exactly once,
// and with the same records as a run that was never interrupted.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <csignal>
#include <set>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

#include "app/batch.hpp"
#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav;
using namespace ranav::test;

namespace {
size_t line_count(const fs::path& p) {
  const std::string text = read_text(p);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

/// Starts `ranav <args...>` in the source tree without waiting for it. With a
/// `file_limit` (bytes), no file it writes can grow beyond that: a write past
/// it fails with EFBIG (SIGXFSZ ignored), as on a disk that is full.
pid_t spawn_ranav(const std::vector<std::string>& args, const fs::path& log, rlim_t file_limit = 0) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(RANAV_SOURCE_DIR) != 0) _exit(127);
    FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (!out || !std::freopen(log.c_str(), "a", stderr)) _exit(127);
    if (file_limit > 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit rl{file_limit, file_limit};
      if (setrlimit(RLIMIT_FSIZE, &rl) != 0) _exit(127);
    }
    std::vector<char*> argv{const_cast<char*>(RANAV_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(RANAV_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

/// `BENCH DIR --resume` ends with every trial once, and the records of the
/// uninterrupted run in `whole`.
void check_resumed(const std::string& bench, const fs::path& dir, const fs::path& whole, int trials) {
  const CliResult resumed = run_ranav(bench + dir.string() + " --resume");
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  const fs::path jsonl = dir / "trials.jsonl";
  const auto records = read_trials_jsonl(jsonl.string(), false);
  REQUIRE(records.size() == static_cast<size_t>(trials));
  std::set<std::string> keys;
  for (const auto& r : records) keys.insert(record_key(r));
  CHECK(keys.size() == static_cast<size_t>(trials));
  CHECK(records_without_timings(jsonl) == records_without_timings(whole / "trials.jsonl"));
}
}  // namespace

TEST_CASE("a bench killed midway and resumed has every trial exactly once") {
  const int trials = 16;
  const fs::path whole = scratch_dir("kill_whole"), killed = scratch_dir("kill_killed");
  const std::string bench = "bench --scenarios scenarios/sample_walkers.json --planners ego --trials " +
                            std::to_string(trials) + " --jobs 1 --out ";
  REQUIRE(run_ranav(bench + whole.string()).code == 0);

  const pid_t pid = spawn_ranav({"bench", "--scenarios", "scenarios/sample_walkers.json", "--planners", "ego",
                                 "--trials", std::to_string(trials), "--jobs", "1", "--out", killed.string()},
                                killed.parent_path() / "ranav_kill_test.log");
  REQUIRE(pid > 0);
  // Kill it once a few trials are on disk, hard, as a crash or a pre-empted job would be.
  const fs::path jsonl = killed / "trials.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && (!fs::exists(jsonl) || line_count(jsonl) < 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(kill(pid, SIGKILL) == 0);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  const size_t before = line_count(jsonl);
  INFO("records on disk when killed: " << before);
  REQUIRE(before >= 3);
  REQUIRE(before < static_cast<size_t>(trials));  // the kill landed before the end

  check_resumed(bench, killed, whole, trials);
}

TEST_CASE("a bench on a disk that fills up says why, and --resume completes it") {
  const int trials = 12;
  const fs::path whole = scratch_dir("full_whole"), full = scratch_dir("full_full");
  const std::string bench = "bench --scenarios scenarios/sample_walkers.json --planners straight --trials " +
                            std::to_string(trials) + " --jobs 2 --out ";
  REQUIRE(run_ranav(bench + whole.string()).code == 0);
  // Room for provenance.json, written first, and about a third of the
  // records (whose size follows their timings' digits).
  const rlim_t limit = fs::file_size(whole / "provenance.json") + fs::file_size(whole / "trials.jsonl") / 3;
  REQUIRE(limit < fs::file_size(whole / "trials.jsonl"));

  const fs::path log = full.parent_path() / "ranav_full_test.log";
  const pid_t pid = spawn_ranav({"bench", "--scenarios", "scenarios/sample_walkers.json", "--planners", "straight",
                                 "--trials", std::to_string(trials), "--jobs", "2", "--out", full.string()},
                                log, limit);
  REQUIRE(pid > 0);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string output = read_text(log);
  INFO(output);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 3);
  const fs::path jsonl = full / "trials.jsonl";
  CHECK_THAT(output, Catch::Contains(jsonl.string() + ": write failed (File too large)"));
  CHECK_THAT(output, Catch::Contains("rerun with --resume"));
  CHECK_THAT(output, !Catch::Contains("internal error"));
  for (const auto& e : fs::directory_iterator(full)) {
    INFO(e.path());
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
  // Whole records only: the line that did not fit was cut back off.
  const size_t kept = read_trials_jsonl(jsonl.string(), false).size();
  CHECK(kept > 0);
  CHECK(kept < static_cast<size_t>(trials));

  // Where a file system cannot cut it off, the partial line stays: --resume skips it, as after a kill.
  std::ofstream(jsonl, std::ios::app) << R"({"scenario": "sample_walkers", "planner": "stra)";
  check_resumed(bench, full, whole, trials);
}
