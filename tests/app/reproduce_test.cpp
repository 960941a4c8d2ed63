// `ranav reproduce` end to end on a small run: every experiment's folder and
// REPORT.md are written, and the report does not depend on --jobs up to its
// timing section.
#include <catch2/catch.hpp>
#include <unistd.h>

#include "app/paper_report.hpp"
#include "tests/app/ranav_cli.hpp"
#include "tests/support/trial_checks.hpp"

namespace fs = std::filesystem;
using namespace ranav;
using namespace ranav::test;

namespace {
std::string reproducible_part(const std::string& report) {
  const size_t cut = report.find(kReportTimingsHeading);
  REQUIRE(cut != std::string::npos);
  return report.substr(0, cut);
}
}  // namespace

TEST_CASE("reproduce writes every experiment and a report that --jobs does not change") {
  const fs::path a = scratch_dir("reproduce_j1"), b = scratch_dir("reproduce_j2");
  const std::string common = "reproduce --trials 2 --maps 6 --out ";
  const CliResult ra = run_ranav(common + a.string() + " --jobs 1");
  INFO(ra.output);
  REQUIRE(ra.code == 0);
  REQUIRE(run_ranav(common + b.string() + " --jobs 2").code == 0);

  for (const char* f : {"REPORT.md", "pathsearch/pathsearch.md", "pathsearch/paths_static.png",
                        "closed_loop/trials.jsonl", "closed_loop/summary.csv", "label_noise_10/trials.jsonl",
                        "label_noise_30/trials.jsonl", "learned_perception/trials.jsonl", "figures/success_rates.png",
                        "figures/scene1_urban_ranav_vs_ego_top.png", "figures/scene2_outdoor_ranav_vs_ego_3d.png",
                        "ablation/ideal/trials.jsonl", "ablation/ego_no_emergency_stop/trials.jsonl"})
    CHECK(fs::exists(a / f));
  // 2 scenes x 5 planners x 2 trials; the label-noise runs have the 2 semantic planners.
  CHECK(read_trials_jsonl((a / "closed_loop/trials.jsonl").string(), false).size() == 20);
  CHECK(read_trials_jsonl((a / "label_noise_30/trials.jsonl").string(), false).size() == 8);
  CHECK(read_trials_jsonl((a / "learned_perception/trials.jsonl").string(), false).size() == 8);
  CHECK(read_trials_jsonl((a / "ablation/ideal/trials.jsonl").string(), false).size() == 20);
  CHECK(read_trials_jsonl((a / "ablation/ego_absolute_lbfgs/trials.jsonl").string(), false).size() == 4);

  const std::string report = read_text(a / "REPORT.md");
  for (const char* must : {"## Path search", "## Closed loop", "## Robustness to imperfect semantics", "LMSCNet",
                           "## Reaction and the idealisations of EGO-Planner", "| no emergency stop | `ego` |",
                           "Ours: success [Wilson 95 %]", "EGO-Planner", "| scene1_urban |", "| scene2_outdoor |"})
    CHECK(report.find(must) != std::string::npos);
  CHECK(reproducible_part(report) == reproducible_part(read_text(b / "REPORT.md")));
  CHECK(records_without_timings(a / "closed_loop/trials.jsonl") ==
        records_without_timings(b / "closed_loop/trials.jsonl"));
  CHECK(records_without_timings(a / "learned_perception/trials.jsonl") ==
        records_without_timings(b / "learned_perception/trials.jsonl"));
  CHECK(read_text(a / "pathsearch/pathsearch.md") == read_text(b / "pathsearch/pathsearch.md"));
}

TEST_CASE("the ablation's change counts trials won and lost on the same trials only") {
  auto rec = [](const char* planner, int trial, Outcome o) { return outcome_record("s", planner, trial, o); };
  const Outcome S = Outcome::Success, C = Outcome::Collision;
  const std::vector<TrialRecord> base{rec("ego", 0, S), rec("ego", 1, C), rec("ego", 2, S), rec("ego", 3, C),
                                      rec("ranav", 1, S)};
  // trial 4 is not in the base, the ranav record is another planner's: neither counts.
  const std::vector<TrialRecord> variant{rec("ego", 0, S), rec("ego", 1, S), rec("ego", 2, C), rec("ego", 3, S),
                                         rec("ego", 4, S), rec("ranav", 1, C)};
  const PairedChange c = paired_change(base, variant, "s", "ego");
  CHECK(c.n == 4);
  CHECK(c.won == 2);
  CHECK(c.lost == 1);
  CHECK(paired_change(base, variant, "other", "ego").n == 0);
}

TEST_CASE("reproduce names a missing scene completion model and exits with 2 before running anything") {
  const fs::path d = scratch_dir("reproduce_bad_model");
  const CliResult r = run_ranav("reproduce --trials 1 --maps 2 --ssc-model /nonexistent/m.pt --out " + d.string());
  CHECK(r.code == 2);
  CHECK(r.output.find("/nonexistent/m.pt") != std::string::npos);
  CHECK(!fs::exists(d / "REPORT.md"));
}

TEST_CASE("reproduce names a missing scenario folder and exits with 2") {
  const fs::path d = scratch_dir("reproduce_bad");
  const CliResult r = run_ranav("reproduce --trials 1 --maps 2 --scenarios-dir /nonexistent --out " + d.string());
  CHECK(r.code == 2);
  CHECK(r.output.find("/nonexistent/scene1_urban.json") != std::string::npos);
}
