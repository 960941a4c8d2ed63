// Closed-loop unit scenes for the three local planners (ego, ranav-rastar,
// ranav), flown through run_trial.
#include <catch2/catch.hpp>

#include "sim/trial.hpp"
#include "unit_scenes.hpp"

using namespace ranav;

namespace {

TrialRecord fly(const Scenario& s, const std::string& planner) {
  TrialOptions opt;
  return run_trial(s, planner, 0, opt);
}
}  // namespace

TEST_CASE("every local planner flies around a wall, through a gap and past a standing person",
          "[ego][scenes]") {
  const std::vector<Scenario> scenes = {test::wall_scene(), test::gap_scene(),
                                        test::single_object_scene("unit_person", SemanticClass::Person)};
  for (const std::string planner : {"ego", "ranav-rastar", "ranav"}) {
    for (const Scenario& s : scenes) {
      const TrialRecord r = fly(s, planner);
      INFO(s.name << " " << planner << ": " << to_string(r.outcome) << " " << r.message
                  << " flight " << r.flight_s << " s, clearance " << r.min_clearance_m
                  << " m, replans " << r.replans << ", p99 " << r.plan_ms_p99 << " ms");
      CHECK(r.outcome == Outcome::Success);
      WARN(s.name << " " << planner << ": " << to_string(r.outcome) << " flight " << r.flight_s
                  << " clearance " << r.min_clearance_m << " p50 " << r.plan_ms_p50 << " p99 "
                  << r.plan_ms_p99 << " replans " << r.replans << " " << r.message);
    }
  }
}
