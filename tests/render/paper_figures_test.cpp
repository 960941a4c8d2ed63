// The paper figures (our planner and the baseline on one trial of a scene):
// the documented trial choice, and both PNGs written under their stable names
// at the expected size with both planners' path colours in them.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "render/palette.hpp"
#include "render/paper_figures.hpp"
#include "render/top_down.hpp"
#include "scenario/scenario_io.hpp"
#include "sim/trial.hpp"
#include "tests/support/trial_checks.hpp"

using namespace ranav;
using ranav::test::outcome_record;
namespace fs = std::filesystem;

namespace {

TrialRecord record(const std::string& planner, int trial, Outcome o) { return outcome_record("s", planner, trial, o); }

ResultsFolder folder_of(std::vector<TrialRecord> records) {
  ResultsFolder f;
  f.dir = "mem";
  ResultsVariant v;
  v.scenario.name = "s";
  f.variants.push_back(v);
  f.records = std::move(records);
  return f;
}

/// Pixels within `tol` of `c` in every channel.
int count_near(const cv::Mat& img, const cv::Scalar& c, int tol) {
  int n = 0;
  for (int r = 0; r < img.rows; ++r)
    for (int col = 0; col < img.cols; ++col) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(r, col);
      n += std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol && std::abs(p[2] - c[2]) <= tol;
    }
  return n;
}

}  // namespace

TEST_CASE("paper figure trial: ours succeeds and the baseline does not, else both succeed, else the first",
          "[render][paper]") {
  const ResultsFolder a = folder_of({record("ranav", 0, Outcome::Collision), record("ego", 0, Outcome::Collision),
                                     record("ranav", 1, Outcome::Success), record("ego", 1, Outcome::Success),
                                     record("ranav", 2, Outcome::Success), record("ego", 2, Outcome::Timeout),
                                     record("ranav", 3, Outcome::Success), record("ego", 3, Outcome::Collision)});
  CHECK(choose_paper_trial(a, a.variants[0]).trial == 2);
  const ResultsFolder b = folder_of({record("ranav", 0, Outcome::Collision), record("ego", 0, Outcome::Success),
                                     record("ranav", 1, Outcome::Success), record("ego", 1, Outcome::Success)});
  const PaperTrialChoice cb = choose_paper_trial(b, b.variants[0]);
  CHECK(cb.trial == 1);
  CHECK(cb.rule == "lowest trial where both succeed");
  // Records in any order; index 0 has only one planner's record.
  const ResultsFolder c = folder_of({record("ego", 5, Outcome::Collision), record("ranav", 0, Outcome::Success),
                                     record("ranav", 5, Outcome::Timeout), record("ranav", 4, Outcome::Collision),
                                     record("ego", 4, Outcome::Success)});
  CHECK(choose_paper_trial(c, c.variants[0]).trial == 4);
  const ResultsFolder none = folder_of({record("ranav", 0, Outcome::Success), record("ego", 1, Outcome::Success)});
  CHECK_THROWS_AS(choose_paper_trial(none, none.variants[0]), InputError);
  CHECK(paper_top_png_name("scene1_urban") == "scene1_urban_ranav_vs_ego_top.png");
  CHECK(paper_3d_png_name("scene1_urban") == "scene1_urban_ranav_vs_ego_3d.png");
}

TEST_CASE("paper figures: both PNGs at their names and sizes, both paths' colours drawn", "[render][paper]") {
  // Two cheap planners stand in for ranav and ego: the figure does not depend on which they are.
  const Scenario s = load_scenario_file(std::string(RANAV_SOURCE_DIR) + "/scenarios/sample_standing_person.json");
  const PaperFigureSpec spec{"straight", "astar"};
  ResultsFolder f;
  f.dir = "mem";
  f.master_seed = 3;
  f.variants.push_back({s, nlohmann::json::object()});
  TrialOptions opt;
  opt.master_seed = f.master_seed;
  for (const std::string& p : {spec.ours, spec.baseline})
    for (int t = 0; t < 2; ++t) f.records.push_back(run_trial(s, p, t, opt));
  const fs::path out = fs::temp_directory_path() / ("ranav_paper_figures_test_" + std::to_string(getpid()));
  fs::remove_all(out);
  RenderParams params;
  params.width_3d = 320;
  params.height_3d = 200;
  const PaperFigures pf = write_paper_figures(f, s.name, out.string(), params, spec);
  CHECK(pf.top_png == s.name + "_straight_vs_astar_top.png");
  CHECK(pf.overview_png == s.name + "_straight_vs_astar_3d.png");
  CHECK(pf.choice.trial == choose_paper_trial(f, f.variants[0], spec).trial);
  REQUIRE(pf.planners.size() == 2);
  CHECK(pf.planners[0].planner == "straight");
  CHECK(pf.planners[1].outcome == f.records[2 + pf.choice.trial].outcome);
  const cv::Mat top = cv::imread((out / pf.top_png).string());
  const cv::Mat ov = cv::imread((out / pf.overview_png).string());
  REQUIRE_FALSE(top.empty());
  REQUIRE_FALSE(ov.empty());
  CHECK(top.size() == top_down_view(s, params).size());
  CHECK(ov.size() == cv::Size(320, 200));
  // Each path is a 3 px line metres long: hundreds of pixels in its colour.
  CHECK(count_near(top, planner_bgr(0), 10) > 100);
  CHECK(count_near(top, planner_bgr(1), 10) > 100);
  fs::remove_all(out);
}
