#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "metrics/leaderboard.hpp"
#include "tests/support/trial_checks.hpp"

using namespace ranav;
using ranav::test::outcome_record;

namespace {

TrialRecord rec(const std::string& scenario, const std::string& planner, int trial, Outcome o, double flight = 0.0) {
  TrialRecord r = outcome_record(scenario, planner, trial, o);
  r.flight_s = flight;
  r.extra["path_ratio"] = 1.0 + 0.1 * trial;
  r.extra["time_ratio"] = 1.5;
  r.extra["jerk_sq_integral"] = 100.0;
  r.extra["lateral_reversals_per_10m"] = trial;
  return r;
}

/// Two scenes of two trials. s1: ego succeeds, fails; x succeeds twice.
/// s2: ego succeeds twice; x collides with a standing person, then succeeds.
std::vector<TrialRecord> table() {
  std::vector<TrialRecord> rs{rec("s1", "ego", 0, Outcome::Success, 8.0), rec("s1", "ego", 1, Outcome::Timeout),
                              rec("s2", "ego", 0, Outcome::Success, 7.0), rec("s2", "ego", 1, Outcome::Success, 10.0),
                              rec("s1", "x", 0, Outcome::Success, 10.0),  rec("s1", "x", 1, Outcome::Success, 9.0),
                              rec("s2", "x", 0, Outcome::Collision),      rec("s2", "x", 1, Outcome::Success, 9.0)};
  rs[6].collided_class = "person";
  rs[6].collided_was_standing = true;
  return rs;
}

std::map<std::string, SceneInfo> scenes() {
  return {{"s1", {"street_crossing", "hard", "negative"}}, {"s2", {"doorway", "easy", "long"}}};
}

const PlannerBoard& planner(const Leaderboard& b, const std::string& name) {
  for (const auto& p : b.planners)
    if (p.planner == name) return p;
  FAIL("no planner " << name);
  return b.planners.front();
}

}  // namespace

TEST_CASE("leaderboard pairs each trial with the reference's and counts b and c by hand", "[metrics][leaderboard]") {
  LeaderboardParams params;
  params.family_order = {"street_crossing", "doorway"};
  const Leaderboard b = make_leaderboard(table(), scenes(), params);
  REQUIRE(b.planners.size() == 2);
  CHECK(b.scenes == 2);
  // Both 3 of 4: ranked by name on the tie.
  CHECK(b.planners[0].planner == "ego");
  const PlannerBoard& x = planner(b, "x");
  CHECK(x.overall.trials == 4);
  CHECK(x.overall.success == 3);
  CHECK(x.overall.b == 1);  // s1 trial 1
  CHECK(x.overall.c == 1);  // s2 trial 0
  CHECK(x.overall.mcnemar_p == 1.0);
  CHECK(x.overall.success_diff.estimate == Approx(0.0));
  // Flight time over the trials both survived: s1/0 (+2) and s2/1 (-1).
  CHECK(x.overall.flight_diff.pairs == 2);
  CHECK(x.overall.flight_diff.estimate == Approx(0.5));
  // Per family: street_crossing is s1 alone, where x gains one trial.
  CHECK(x.family.at("street_crossing").success == 2);
  CHECK(x.family.at("street_crossing").b == 1);
  CHECK(x.family.at("street_crossing").c == 0);
  CHECK(x.family.at("street_crossing").success_diff.estimate == Approx(0.5));
  CHECK(x.band.at("easy").success == 1);
  CHECK(x.margin_band.at("negative").trials == 2);
  CHECK(b.families == std::vector<std::string>{"street_crossing", "doorway"});
  CHECK(b.bands == std::vector<std::string>{"hard", "easy"});
  // What went wrong.
  REQUIRE(x.collisions.size() == 1);
  CHECK(x.collisions[0].hit_class == "person");
  CHECK(x.collisions[0].was_standing);
  CHECK(planner(b, "ego").timeouts == 1);
  // How it flew, over x's three successes (trials 0, 1, 1): median path ratio 1.1, reversals mean 2/3.
  CHECK(x.flew.n == 3);
  CHECK(x.flew.path_ratio == Approx(1.1));
  CHECK(x.flew.reversals_per_10m_mean == Approx(2.0 / 3.0));
  CHECK(x.flew.reversals_per_10m_max == 1.0);
}

TEST_CASE("leaderboard files name the reference and every group", "[metrics][leaderboard]") {
  const Leaderboard b = make_leaderboard(table(), scenes(), LeaderboardParams());
  const std::string md = leaderboard_markdown(b);
  CHECK(md.find("| 1 | `ego` |") != std::string::npos);
  CHECK(md.find("| 2 | `x` | 75.0 %") != std::string::npos);
  CHECK(md.find("person (standing) 1") != std::string::npos);
  CHECK(md.find("street_crossing") != std::string::npos);
  const std::string csv = leaderboard_csv(b);
  CHECK(csv.find("x,family,street_crossing,2,2,1,") != std::string::npos);
  CHECK(csv.find("x,overall,all,4,3,0.75,") != std::string::npos);
}

TEST_CASE("leaderboard refuses what it cannot pair", "[metrics][leaderboard]") {
  LeaderboardParams params;
  params.reference = "dstar";
  CHECK_THROWS_AS(make_leaderboard(table(), scenes(), params), InputError);
  auto missing = table();
  missing.pop_back();
  CHECK_THROWS_AS(make_leaderboard(missing, scenes(), LeaderboardParams()), InputError);
  auto swept = table();
  swept[0].extra["params"] = {{"robot.v_max", 3}};
  CHECK_THROWS_AS(make_leaderboard(swept, scenes(), LeaderboardParams()), InputError);
}
