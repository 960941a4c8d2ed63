// Reading scenarios: every shipped file is accepted, every kind of bad input
// is rejected with the right place, --set overrides are applied and checked.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <set>

#include "common/error.hpp"
#include "scenario/json_text.hpp"
#include "scenario/scenario_checks.hpp"
#include "scenario/scenario_io.hpp"

using namespace ranav;
namespace fs = std::filesystem;

namespace {

const std::string kSource = RANAV_SOURCE_DIR;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kSource + "/scenarios"))
    if (e.path().extension() == ".json" && e.path().filename() != "schema.json")
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

const char* kMinimal = R"({
  "version": 1,
  "robot": {"start": [0, 0], "goal": [20, 0]},
  "obstacles": [
    {"id": "p1", "class": "person", "shape": {"type": "circle", "center": [10, 1], "radius": 0.25},
     "behaviour": {"type": "sudden_start", "heading_deg": -90, "speed": 1.2,
                   "triggers": [{"type": "distance", "distance": 4}, {"type": "line_of_sight"}]}},
    {"id": "w", "class": "wall", "shape": {"type": "polygon", "vertices": [[0, 4], [4, 4], [4, 2], [0, 2]]}},
    {"id": "b", "class": "building", "shape": {"type": "box", "center": [5, -3], "size": [4, 2], "yaw_deg": 90}}
  ]
})";

}  // namespace

TEST_CASE("every shipped scenario is valid", "[scenario]") {
  const auto files = shipped_scenarios();
  REQUIRE(files.size() >= 4);
  for (const auto& f : files) {
    INFO(f);
    CHECK(joined(validate_scenario_file(f)) == "");
    const Scenario s = load_scenario_file(f);
    CHECK(s.name == fs::path(f).stem().string());
  }
}

TEST_CASE("the samples cover every behaviour, trigger, end and distribution", "[scenario]") {
  std::set<std::string> seen;
  for (const auto& f : shipped_scenarios()) {
    const Scenario s = load_scenario_file(f);
    for (const auto& o : s.obstacles) {
      const auto& b = o.behaviour;
      seen.insert("class:" + std::string(to_string(o.cls)));
      seen.insert("shape:" + std::to_string(static_cast<int>(o.shape.kind)));
      seen.insert("behaviour:" + std::to_string(static_cast<int>(b.kind)));
      for (const auto& t : b.triggers) seen.insert("trigger:" + std::to_string(static_cast<int>(t.kind)));
      if (b.kind != Behaviour::Kind::Stationary) {
        seen.insert(b.motion.waypoints.empty() ? "heading" : "waypoints");
        if (!b.motion.waypoints.empty())
          seen.insert(b.motion.end == Motion::End::Loop ? "loop" : "stop");
      }
    }
    for (const auto& r : s.randomize) {
      seen.insert("dist:" + std::to_string(static_cast<int>(r.dist)));
      seen.insert("field:" + r.field);
    }
  }
  for (const char* want :
       {"class:building", "class:wall", "class:tree", "class:vehicle", "class:person", "class:unknown",
        "shape:0", "shape:1", "shape:2", "behaviour:0", "behaviour:1", "behaviour:2", "trigger:0",
        "trigger:1", "trigger:2", "heading", "waypoints", "loop", "stop", "dist:0", "dist:1", "dist:2",
        "field:trigger_distance", "field:trigger_time", "field:speed", "field:heading_deg",
        "field:heading_jitter_deg", "field:start_delay", "field:position_jitter"}) {
    INFO(want);
    CHECK(seen.count(want) == 1);
  }
}

