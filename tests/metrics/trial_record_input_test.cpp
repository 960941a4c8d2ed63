// Records read back from a results folder (merge, --resume) come from files
// anyone can edit: integer fields must be integers that fit, never a cast of
// whatever number is there.
#include <catch2/catch.hpp>

#include "common/error.hpp"
#include "metrics/trial_record.hpp"

using namespace ranav;

TEST_CASE("integer fields of a record read back must be integers in range") {
  TrialRecord r;
  r.scenario = "s";
  r.planner = "p";
  r.trial = 3;
  r.seed = 18446744073709551615ull;
  const nlohmann::json good = to_json(r);
  CHECK(trial_record_from_json(good).seed == r.seed);
  CHECK(trial_record_from_json(good).trial == 3);
  const std::pair<const char*, nlohmann::json> bad[] = {
      {"trial", 1e300}, {"trial", 2.5}, {"trial", 4294967296LL}, {"trial", -2147483649LL},
      {"seed", -1},     {"seed", 1e20}, {"replans", "3"},         {"plan_calls", true}};
  for (const auto& [key, value] : bad) {
    nlohmann::json j = good;
    j[key] = value;
    INFO(key << " = " << value.dump());
    CHECK_THROWS_WITH(trial_record_from_json(j), Catch::StartsWith(std::string("/") + key + ": "));
  }
}
