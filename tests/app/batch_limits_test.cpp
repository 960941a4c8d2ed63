// Resource bounds of a batch: the number of --grid points, scenario variants,
// trials and total trials, and the job list a results folder claims for
// merge. Each is an InputError naming the option or file and the limit,
// raised before anything of that size is built.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "app/shard_merge.hpp"
#include "app/trial_args.hpp"
#include "common/error.hpp"
#include "common/resource_limits.hpp"
#include "scenario/scenario_io.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {

std::vector<ScenarioVariant> sample_variants(size_t n, int trials_count) {
  std::vector<ScenarioVariant> out(n);
  for (size_t i = 0; i < n; ++i) {
    out[i].scenario.name = "s" + std::to_string(i);
    out[i].scenario.trials.count = trials_count;
  }
  return out;
}

fs::path folder_with(const std::string& name, const std::string& provenance, const std::string& trials) {
  const fs::path dir = fs::temp_directory_path() / ("ranav_batch_limits_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "provenance.json") << provenance;
  std::ofstream(dir / "trials.jsonl") << trials;
  return dir;
}

}  // namespace

TEST_CASE("a --grid product beyond the variant limit is refused while it is formed") {
  // 5 keys x 10 values = 10^5 parameter sets; the product stops at the fourth key.
  std::vector<std::string> grids;
  for (int k = 0; k < 5; ++k) grids.push_back("planner.ranav.k" + std::to_string(k) + "=0,1,2,3,4,5,6,7,8,9");
  CHECK_THROWS_WITH(grid_product(grids), Catch::Contains("--grid: the product of the value counts up to planner.ranav.k4") &&
                                             Catch::Contains("100000 parameter sets exceed the limit of 10000"));
  grids.pop_back();
  CHECK(grid_product(grids).size() == 10000);
}

TEST_CASE("scenarios x grid points beyond the variant limit are refused before any file is read") {
  const std::vector<nlohmann::json> psets(5001, nlohmann::json::object());
  CHECK_THROWS_WITH(load_variants({"a.json", "b.json"}, {}, psets),
                    Catch::Contains("2 scenarios x 5001 --grid points: 10002 scenario variants exceed the limit of 10000"));
}

TEST_CASE("variants x planners x trials beyond the batch limit are refused") {
  const auto variants = sample_variants(100, 10);
  CHECK_NOTHROW(check_batch_size(variants, 6, -1));
  CHECK_NOTHROW(check_batch_size(variants, 10, 1000));  // exactly 10^6
  CHECK_THROWS_WITH(check_batch_size(variants, 10, 1001),
                    Catch::Contains("100 scenario variants x 10 planners x --trials 1001: 1001000 trials exceed the limit of 1000000"));
  CHECK_THROWS_WITH(check_batch_size(sample_variants(100, 100000), 6, -1),
                    Catch::Contains("x trials.count: 60000000 trials exceed"));
}

TEST_CASE("a --trials beyond the trial limit exits with 2") {
  const std::string cmd = std::string("cd ") + RANAV_SOURCE_DIR + " && " + RANAV_BINARY +
                          " run scenarios/sample_empty.json --planner straight --trials " +
                          std::to_string(kMaxTrials + 1) + " --out " +
                          (fs::temp_directory_path() / "ranav_batch_limits_run").string() + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}

TEST_CASE("merge refuses a results folder whose job list is beyond the limits") {
  const std::string trials_1e9 =
      R"({"config": {"variants": [{"name": "s", "params": {}, "trials": 1000000000}], "planner_names": ["straight"]}, "master_seed": 1})";
  CHECK_THROWS_WITH(read_shards({folder_with("huge", trials_1e9, "").string()}),
                    Catch::Contains("provenance.json: /config/variants/0/trials: 1000000000 trials exceed the limit of 100000"));
  std::string variants;
  for (int i = 0; i < 20; ++i) variants += std::string(i ? "," : "") + R"({"name": "s)" + std::to_string(i) + R"(", "trials": 100000})";
  const std::string many = R"({"config": {"variants": [)" + variants +
                           R"(], "planner_names": ["a"]}, "master_seed": 1})";
  CHECK_THROWS_WITH(read_shards({folder_with("many", many, "").string()}),
                    Catch::Contains("/config/variants x planner_names: 2000000 trials exceed the limit of 1000000"));
  const std::string wrong_type = R"({"config": {"variants": [{"name": 3, "trials": 1}], "planner_names": ["a"]}, "master_seed": 1})";
  CHECK_THROWS_WITH(read_shards({folder_with("type", wrong_type, "").string()}),
                    Catch::Contains("/config/variants/0: expected"));
}