TEST_CASE("the standing-person sample stands 0.5 m beside the line with a ~4 m trigger", "[scenario]") {
  const Scenario s = load_scenario_file(kSource + "/scenarios/sample_standing_person.json");
  const Obstacle& p = s.obstacles.at(0);
  CHECK(p.cls == SemanticClass::Person);
  CHECK(p.behaviour.kind == Behaviour::Kind::SuddenStart);
  const Vec2 d = (s.robot.goal - s.robot.start).normalized();
  CHECK(std::abs(cross2(d, p.shape.center - s.robot.start)) == Approx(0.5));
  REQUIRE(p.behaviour.triggers.size() == 1);
  CHECK(p.behaviour.triggers[0].kind == Trigger::Kind::Distance);
  CHECK(p.behaviour.triggers[0].distance == Approx(4.0));
  // Walking across the line: the heading points from its side to the other.
  CHECK(unit(p.behaviour.motion.heading).dot(Vec2(-d.y(), d.x())) < -0.9);
}

TEST_CASE("bad input is rejected with the right place", "[scenario]") {
  struct Case {
    const char* file;
    std::vector<std::string> sets;
    const char* expected;  // substring of the messages
  };
  const std::vector<Case> cases = {
      {"syntax_error.json", {}, "syntax_error.json:3:34: syntax error"},
      {"trailing_garbage.json", {}, "trailing_garbage.json:5:1: syntax error"},
      {"empty.json", {}, "empty.json:1:1: the file is empty"},
      {"whitespace_only.json", {}, "whitespace_only.json:3:1: syntax error"},
      {"binary.json", {}, "binary.json:1:1: invalid UTF-8 (byte 0x89)"},
      {"control_bytes.json", {}, "control_bytes.json:1:1: control character 0x00"},
      {"deep_nesting.json", {}, "deep_nesting.json:1:65: nesting deeper than 64 levels"},
      {"inf_number.json", {}, "inf_number.json: /robot/v_max: number is too large for a double"},
      {"nan.json", {}, "nan.json:4:56: syntax error"},
      {"invalid_utf8.json", {}, "invalid_utf8.json:3:15: invalid UTF-8 (byte 0xE9)"},
      {"not_an_object.json", {}, "not_an_object.json: /: expected an object, got array"},
      {"wrong_version.json", {}, "wrong_version.json: /version: expected 1, got 2"},
      {"wrong_type.json", {}, "wrong_type.json: /robot/v_max: expected a number, got string"},
      {"out_of_range.json", {}, "out_of_range.json: /sensor/fov_deg: 400 is out of range [1, 360]"},
      {"negative_radius.json", {}, "/robot/radius: -0.1 is out of range [0.01, 10]"},
      {"missing_field.json", {}, "missing_field.json: /robot: missing required field 'goal'"},
      {"unknown_key.json", {}, "unknown_key.json: /robot/v_maxx: unknown key (did you mean 'v_max'?)"},
      {"duplicate_key.json", {}, "duplicate_key.json: /robot/v_max: duplicate key"},
      {"bad_enum.json", {}, "/obstacles/0/class: 'persn' is not one of building, wall, tree, vehicle, person, unknown (did you mean 'person'?)"},
      {"bad_shape_type.json", {}, "/obstacles/0/shape/type: 'boxx' is not one of box, circle, polygon (did you mean 'box'?)"},
      {"trigger_missing_distance.json", {}, "/obstacles/0/behaviour/triggers/0: missing required field 'distance'"},
      {"heading_and_waypoints.json", {}, "/obstacles/0/behaviour: has more than one of 'waypoints', 'heading_deg'"},
      {"sudden_start_no_triggers.json", {}, "/obstacles/0/behaviour/triggers: expected at least 1 item, got 0"},
      {"static_dynamic.json", {}, "/obstacles/0/behaviour/type: buildings, walls and trees are static"},
      {"duplicate_id.json", {}, "/obstacles/1/id: duplicate id 'p1'"},
      {"nonconvex_polygon.json", {}, "/obstacles/0/shape/vertices: the polygon is not convex"},
      {"randomize_missing_obstacle.json", {}, "/randomize/0/obstacle: no obstacle has id 'p2' (did you mean 'p1'?)"},
      {"randomize_field_not_applicable.json", {}, "/randomize/0/field: 'trigger_distance' does not apply"},
      {"randomize_no_distribution.json", {}, "/randomize/0: needs exactly one of 'uniform', 'normal', 'choice'"},
      {"randomize_uniform_reversed.json", {}, "/randomize/0/uniform: low 2 is above high 1"},
      {"start_outside_bounds.json", {}, "/robot/start: [-6, 0] is not inside the bounds"},
      {"bounds_inverted.json", {}, "/bounds: min [5, -5] must be below max [-5, 5]"},
      {"goal_inside_obstacle.json", {}, "/robot/goal: the robot (radius 0.2) at [20, 0] overlaps obstacle 'house'"},
      {"unknown_key.json", {"robot.v_maxx=3"}, "--set robot.v_maxx=3: /robot/v_maxx: unknown key (did you mean 'v_max'?)"},
      {"group_unknown_member.json", {}, "group_unknown_member.json: /groups/0/members/1: no obstacle has id 'p3' (did you mean 'p1' or 'p2'?)"},
      {"group_starts_too_many.json", {}, "/groups/0/starts: starts 3 is more than the group's 2 members"},
      {"group_member_twice.json", {}, "/groups/1/members/0: 'p1' is already a member at /groups/0/members/0"},
      {"group_member_not_sudden.json", {}, "/groups/0/members/0: 'p1' is not a sudden_start obstacle"},
      {"social_force_out_of_range.json", {}, "/obstacles/0/behaviour/social_force/relaxation_time: 0 is out of range [0.05, 10]"},
      {"social_force_unknown_key.json", {}, "/social_force/interaction_rnge: unknown key (did you mean 'interaction_range'?)"},
      {"social_force_not_person.json", {}, "/obstacles/0/behaviour/motion: 'social_force' needs a person with a circle shape"},
      {"social_force_without_motion.json", {}, "/obstacles/0/behaviour/social_force: applies only with \"motion\": \"social_force\""},
      {"heading_mode_unknown.json", {}, "/obstacles/0/behaviour/heading: 'towards_robot' is not one of toward_robot, intercept (did you mean 'toward_robot'?)"},
      {"social_force_unknown_key.json", {"social_force.body_forse=1"}, "--set social_force.body_forse=1: /social_force/body_forse: unknown key (did you mean 'body_force'?)"},
      {"group_starts_too_many.json", {"groups.0.starts=-1"}, "--set groups.0.starts=-1: /groups/0/starts: -1 is out of range [0, 10000]"},
  };
  for (const auto& c : cases) {
    const std::string path = kSource + "/tests/scenario/bad/" + c.file;
    INFO(c.file);
    const std::string msgs = joined(validate_scenario_file(path, c.sets));
    CHECK_THAT(msgs, Catch::Contains(c.expected));
    CHECK_THROWS_AS(load_scenario_file(path, c.sets), InputError);
  }
}

