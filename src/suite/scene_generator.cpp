#include "suite/scene_generator.hpp"

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"
#include "scenario/scenario_io.hpp"
#include "suite/scene_checks.hpp"

namespace ranav {

using ojson = nlohmann::ordered_json;

std::string scene_name(const std::string& family, int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d", index);
  return family + "_" + buf;
}

std::string scene_text(const ojson& doc) {
  std::string out = "{\n";
  size_t k = 0;
  for (auto it = doc.begin(); it != doc.end(); ++it, ++k) {
    out += "  " + ojson(it.key()).dump() + ": ";
    if (it.value().is_array() && !it.value().empty() && it.value().front().is_object()) {
      out += "[\n";
      for (size_t i = 0; i < it.value().size(); ++i)
        out += "    " + it.value()[i].dump() + (i + 1 < it.value().size() ? ",\n" : "\n");
      out += "  ]";
    } else if (it.value().is_object() && it.key() == "generator") {
      // Pretty-printed, indented under its key.
      for (const char c : it.value().dump(2)) {
        out += c;
        if (c == '\n') out += "  ";
      }
    } else {
      out += it.value().dump();
    }
    out += k + 1 < doc.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

Scenario parse_generated(const std::string& text, const std::string& name) {
  return parse_scenario(text, name + ".json");
}

SceneGenerator::SceneGenerator() {
  for (const auto& n : base_families())
    if (auto f = make_family(n)) families_.push_back(std::move(f));
}

Family* SceneGenerator::family(const std::string& name) const {
  for (const auto& f : families_)
    if (f->name() == name) return f.get();
  return nullptr;
}

nlohmann::json SceneGenerator::params(const std::string& name) const {
  Family* f = family(name);
  if (!f) return nlohmann::json::object();
  ParamTable t;
  f->describe(t);
  return t.to_json();
}

void SceneGenerator::set(const std::string& kv) {
  const size_t dot = kv.find('.'), eq = kv.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot > eq)
    throw InputError("--set " + kv + ": expected FAMILY.key=value");
  const std::string name = kv.substr(0, dot);
  Family* f = family(name);
  if (!f) {
    throw InputError("--set " + kv + ": '" + name + "' is not a family with parameters" +
                     did_you_mean_hint(name, family_names()));
  }
  ParamTable t;
  f->describe(t);
  std::vector<std::string> errors;
  t.apply(nlohmann::json{{kv.substr(dot + 1, eq - dot - 1), parse_set_value(kv.substr(eq + 1))}}, "", errors);
  if (!errors.empty()) throw InputError("--set " + kv + ": " + name + errors.front());
}

namespace {

/// "" when `text` parses and validates as the scene `name`, else why not.
std::string validation_failure(const std::string& text, const std::string& name, Scenario& out) {
  try {
    out = parse_generated(text, name);
  } catch (const InputError& e) {
    return std::string("does not validate: ") + e.what();
  }
  return {};
}

/// Runs the checks on a draft and measures it; "" and the filled scene when
/// it passes, else why not. The draft is validated without its generator
/// block first (the block requires the measures, which need the parsed
/// scene), then once more whole.
std::string check_draft(GeneratedScene& scene, double line_clearance) {
  ojson bare = scene.document;
  bare.erase("generator");
  Scenario s;
  if (std::string why = validation_failure(scene_text(bare), scene.name, s); !why.empty()) return why;
  if (std::string why = scene_check_failure(s, line_clearance); !why.empty()) return why;
  const SceneDifficulty d = measure_difficulty(s);
  if (std::string why = trigger_check_failure(d); !why.empty()) return why;
  scene.document["generator"]["measures"] = d.to_json();
  return validation_failure(scene_text(scene.document), scene.name, scene.scenario);
}

double line_clearance_of(const nlohmann::json& params) { return params.value("line_clearance", 0.5); }

}  // namespace

GeneratedScene SceneGenerator::draft_family(const Family& f, uint64_t seed, int index) const {
  const RandomStream scene_stream(seed, f.name(), static_cast<uint64_t>(index), "generate");
  const nlohmann::json prm = params(f.name());
  std::string last;
  for (int attempt = 0; attempt < kMaxSceneAttempts; ++attempt) {
    RandomStream rng = scene_stream.child("attempt " + std::to_string(attempt));
    GeneratedScene scene;
    scene.name = scene_name(f.name(), index);
    scene.attempt = attempt;
    scene.document = f.draft(rng, scene.name);
    scene.document["generator"] = {{"family", f.name()}, {"seed", seed}, {"index", index},
                                   {"attempt", attempt}, {"params", prm}};
    last = check_draft(scene, line_clearance_of(prm));
    if (last.empty()) return scene;
  }
  throw InputError(scene_name(f.name(), index) + ": no draft passed the checks in " +
                   std::to_string(kMaxSceneAttempts) + " attempts; the last: " + last);
}

GeneratedScene SceneGenerator::static_control(uint64_t seed, int index) const {
  const std::string& base_name = base_families()[static_cast<size_t>(index) % base_families().size()];
  GeneratedScene scene = draft_family(*family(base_name), seed, index);
  scene.name = scene_name(kStaticControl, index);
  ojson& doc = scene.document;
  doc["name"] = scene.name;
  doc["description"] = "Generated static_control: the geometry of " + scene_name(base_name, index) +
                       " with every person standing still. See docs/suite.md.";
  for (auto& o : doc["obstacles"]) o.erase("behaviour");
  doc["randomize"] = ojson::array();
  doc.erase("groups");
  ojson gen{{"family", kStaticControl}, {"seed", seed}, {"index", index}, {"attempt", scene.attempt},
            {"base_family", base_name}, {"params", doc["generator"]["params"]}};
  doc["generator"] = gen;
  if (std::string why = check_draft(scene, line_clearance_of(gen["params"])); !why.empty())
    throw InputError(scene.name + ": " + why);
  return scene;
}

GeneratedScene SceneGenerator::generate(const std::string& name, uint64_t seed, int index) const {
  if (name == kStaticControl) return static_control(seed, index);
  if (const Family* f = family(name)) return draft_family(*f, seed, index);
  throw InputError("unknown family '" + name + "'" + did_you_mean_hint(name, family_names()));
}

void add_blind_measure(GeneratedScene& scene, int successes, int trials, uint64_t seed) {
  ojson& m = scene.document["generator"]["measures"];
  const double rate = trials > 0 ? static_cast<double>(successes) / trials : 0.0;
  m["blind_success"] = rate;
  m["blind_trials"] = trials;
  m["blind_seed"] = seed;
  m["band"] = blind_band(rate);
}

}  // namespace ranav
