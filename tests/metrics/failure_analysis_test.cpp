#include <catch2/catch.hpp>

#include "metrics/failure_analysis.hpp"
#include "tests/support/trial_checks.hpp"

using namespace ranav;
using ranav::test::outcome_record;

namespace {
TrialRecord rec(const std::string& scenario, const std::string& planner, int trial, Outcome o,
                const std::string& id = "", const std::string& cls = "", bool standing = false) {
  TrialRecord r = outcome_record(scenario, planner, trial, o);
  r.collided_with = id;
  r.collided_class = cls;
  r.collided_was_standing = standing;
  return r;
}
}  // namespace

TEST_CASE("failure analysis counts collisions by class and standing, with the trial ids, per scene and planner",
          "[metrics][failure_analysis]") {
  const std::vector<TrialRecord> rs = {
      rec("s1", "ego", 3, Outcome::Collision, "ped_hidden", "person", true),
      rec("s1", "ego", 0, Outcome::Collision, "ped_hidden", "person", true),
      rec("s1", "ego", 1, Outcome::Collision, "ped_crossing", "person", false),
      rec("s1", "ego", 2, Outcome::Success),
      rec("s1", "ego", 4, Outcome::Collision, "car_1", "vehicle"),
      rec("s1", "ego", 5, Outcome::Timeout),
      rec("s1", "ego", 7, Outcome::Collision, "ped_crossing", "person", true),
      rec("s1", "ranav", 0, Outcome::Success),
      rec("s2", "ego", 0, Outcome::Error),
      rec("s2", "ego", 1, Outcome::Failure),
  };
  const auto rows = analyse_failures(rs);
  REQUIRE(rows.size() == 3);
  const FailureAnalysisRow& e = rows[0];
  CHECK(e.scenario == "s1");
  CHECK(e.planner == "ego");
  CHECK(e.trials == 7);
  CHECK(e.collisions == 5);
  REQUIRE(e.groups.size() == 3);
  // person/standing, person/walking, vehicle: classes sorted, standing first.
  CHECK(e.groups[0].hit_class == "person");
  CHECK(e.groups[0].was_standing);
  CHECK(e.groups[0].count == 3);
  CHECK(e.groups[0].trials == std::vector<int>{0, 3, 7});
  CHECK(e.groups[0].obstacles == std::vector<std::string>{"ped_crossing", "ped_hidden"});
  CHECK(e.groups[0].obstacle_counts == std::vector<int>{1, 2});
  CHECK(e.groups[1].hit_class == "person");
  CHECK_FALSE(e.groups[1].was_standing);
  CHECK(e.groups[1].trials == std::vector<int>{1});
  CHECK(e.groups[2].hit_class == "vehicle");
  CHECK(e.groups[2].trials == std::vector<int>{4});
  CHECK(e.timeout_trials == std::vector<int>{5});

  CHECK(rows[1].planner == "ranav");
  CHECK(rows[1].collisions == 0);
  CHECK(rows[1].groups.empty());
  CHECK(rows[2].scenario == "s2");
  CHECK(rows[2].error_trials == std::vector<int>{0});
  CHECK(rows[2].failure_trials == std::vector<int>{1});

  const std::string md = failure_analysis_markdown(rows);
  CHECK(md.find("| s1 | ego | person | yes | 3/7 | ped_crossing (1), ped_hidden (2) | 0, 3, 7 |") != std::string::npos);
  CHECK(md.find("| s1 | ego | vehicle | no | 1/7 | car_1 (1) | 4 |") != std::string::npos);
  CHECK(md.find("| s1 | ranav | (none) | - | 0/1 | - | - |") != std::string::npos);
  CHECK(md.find("| s1 | ego | 5 | - | - |") != std::string::npos);
  CHECK(md.find("| s2 | ego | - | 1 | 0 |") != std::string::npos);
}

TEST_CASE("failure analysis keeps parameter sets apart and names a bounds hit", "[metrics][failure_analysis]") {
  TrialRecord a = rec("s", "p", 0, Outcome::Collision, "bounds", "");
  TrialRecord b = rec("s", "p", 0, Outcome::Collision, "tree_1", "tree");
  a.extra["params"] = {{"lambda", 1}};
  b.extra["params"] = {{"lambda", 2}};
  const auto rows = analyse_failures({b, a});
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].params["lambda"] == 1);
  REQUIRE(rows[0].groups.size() == 1);
  CHECK(rows[0].groups[0].hit_class == "bounds");
  CHECK(rows[1].groups[0].hit_class == "tree");
  CHECK(failure_analysis_markdown(rows).find("p (lambda=2)") != std::string::npos);
}
