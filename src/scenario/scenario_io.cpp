#include "scenario/scenario_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/params.hpp"
#include "ranav/schema_json.hpp"
#include "scenario/json_text.hpp"
#include "scenario/scenario_checks.hpp"

namespace ranav {

using nlohmann::json;

namespace {

/// More messages than this are summarised: one typo can cascade.
constexpr size_t kMaxMessages = 50;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

/// The text with bytes that are not UTF-8 shown as '?', safe to print and to dump.
std::string printable(const std::string& text) {
  std::string out, rest = text;
  for (;;) {
    const size_t bad = find_invalid_utf8(rest);
    if (bad == std::string::npos) return out + rest;
    out += rest.substr(0, bad) + "?";
    rest = rest.substr(bad + 1);
  }
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

Vec2 vec2(const json& j) { return Vec2(j.at(0).get<double>(), j.at(1).get<double>()); }

double number_or(const json& obj, const char* key, double fallback) {
  auto it = obj.find(key);
  return it == obj.end() ? fallback : it->get<double>();
}

/// Loads the scalar fields of a spec block through its ParamTable, so that
/// files and --set see the same ranges as `ranav planners`-style listings.
template <class Spec>
void load_block(Spec& spec, const json& doc, const char* key, const std::vector<std::string>& skip,
                std::vector<std::string>& errors) {
  auto it = doc.find(key);
  if (it == doc.end()) return;
  json scalars = *it;
  for (const auto& k : skip) scalars.erase(k);
  ParamTable t;
  spec.describe(t);
  t.apply(scalars, std::string("/") + key, errors);
}

// The schema has checked the name; anything else reads as unknown.
SemanticClass class_from(const std::string& s) {
  SemanticClass c = SemanticClass::Unknown;
  semantic_class_from_string(s, c);
  return c;
}

Shape shape_from(const json& j) {
  Shape sh;
  const std::string type = j.at("type").get<std::string>();
  if (type == "box") {
    sh.kind = Shape::Kind::Box;
    sh.center = vec2(j.at("center"));
    sh.half_extent = 0.5 * vec2(j.at("size"));
    sh.yaw = deg2rad(number_or(j, "yaw_deg", 0.0));
  } else if (type == "circle") {
    sh.kind = Shape::Kind::Circle;
    sh.center = vec2(j.at("center"));
    sh.radius = j.at("radius").get<double>();
  } else {
    sh.kind = Shape::Kind::Polygon;
    for (const auto& v : j.at("vertices")) sh.vertices.push_back(vec2(v));
    Vec2 c = Vec2::Zero();
    for (const auto& v : sh.vertices) c += v;
    sh.center = c / static_cast<double>(sh.vertices.size());
  }
  return sh;
}

Motion::HeadingMode heading_mode_from(const json& j) {
  const std::string h = j.value("heading", std::string());
  if (h == "toward_robot") return Motion::HeadingMode::TowardRobot;
  if (h == "intercept") return Motion::HeadingMode::Intercept;
  return Motion::HeadingMode::Fixed;
}

/// The behaviour of obstacle `ptr`; a social-force person's parameters are
/// `defaults` with its own `social_force` block applied.
Behaviour behaviour_from(const json& j, const SocialForceParams& defaults, const std::string& ptr,
                         std::vector<std::string>& errors) {
  Behaviour b;
  const std::string type = j.at("type").get<std::string>();
  if (type == "stationary") return b;
  b.kind = type == "dynamic" ? Behaviour::Kind::Dynamic : Behaviour::Kind::SuddenStart;
  Motion& m = b.motion;
  m.model = j.value("motion", std::string("script")) == "social_force" ? Motion::Model::SocialForce
                                                                        : Motion::Model::Script;
  m.social = defaults;
  if (auto sf = j.find("social_force"); sf != j.end()) {
    if (m.model != Motion::Model::SocialForce)
      errors.push_back(ptr + "/social_force: applies only with \"motion\": \"social_force\"");
    ParamTable t;
    m.social.describe(t);
    t.apply(*sf, ptr + "/social_force", errors);
  }
  if (auto w = j.find("waypoints"); w != j.end())
    for (const auto& p : *w) m.waypoints.push_back(vec2(p));
  m.heading_mode = heading_mode_from(j);
  m.heading = deg2rad(number_or(j, "heading_deg", 0.0));
  m.speed = j.at("speed").get<double>();
  m.end = j.value("end", std::string("stop")) == "loop" ? Motion::End::Loop : Motion::End::Stop;
  m.start_delay = number_or(j, "start_delay", 0.0);
  if (auto ts = j.find("triggers"); ts != j.end()) {
    for (const auto& t : *ts) {
      Trigger tr;
      const std::string kind = t.at("type").get<std::string>();
      if (kind == "distance") {
        tr.kind = Trigger::Kind::Distance;
        tr.distance = t.at("distance").get<double>();
      } else if (kind == "time") {
        tr.kind = Trigger::Kind::Time;
        tr.time = t.at("time").get<double>();
      } else {
        tr.kind = Trigger::Kind::LineOfSight;
        tr.max_range = number_or(t, "max_range", tr.max_range);
      }
      b.triggers.push_back(tr);
    }
  }
  return b;
}

Group group_from(const json& j) {
  Group g;
  g.id = j.at("id").get<std::string>();
  for (const auto& m : j.at("members")) g.members.push_back(m.get<std::string>());
  g.starts = j.at("starts").get<int>();
  return g;
}

Randomization randomization_from(const json& j) {
  Randomization r;
  r.obstacle = j.at("obstacle").get<std::string>();
  r.field = j.at("field").get<std::string>();
  if (auto u = j.find("uniform"); u != j.end()) {
    r.dist = Randomization::Dist::Uniform;
    r.a = (*u)[0].get<double>();
    r.b = (*u)[1].get<double>();
  } else if (auto n = j.find("normal"); n != j.end()) {
    r.dist = Randomization::Dist::Normal;
    r.a = (*n)[0].get<double>();
    r.b = (*n)[1].get<double>();
  } else {
    r.dist = Randomization::Dist::Choice;
    for (const auto& c : j.at("choice")) r.choices.push_back(c.get<double>());
  }
  return r;
}

/// Polygons are stored counter-clockwise whatever the file's winding.
void normalise(Scenario& s) {
  for (auto& o : s.obstacles)
    if (o.shape.kind == Shape::Kind::Polygon && signed_area(o.shape.vertices) < 0)
      std::reverse(o.shape.vertices.begin(), o.shape.vertices.end());
}

std::string default_name(const std::string& filename) {
  std::string stem = std::filesystem::path(filename).stem().string();
  return stem.empty() ? "scenario" : printable(stem);
}

/// The whole pipeline; fills `model` when the document is valid.
std::vector<std::string> check_document(const std::string& text, const std::string& filename,
                                        const std::vector<std::string>& sets, Scenario* model) {
  json doc;
  std::string syntax;
  if (!parse_json_text(text, filename, doc, syntax)) return {syntax};

  struct Override {
    std::string text, pointer;
  };
  std::vector<std::string> msgs;
  std::vector<Override> overrides;
  for (const auto& kv : sets) {
    try {
      overrides.push_back({printable(kv), apply_set_at(doc, kv)});
    } catch (const InputError& e) {
      msgs.push_back(e.what());
    }
  }
  // A problem inside what an override set is the override's fault.
  auto source_of = [&](const std::string& ptr) {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it)
      if (ptr == it->pointer || starts_with(ptr, it->pointer + "/")) return "--set " + it->text + ": ";
    return filename + ": ";
  };
  auto add = [&](const std::string& ptr, const std::string& reason) {
    msgs.push_back(source_of(ptr) + pointer_text(ptr) + ": " + reason);
  };
  auto capped = [&]() {
    if (msgs.size() > kMaxMessages) {
      const size_t more = msgs.size() - kMaxMessages;
      msgs.resize(kMaxMessages);
      msgs.push_back(filename + ": ... and " + std::to_string(more) + " more errors");
    }
    return msgs;
  };

  // Each stage assumes the previous ones passed: semantic checks need a
  // schema-valid document, the schema a document of finite numbers.
  const auto non_finite = non_finite_numbers(doc);
  for (const auto& p : non_finite) add(p, "number is not finite (too large for a double?)");
  if (!non_finite.empty()) return capped();
  const auto schema_errors = scenario_schema().validate(doc);
  for (const auto& e : schema_errors) add(e.pointer, e.reason);
  if (!schema_errors.empty() || !msgs.empty()) return capped();

  std::vector<std::string> build_errors;
  Scenario s = scenario_from_json(doc, build_errors);
  for (const auto& e : build_errors) {
    const size_t colon = e.find(": ");
    add(e.substr(0, colon), colon == std::string::npos ? e : e.substr(colon + 2));
  }
  for (const auto& e : check_scenario_semantics(s)) add(e.pointer, e.reason);
  if (!msgs.empty()) return capped();

  if (model) {
    normalise(s);
    if (s.name.empty()) s.name = default_name(filename);
    s.source = std::move(doc);
    *model = std::move(s);
  }
  return {};
}

}  // namespace

const JsonSchema& scenario_schema() {
  static const JsonSchema schema(json::parse(kScenarioSchemaJson));
  return schema;
}

Scenario scenario_from_json(const json& doc, std::vector<std::string>& errors) {
  Scenario s;
  s.version = doc.value("version", 1);
  s.name = doc.value("name", std::string());
  s.description = doc.value("description", std::string());
  if (auto b = doc.find("bounds"); b != doc.end()) {
    s.bounds_min = vec2(b->at("min"));
    s.bounds_max = vec2(b->at("max"));
  }
  s.step_s = number_or(doc, "step_s", s.step_s);
  if (auto r = doc.find("robot"); r != doc.end()) {
    s.robot.start = vec2(r->at("start"));
    s.robot.goal = vec2(r->at("goal"));
    // The preset first, so that the fields written beside it override it (an
    // unknown name is reported by the robot block's table below).
    const auto preset = r->find("reaction");
    if (preset != r->end() && preset->is_string())
      for (const ReactionPreset& p : reaction_presets())
        if (p.name == preset->get<std::string>()) apply_reaction_preset(p.name, s.robot, s.sensor);
  }
  load_block(s.robot, doc, "robot", {"start", "goal"}, errors);
  load_block(s.sensor, doc, "sensor", {}, errors);
  load_block(s.trials, doc, "trials", {}, errors);
  load_block(s.social_force, doc, "social_force", {}, errors);
  if (auto obs = doc.find("obstacles"); obs != doc.end()) {
    for (size_t i = 0; i < obs->size(); ++i) {
      const json& j = (*obs)[i];
      Obstacle o;
      o.id = j.at("id").get<std::string>();
      o.cls = class_from(j.at("class").get<std::string>());
      o.shape = shape_from(j.at("shape"));
      o.height = number_or(j, "height", o.height);
      if (auto b = j.find("behaviour"); b != j.end())
        o.behaviour = behaviour_from(*b, s.social_force, "/obstacles/" + std::to_string(i) + "/behaviour", errors);
      s.obstacles.push_back(std::move(o));
    }
  }
  if (auto rs = doc.find("randomize"); rs != doc.end())
    for (const auto& j : *rs) s.randomize.push_back(randomization_from(j));
  if (auto gs = doc.find("groups"); gs != doc.end())
    for (const auto& j : *gs) s.groups.push_back(group_from(j));
  if (auto p = doc.find("planner"); p != doc.end()) s.planner = *p;
  if (auto g = doc.find("generator"); g != doc.end()) s.generator = *g;
  return s;
}

std::string apply_set_at(json& doc, const std::string& kv) {
  const std::string shown = printable(kv);
  const std::string prefix = "--set " + shown + ": ";
  if (kv.size() > kMaxJsonBytes) throw InputError("--set: value is too large");
  if (find_invalid_utf8(kv) != std::string::npos) throw InputError(prefix + "invalid UTF-8");
  const size_t eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(prefix + "expected KEY=VALUE, e.g. robot.v_max=3");
  const std::string key = kv.substr(0, eq), text = kv.substr(eq + 1);
  if (find_excess_nesting(text) != std::string::npos)
    throw InputError(prefix + "value nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");

  std::vector<std::string> segments;
  for (size_t start = 0;;) {
    const size_t dot = key.find('.', start);
    segments.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const JsonSchema& schema = scenario_schema();
  static const json kAny = true;
  const json* sub = &schema.root();
  json* node = &doc;
  std::string ptr;
  for (const auto& seg : segments) {
    if (seg.empty()) throw InputError(prefix + "empty key segment in '" + key + "'");
    if (node->is_array()) {
      size_t index = node->size();
      const bool numeric = seg.size() < 10 && std::all_of(seg.begin(), seg.end(), [](unsigned char c) { return c >= '0' && c <= '9'; });
      if (numeric) {
        index = std::stoul(seg);
      } else {
        for (size_t i = 0; i < node->size(); ++i)
          if ((*node)[i].is_object() && (*node)[i].value("id", json()) == json(seg)) index = i;
      }
      if (index >= node->size())
        throw InputError(prefix + pointer_text(ptr) + ": no element '" + seg + "' (" +
                         (node->empty() ? std::string("the array is empty")
                                        : "an index 0.." + std::to_string(node->size() - 1) +
                                              " or an obstacle id") +
                         ")");
      ptr += "/" + std::to_string(index);
      node = &(*node)[index];
      const json* items = schema.items_schema(*sub);
      sub = items ? items : &kAny;
      continue;
    }
    if (!node->is_object() && !node->is_null())
      throw InputError(prefix + pointer_text(ptr) + ": is " + std::string(node->type_name()) +
                       ", it has no field '" + seg + "'");
    if (node->is_null()) *node = json::object();
    std::vector<std::string> known;
    bool open = false;
    const json* member = schema.member_schema(*sub, *node, seg, known, &open);
    ptr += "/" + json_pointer_token(seg);
    if (!member) {
      throw InputError(prefix + ptr + ": unknown key" + did_you_mean_hint(seg, known));
    }
    sub = member;
    node = &(*node)[seg];
  }
  try {
    const json probe = json::parse(text);
    static_cast<void>(probe);
  } catch (const json::out_of_range&) {
    throw InputError(prefix + pointer_text(ptr) + ": number is too large for a double");
  } catch (const json::exception&) {
    // Not JSON: parse_set_value keeps it as text.
  }
  *node = parse_set_value(text);
  return ptr;
}

void apply_set(json& doc, const std::string& key_eq_value) { apply_set_at(doc, key_eq_value); }

std::vector<std::string> validate_scenario_text(const std::string& text, const std::string& filename,
                                                const std::vector<std::string>& sets) {
  return check_document(text, filename, sets, nullptr);
}

Scenario parse_scenario(const std::string& text, const std::string& filename,
                        const std::vector<std::string>& sets) {
  Scenario s;
  const auto msgs = check_document(text, filename, sets, &s);
  if (!msgs.empty()) throw InputError(join_lines(msgs));
  return s;
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string data;
  char buf[1 << 16];
  // Read in chunks so that /dev/zero or a huge file costs at most the cap.
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    data.append(buf, static_cast<size_t>(in.gcount()));
    if (data.size() > kMaxJsonBytes)
      throw InputError(path + ": file is too large (more than " + std::to_string(kMaxJsonBytes >> 20) +
                       " MiB)");
  }
  if (in.bad()) throw InputError(path + ": read error");
  return data;
}

Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& sets) {
  return parse_scenario(read_text_file(path), path, sets);
}

std::vector<std::string> validate_scenario_file(const std::string& path,
                                                const std::vector<std::string>& sets) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const InputError& e) {
    return {e.what()};
  }
  return validate_scenario_text(text, path, sets);
}

}  // namespace ranav
