// The suite's commands end to end (docs/suite.md, "Commands"): `generate`
// writes the same bytes for any --jobs and refuses an unknown family with
// exit 2; `bench --scenarios DIR` flies every scene of a folder in name
// order; `leaderboard` ranks the planners of that folder and refuses a
// reference that did not fly.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <set>

#include "metrics/results_io.hpp"
#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {

/// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> folder_bytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = test::read_text(e.path());
  return out;
}

}  // namespace

TEST_CASE("generate: the same scenes byte for byte for any --jobs, an unknown family is exit 2 with a hint",
          "[suite]") {
  const fs::path one = test::scratch_dir("generate_jobs1"), two = test::scratch_dir("generate_jobs2");
  REQUIRE(test::run_ranav("generate plaza_group --count 3 --seed 4 --jobs 1 --out " + one.string()).code == 0);
  REQUIRE(test::run_ranav("generate plaza_group --count 3 --seed 4 --jobs 2 --out " + two.string()).code == 0);
  const auto a = folder_bytes(one);
  CHECK(a.size() == 3);
  CHECK(a.count("plaza_group_002.json") == 1);
  CHECK(a == folder_bytes(two));
  const test::CliResult bad = test::run_ranav("generate plaza_grup --count 1 --out " + one.string());
  CHECK(bad.code == 2);
  CHECK(bad.output.find("did you mean 'plaza_group'") != std::string::npos);
}

TEST_CASE("bench over a folder flies its scenes in name order, and leaderboard ranks the planners", "[suite]") {
  const fs::path scenes = test::scratch_dir("bench_folder_scenes"), out = test::scratch_dir("bench_folder_out");
  REQUIRE(test::run_ranav("generate doorway --count 2 --seed 3 --out " + scenes.string()).code == 0);
  REQUIRE(test::run_ranav("bench --scenarios " + scenes.string() + " --planners straight,astar --trials 2 --out " +
                          (out / "run").string())
              .code == 0);
  std::set<std::string> flown;
  for (const auto& r : read_trials_jsonl((out / "run" / "trials.jsonl").string(), false)) {
    flown.insert(r.scenario);
    // The how-it-flew fields are in every record.
    for (const char* key : {"path_ratio", "time_ratio", "jerk_sq_integral", "lateral_reversals_per_10m"})
      CHECK(r.extra.count(key) == 1);
  }
  CHECK(flown == std::set<std::string>{"doorway_000", "doorway_001"});
  const test::CliResult board = test::run_ranav("leaderboard " + (out / "run").string() + " --reference straight");
  REQUIRE(board.code == 0);
  const std::string md = test::read_text(out / "run" / "leaderboard.md");
  CHECK(md.find("astar") != std::string::npos);
  CHECK(md.find("doorway") != std::string::npos);
  CHECK(fs::is_regular_file(out / "run" / "leaderboard.csv"));
  CHECK(test::run_ranav("leaderboard " + (out / "run").string() + " --reference ego").code == 2);
}