TEST_CASE("bad --set overrides are reported as the override's fault", "[scenario][set]") {
  const std::string f = kSource + "/scenarios/sample_standing_person.json";
  struct Case {
    std::string set, expected;
  };
  const std::vector<Case> cases = {
      {"robot.v_maxx=3", "--set robot.v_maxx=3: /robot/v_maxx: unknown key (did you mean 'v_max'?)"},
      {"robot.v_max=-3", "--set robot.v_max=-3: /robot/v_max: -3 is out of range [0.01, 50]"},
      {"robot.v_max=fast", "--set robot.v_max=fast: /robot/v_max: expected a number, got string"},
      {"robbot.v_max=3", "--set robbot.v_max=3: /robbot: unknown key (did you mean 'robot'?)"},
      {"robot.v_max", "--set robot.v_max: expected KEY=VALUE"},
      {"robot..v_max=1", "--set robot..v_max=1: empty key segment"},
      {"robot.v_max.x=1", "--set robot.v_max.x=1: /robot/v_max: is number, it has no field 'x'"},
      {"obstacles.nobody.speed=1", "--set obstacles.nobody.speed=1: /obstacles: no element 'nobody'"},
      {"obstacles.7.id=x", "--set obstacles.7.id=x: /obstacles: no element '7'"},
      {"obstacles.standing_person.behaviour.sped=1",
       "/obstacles/0/behaviour/sped: unknown key (did you mean 'speed'?)"},
      {"obstacles.tree_1.behaviour.type=dynamic",
       "--set obstacles.tree_1.behaviour.type=dynamic: /obstacles/1/behaviour/type: buildings, walls and trees are static"},
      {"robot.v_max=1e400", "--set robot.v_max=1e400: /robot/v_max: number is too large for a double"},
      {"trials.count=2.5", "--set trials.count=2.5: /trials/count: expected an integer, got 2.5"},
      {"sensor.fov_deg=[[[[1]]]]", "--set sensor.fov_deg=[[[[1]]]]: /sensor/fov_deg: expected a number, got array"},
      {"sensor.range=" + std::string(100, '[') + std::string(100, ']'), "value nests deeper than 64 levels"},
      {"name=\xff", "invalid UTF-8"},
  };
  for (const auto& c : cases) {
    INFO(c.set);
    CHECK_THAT(joined(validate_scenario_file(f, {c.set})), Catch::Contains(c.expected));
  }
}

