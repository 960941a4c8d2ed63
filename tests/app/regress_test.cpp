// The CI regression command: it fails with a readable per-row diff when a
// success-relevant setting changes the outcome counts, and passes again
// after re-blessing. Runs on a small copy of the baseline's format.
#include <catch2/catch.hpp>

#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav::test;

TEST_CASE("regress fails on a changed success-relevant setting and passes after re-blessing") {
  const fs::path dir = scratch_dir("regress");
  const fs::path baseline = dir / "baseline.json";
  {
    std::ofstream out(baseline);
    out << R"({"scenarios": ["scenarios/sample_walkers.json"], "planners": ["straight", "ego"],
               "trials": 3, "seed": 1, "sets": []})";
  }
  const std::string regress = "regress --jobs 2 --baseline " + baseline.string() + " --out " + (dir / "run").string();
  REQUIRE(run_ranav(regress + " --bless").code == 0);
  const CliResult same = run_ranav(regress);
  INFO(same.output);
  CHECK(same.code == 0);
  CHECK(same.output.find("all 2 rows match") != std::string::npos);

  // A robot at 0.3 m/s cannot reach the goal in the trial's time.
  const std::string change = " --set robot.v_max=0.3";
  const CliResult changed = run_ranav(regress + change);
  INFO(changed.output);
  CHECK(changed.code == 1);
  CHECK(changed.output.find("sample_walkers/") != std::string::npos);
  CHECK(changed.output.find(" -> ") != std::string::npos);
  CHECK(changed.output.find("re-bless with") != std::string::npos);

  REQUIRE(run_ranav(regress + change + " --bless").code == 0);
  const CliResult blessed = run_ranav(regress);
  INFO(blessed.output);
  CHECK(blessed.code == 0);
  CHECK(read_text(baseline).find("robot.v_max=0.3") != std::string::npos);
}

TEST_CASE("regress names a baseline that is not JSON and exits with 2") {
  const fs::path dir = scratch_dir("regress_bad");
  {
    std::ofstream out(dir / "baseline.json");
    out << "{ not json";
  }
  const CliResult r = run_ranav("regress --baseline " + (dir / "baseline.json").string());
  CHECK(r.code == 2);
  CHECK(r.output.find("baseline.json") != std::string::npos);
}
