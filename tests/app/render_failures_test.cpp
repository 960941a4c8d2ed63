// `--render-failures` on run and bench: a PNG per trial that did not succeed,
// named by its trial key, and the records exactly as without the flag.
#include <catch2/catch.hpp>
#include <set>

#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav;
using namespace ranav::test;

TEST_CASE("render-failures draws every failed trial and leaves the records as they are") {
  const fs::path plain = scratch_dir("render_failures_plain"), drawn = scratch_dir("render_failures_drawn");
  const std::string run = "run scenarios/sample_occluded.json --planner straight --trials 3 --out ";
  REQUIRE(run_ranav(run + plain.string()).code == 0);
  const CliResult r = run_ranav(run + drawn.string() + " --render-failures");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(records_without_timings(plain / "trials.jsonl") == records_without_timings(drawn / "trials.jsonl"));
  std::set<std::string> expected, written;
  for (const auto& rec : read_trials_jsonl((drawn / "trials.jsonl").string(), false))
    if (rec.outcome != Outcome::Success)
      expected.insert(rec.scenario + "_" + rec.planner + "_" + std::to_string(rec.trial) + "_top.png");
  CHECK_FALSE(expected.empty());  // the straight line meets the occluded walker in two of the three
  for (const auto& e : fs::directory_iterator(drawn / "failures")) written.insert(e.path().filename().string());
  CHECK(written == expected);
  CHECK_FALSE(fs::exists(plain / "failures"));

  // bench, into a folder of one's choice.
  const fs::path bench = scratch_dir("render_failures_bench"), figs = scratch_dir("render_failures_figs");
  const CliResult b = run_ranav("bench --scenarios scenarios/sample_occluded.json --planners straight "
                                "--trials 3 --out " + bench.string() + " --render-failures " + figs.string());
  INFO(b.output);
  REQUIRE(b.code == 0);
  CHECK(records_without_timings(bench / "trials.jsonl") == records_without_timings(plain / "trials.jsonl"));
  std::set<std::string> in_figs;
  for (const auto& e : fs::directory_iterator(figs)) in_figs.insert(e.path().filename().string());
  CHECK(in_figs == expected);
}
