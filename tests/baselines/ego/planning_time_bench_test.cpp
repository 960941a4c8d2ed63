// Planning time per call of ranav vs ego on the scenes with people (hidden:
// run with `test_ego "[.bench]"`). Prints the pooled p50/p99 of every call
// and of the calls that planned (above 0.02 ms: the 100 Hz checks that only
// look at the trajectory take about 1 us).
#include <catch2/catch.hpp>

#include <iostream>

#include "scenario/scenario_io.hpp"
#include "sim/trial.hpp"

using namespace ranav;

TEST_CASE("planning time of ranav versus ego", "[.bench]") {
  const int trials = 5;
  for (const char* file : {"sample_standing_person.json", "sample_walkers.json"}) {
    const Scenario s = load_scenario_file(std::string(RANAV_SOURCE_DIR) + "/scenarios/" + file);
    double p50_all[3], p50_plan[3];
    int k = 0;
    for (const std::string planner : {"ego", "ranav-rastar", "ranav"}) {
      std::vector<double> all, planning;
      int success = 0;
      for (int i = 0; i < trials; ++i) {
        const TrialRecord r = run_trial(s, planner, i, TrialOptions());
        success += r.outcome == Outcome::Success;
        for (double ms : r.plan_ms_samples) {
          all.push_back(ms);
          if (ms > 0.02) planning.push_back(ms);
        }
      }
      p50_all[k] = percentile(all, 50);
      p50_plan[k] = percentile(planning, 50);
      std::cout << file << " " << planner << ": success " << success << "/" << trials
                << " | all calls p50 " << p50_all[k] << " p99 " << percentile(all, 99)
                << " max " << percentile(all, 100) << " ms | planning calls (" << planning.size()
                << ") p50 " << p50_plan[k] << " p99 " << percentile(planning, 99) << " ms\n";
      ++k;
    }
    std::cout << file << " ratio ranav/ego: all-call p50 " << p50_all[2] / p50_all[0]
              << ", planning-call p50 " << p50_plan[2] / p50_plan[0] << "\n";
  }
}