TEST_CASE("the --set overrides are applied and validated like the file", "[scenario][set]") {
  const std::string f = kSource + "/scenarios/sample_standing_person.json";
  const Scenario s = load_scenario_file(
      f, {"robot.v_max=3", "robot.start=[1,0]", "sensor.range_noise=0", "trials.count=40",
          "obstacles.standing_person.behaviour.speed=1.5", "obstacles.0.behaviour.triggers.0.distance=6",
          "planner.ra_nav.lambda=2", "name=renamed"});
  CHECK(s.robot.v_max == 3.0);
  CHECK(s.robot.start == Vec2(1, 0));
  CHECK(s.trials.count == 40);
  CHECK(s.obstacles[0].behaviour.motion.speed == 1.5);
  CHECK(s.obstacles[0].behaviour.triggers[0].distance == 6.0);
  CHECK(s.planner["ra_nav"]["lambda"] == 2);
  CHECK(s.name == "renamed");
  CHECK(s.source["robot"]["v_max"] == 3);  // provenance holds the resolved document
  // An integer may be written as an integral float, as JSON Schema allows.
  const Scenario integral = load_scenario_file(f, {"trials.count=40.0", "trials.max_steps=1e5", "version=1.0"});
  CHECK(integral.trials.count == 40);
  CHECK(integral.trials.max_steps == 100000);
  CHECK_THAT(joined(validate_scenario_file(f, {"trials.count=40.5"})),
             Catch::Contains("/trials/count: expected an integer, got 40.5"));
  // Later overrides win.
  CHECK(load_scenario_file(f, {"robot.v_max=3", "robot.v_max=1"}).robot.v_max == 1.0);

  nlohmann::json doc = {{"robot", {{"start", {0, 0}}}}};
  apply_set(doc, "sensor.rate_hz=20");
  CHECK(doc["sensor"]["rate_hz"] == 20);
  CHECK_THROWS_WITH(apply_set(doc, "sensor.rate=20"),
                    "--set sensor.rate=20: /sensor/rate: unknown key (did you mean 'range' or 'rate_hz'?)");
}

