// Resource bounds on what a scenario or map file may ask for: each limit of
// common/resource_limits.hpp gives an InputError naming the file, the place
// and the limit, instead of an allocation the size of the request.
#include <catch2/catch.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/resource_limits.hpp"
#include "scenario/moving_ai.hpp"
#include "scenario/scenario_io.hpp"

using namespace ranav;

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string scenario_text(const std::string& bounds, const std::string& obstacles) {
  return R"({"version": 1, "bounds": )" + bounds +
         R"(, "robot": {"start": [0, 0], "goal": [20, 0]}, "obstacles": [)" + obstacles + "]}";
}

const std::string kBounds = R"({"min": [-5, -10], "max": [25, 10]})";

}  // namespace

TEST_CASE("a Moving AI map larger than the grid limit is refused before it is allocated") {
  // 5000 x 5000 = 2.5e7 cells > 2^24; the header alone decides.
  std::istringstream in("type octile\nheight 5000\nwidth 5000\nmap\n");
  CHECK_THROWS_WITH(parse_moving_ai_map(in, "big.map"),
                    Catch::Contains("big.map:3: map of 5000 x 5000 cells exceeds the limit of 16777216"));
  // One side alone beyond the limit fails on its own line.
  std::istringstream wide("type octile\nheight 1\nwidth 20000000\nmap\n");
  CHECK_THROWS_WITH(parse_moving_ai_map(wide, "wide.map"), Catch::Contains("wide.map:3: width 20000000 out of range"));
  // At the limit the header is accepted (the rows are then missing).
  std::istringstream square("type octile\nheight 4096\nwidth 4096\nmap\n");
  CHECK_THROWS_WITH(parse_moving_ai_map(square, "square.map"), Catch::Contains("unexpected end of file: 0 of 4096"));
}

TEST_CASE("scenario bounds beyond the coordinate limit are an error at /bounds") {
  const auto msgs = validate_scenario_text(scenario_text(R"({"min": [-5, -10], "max": [2e5, 10]})", ""), "far.json");
  CHECK_THAT(joined(msgs), Catch::Contains("far.json: /bounds: coordinate 200000 exceeds the limit of +-100000 m"));
  CHECK(validate_scenario_text(scenario_text(R"({"min": [-1e5, -10], "max": [1e5, 10]})", ""), "edge.json").empty());
}

TEST_CASE("a scenario with more obstacles than the limit is refused at /obstacles") {
  const auto& props = scenario_schema().root()["properties"];
  CHECK(props["obstacles"]["maxItems"].get<long long>() == kMaxObstacles);
  std::string obstacles;
  for (long long i = 0; i <= kMaxObstacles; ++i)
    obstacles += std::string(i ? "," : "") + R"({"id": "b)" + std::to_string(i) +
                 R"(", "class": "building", "shape": {"type": "circle", "center": [10, 8], "radius": 0.1}})";
  const auto msgs = validate_scenario_text(scenario_text(kBounds, obstacles), "crowd.json");
  REQUIRE(msgs.size() == 1);
  CHECK_THAT(msgs[0], Catch::Contains("crowd.json: /obstacles:") && Catch::Contains("10000"));
}

TEST_CASE("trials.count is bounded by the trial limit") {
  const auto& count = scenario_schema().root()["properties"]["trials"]["properties"]["count"];
  CHECK(count["maximum"].get<long long>() == kMaxTrials);
  const std::string text = scenario_text(kBounds, "");
  CHECK(validate_scenario_text(text, "t.json", {"trials.count=100000"}).empty());
  CHECK_THAT(joined(validate_scenario_text(text, "t.json", {"trials.count=100001"})),
             Catch::Contains("--set trials.count=100001: /trials/count:") && Catch::Contains("100000"));
}