TEST_CASE("the model is read with units converted and defaults filled", "[scenario]") {
  const Scenario s = parse_scenario(kMinimal, "some/dir/minimal.json");
  CHECK(s.name == "minimal");
  CHECK(s.step_s == 0.01);
  CHECK(s.bounds_min == Vec2(-50, -50));
  CHECK(s.robot.v_max == 2.0);
  CHECK(s.sensor.resolution_deg == 0.5);
  CHECK(s.trials.timeout_s == 60.0);
  REQUIRE(s.obstacles.size() == 3);
  const auto& p = s.obstacles[0];
  CHECK(p.behaviour.motion.heading == Approx(-kPi / 2));
  CHECK(p.behaviour.motion.end == Motion::End::Stop);
  CHECK(p.behaviour.triggers[1].kind == Trigger::Kind::LineOfSight);
  CHECK(p.behaviour.triggers[1].max_range == Trigger{}.max_range);
  CHECK(p.height == 1.0);
  const auto& w = s.obstacles[1];  // written clockwise, stored counter-clockwise
  CHECK(w.shape.center == Vec2(2, 3));
  CHECK(cross2(w.shape.vertices[1] - w.shape.vertices[0], w.shape.vertices[2] - w.shape.vertices[1]) > 0);
  const auto& b = s.obstacles[2];
  CHECK(b.shape.half_extent == Vec2(2, 1));
  CHECK(b.shape.yaw == Approx(kPi / 2));
  CHECK(b.behaviour.kind == Behaviour::Kind::Stationary);
}

TEST_CASE("robot, sensor and trials ranges are the same in the schema and in describe()", "[scenario]") {
  const auto& props = scenario_schema().root()["properties"];
  auto compare = [&](const char* block, auto spec) {
    ParamTable t;
    spec.describe(t);
    const auto& p = props[block]["properties"];
    for (const auto& e : t.entries()) {
      INFO(block << "." << e.key);
      REQUIRE(p.contains(e.key));
      if (e.kind == ParamInfo::Kind::String) {
        CHECK(p[e.key]["enum"] == nlohmann::json(e.choices));
      } else if (e.kind == ParamInfo::Kind::Bool) {
        CHECK(p[e.key]["type"] == "boolean");
      } else {
        CHECK(p[e.key]["minimum"].get<double>() == e.lo);
        CHECK(p[e.key]["maximum"].get<double>() == e.hi);
      }
      CHECK(p[e.key]["default"] == e.default_value);
      CHECK(p[e.key]["description"] == e.doc);
    }
  };
  compare("robot", RobotSpec{});
  compare("sensor", SensorSpec{});
  compare("trials", TrialSpec{});
  // The social-force block (a definition shared by the top level and each behaviour).
  const auto& sf = scenario_schema().root()["definitions"]["social_force"]["properties"];
  ParamTable t;
  SocialForceParams params;
  params.describe(t);
  REQUIRE(sf.size() == t.entries().size());
  for (const auto& e : t.entries()) {
    INFO("social_force." << e.key);
    REQUIRE(sf.contains(e.key));
    CHECK(sf[e.key]["default"] == e.default_value);
    CHECK(sf[e.key]["description"] == e.doc);
    if (e.kind == ParamInfo::Kind::Bool) continue;
    CHECK(sf[e.key]["minimum"].get<double>() == e.lo);
    CHECK(sf[e.key]["maximum"].get<double>() == e.hi);
  }
  CHECK(props["step_s"]["default"].get<double>() == Scenario{}.step_s);
}

TEST_CASE("huge and pathological text is refused without parsing it", "[scenario]") {
  const std::string huge(kMaxJsonBytes + 1, ' ');
  CHECK_THAT(joined(validate_scenario_text(huge, "huge.json")), Catch::Contains("huge.json: file is too large"));
  const std::string deep = std::string(100000, '{');
  CHECK_THAT(joined(validate_scenario_text(deep, "d.json")), Catch::Contains("d.json:1:65: nesting deeper"));
  // Brackets inside strings do not count as nesting.
  CHECK(find_excess_nesting("{\"a\": \"" + std::string(1000, '[') + "\"}") == std::string::npos);
  // Overlong encodings and surrogates are not UTF-8.
  CHECK(find_invalid_utf8("\xC0\xAF") == 0);
  CHECK(find_invalid_utf8("ab\xED\xA0\x80") == 2);
  CHECK(find_invalid_utf8("caf\xC3\xA9 \xF0\x9F\x9A\x81") == std::string::npos);
  CHECK(line_col("ab\ncd\xC3\xA9x", 7) == "2:4");  // the x, after a 2-byte é
}

TEST_CASE("the annotated example of docs/scenario-format.md is a valid scenario", "[scenario]") {
  std::ifstream in(kSource + "/docs/scenario-format.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string md = ss.str();
  const size_t begin = md.find("```jsonc\n");
  REQUIRE(begin != std::string::npos);
  const size_t end = md.find("```", begin + 9);
  // Strip the reading notes: whitespace, "//", to the end of the line.
  const std::string example =
      std::regex_replace(md.substr(begin + 9, end - begin - 9), std::regex("[ \t]+//[^\n]*"), "");
  CHECK(joined(validate_scenario_text(example, "docs/scenario-format.md")) == "");
}

TEST_CASE("distance to a footprint: rotated box, polygon of either winding, circle", "[scenario]") {
  Shape box;
  box.kind = Shape::Kind::Box;
  box.center = Vec2(1, 1);
  box.half_extent = Vec2(2, 0.5);
  box.yaw = kPi / 2;  // now 1 wide in x, 4 long in y
  CHECK(distance_to_footprint(box, Vec2(1, 2.9)) == 0.0);
  CHECK(distance_to_footprint(box, Vec2(2.5, 1)) == Approx(1.0));
  CHECK(distance_to_footprint(box, Vec2(1, 4)) == Approx(1.0));
  Shape poly;
  poly.kind = Shape::Kind::Polygon;
  poly.vertices = {Vec2(0, 0), Vec2(0, 2), Vec2(2, 2), Vec2(2, 0)};  // clockwise
  CHECK(distance_to_footprint(poly, Vec2(1, 1)) == 0.0);
  CHECK(distance_to_footprint(poly, Vec2(3, 3)) == Approx(std::sqrt(2.0)));
  std::reverse(poly.vertices.begin(), poly.vertices.end());
  CHECK(distance_to_footprint(poly, Vec2(1, -0.5)) == Approx(0.5));
  Shape c;
  c.center = Vec2(0, 0);
  c.radius = 1;
  CHECK(distance_to_footprint(c, Vec2(3, 0)) == Approx(2.0));
  CHECK(convexity_problem({Vec2(0, 0), Vec2(2, 0), Vec2(0, 2), Vec2(2, 2)}) != "");  // a bow tie
  CHECK(convexity_problem({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(1, 1)}) != "");  // collinear
  CHECK(convexity_problem({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)}) == "");
}

TEST_CASE("thousands of errors are summarised, not all printed", "[scenario]") {
  nlohmann::json doc = nlohmann::json::parse(kMinimal);
  for (int i = 0; i < 2000; ++i)
    doc["randomize"].push_back({{"obstacle", "q" + std::to_string(i)}, {"field", "speed"}, {"uniform", {0, 1}}});
  const auto msgs = validate_scenario_text(doc.dump(), "many.json");
  REQUIRE(msgs.size() == 51);
  CHECK_THAT(msgs.back(), Catch::Contains("many.json: ... and 1950 more errors"));
}

TEST_CASE("social-force parameters: the scenario's block, each person's overrides, and --set on both",
          "[scenario][social_force]") {
  const char* doc = R"({
    "version": 1,
    "robot": {"start": [0, 0], "goal": [20, 0]},
    "social_force": {"interaction_range": 0.3, "avoid_robot": true},
    "obstacles": [
      {"id": "a", "class": "person", "shape": {"type": "circle", "center": [10, 3], "radius": 0.25},
       "behaviour": {"type": "dynamic", "motion": "social_force", "waypoints": [[10, -3]], "speed": 1.3}},
      {"id": "b", "class": "person", "shape": {"type": "circle", "center": [12, 3], "radius": 0.25},
       "behaviour": {"type": "sudden_start", "motion": "social_force", "heading": "intercept", "speed": 1.5,
                     "triggers": [{"type": "distance", "distance": 5}],
                     "social_force": {"avoid_robot": false, "relaxation_time": 0.3}}},
      {"id": "c", "class": "person", "shape": {"type": "circle", "center": [14, 3], "radius": 0.25},
       "behaviour": {"type": "sudden_start", "heading": "toward_robot", "speed": 1.5,
                     "triggers": [{"type": "distance", "distance": 5}]}}
    ]
  })";
  const Scenario s = parse_scenario(doc, "sf.json");
  const SocialForceParams defaults;
  const auto& a = s.obstacles[0].behaviour.motion;
  const auto& b = s.obstacles[1].behaviour.motion;
  const auto& c = s.obstacles[2].behaviour.motion;
  CHECK(a.model == Motion::Model::SocialForce);
  CHECK(a.social.interaction_range == 0.3);
  CHECK(a.social.avoid_robot);
  CHECK(a.social.relaxation_time == defaults.relaxation_time);
  CHECK(b.social.interaction_range == 0.3);  // the scenario's value
  CHECK_FALSE(b.social.avoid_robot);         // its own
  CHECK(b.social.relaxation_time == 0.3);
  CHECK(b.heading_mode == Motion::HeadingMode::Intercept);
  CHECK(c.model == Motion::Model::Script);
  CHECK(c.heading_mode == Motion::HeadingMode::TowardRobot);
  CHECK(c.heading == 0.0);

  const Scenario t = parse_scenario(doc, "sf.json", {"social_force.interaction_range=0.5",
                                                     "obstacles.b.behaviour.social_force.relaxation_time=0.7"});
  CHECK(t.obstacles[0].behaviour.motion.social.interaction_range == 0.5);
  CHECK(t.obstacles[1].behaviour.motion.social.interaction_range == 0.5);
  CHECK(t.obstacles[1].behaviour.motion.social.relaxation_time == 0.7);
  CHECK(t.social_force.interaction_range == 0.5);
}

TEST_CASE("a reaction preset sets the reaction fields, and fields written beside it override it", "[scenario][reaction]") {
  // The default is the quadrotor preset, field for field.
  const ReactionPreset& quad = reaction_presets().at(1);
  REQUIRE(quad.name == "quadrotor");
  const Scenario plain = parse_scenario(kMinimal, "m.json");
  CHECK(plain.robot.reaction == "quadrotor");
  CHECK(plain.sensor.latency_s == quad.sensor_latency_s);
  CHECK(plain.robot.planning_latency_s == quad.planning_latency_s);
  CHECK(plain.robot.actuation_tau_s == quad.actuation_tau_s);
  CHECK(plain.robot.jerk_max == quad.jerk_max);
  CHECK(plain.robot.tracking_noise == 0.0);

  const Scenario ideal = parse_scenario(kMinimal, "m.json", {"robot.reaction=ideal"});
  CHECK(ideal.robot.reaction == "ideal");
  CHECK(ideal.sensor.latency_s == 0.0);
  CHECK(ideal.robot.planning_latency_s == 0.0);
  CHECK(ideal.robot.actuation_tau_s == 0.0);
  CHECK(ideal.robot.jerk_max == 0.0);

  const Scenario q = parse_scenario(kMinimal, "m.json", {"robot.reaction=quadrotor"});
  CHECK(q.robot.reaction == "quadrotor");
  CHECK(q.sensor.latency_s == quad.sensor_latency_s);
  CHECK(q.robot.planning_latency_s == quad.planning_latency_s);
  CHECK(q.robot.actuation_tau_s == quad.actuation_tau_s);
  CHECK(q.robot.jerk_max == quad.jerk_max);

  const Scenario o = parse_scenario(kMinimal, "m.json",
                                    {"robot.reaction=quadrotor", "robot.actuation_tau_s=0.3", "sensor.latency_s=0"});
  CHECK(o.robot.actuation_tau_s == 0.3);
  CHECK(o.sensor.latency_s == 0.0);
  CHECK(o.robot.planning_latency_s == quad.planning_latency_s);

  CHECK(reaction_presets().front().name == "ideal");
  CHECK_THROWS_WITH(parse_scenario(kMinimal, "m.json", {"robot.reaction=fast"}),
                    Catch::Contains("/robot/reaction") && Catch::Contains("quadrotor"));
}
