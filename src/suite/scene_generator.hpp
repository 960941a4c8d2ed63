// `ranav generate`'s engine: scene i of a family from (seed, family, i),
// drafted, checked (docs/suite.md, "Checks on every generated scene") and
// redrawn until it passes, with its `generator` block (family, seed, index,
// attempt, parameters, difficulty measures). The empirical measure (blind
// flight) needs the trial loop and is added by the app (add_blind_measure).
#pragma once
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "suite/difficulty.hpp"
#include "suite/family.hpp"

namespace ranav {

/// Drafts tried per scene before the generator gives up.
inline constexpr int kMaxSceneAttempts = 200;

struct GeneratedScene {
  std::string name;                  // <family>_<index, 3 digits>
  nlohmann::ordered_json document;   // the scenario with its generator block
  Scenario scenario;                 // as parsed from the written text
  int attempt = 0;
};

class SceneGenerator {
 public:
  /// Every family with its default parameters.
  SceneGenerator();
  SceneGenerator(const SceneGenerator&) = delete;
  SceneGenerator& operator=(const SceneGenerator&) = delete;

  /// Applies one `FAMILY.key=value`; throws InputError naming it.
  void set(const std::string& family_key_eq_value);
  /// Scene `index` of `family`; throws InputError when the family is unknown
  /// or no draft passes the checks in kMaxSceneAttempts.
  GeneratedScene generate(const std::string& family, uint64_t seed, int index) const;
  /// The parameters of a family as a ParamTable's JSON (static_control: {}).
  nlohmann::json params(const std::string& family) const;
  /// The ParamTable of a drafting family (for listings), or nullptr.
  Family* family(const std::string& name) const;

 private:
  GeneratedScene draft_family(const Family& f, uint64_t seed, int index) const;
  GeneratedScene static_control(uint64_t seed, int index) const;
  std::vector<std::unique_ptr<Family>> families_;
};

/// The scene's name: family and index ("doorway_007").
std::string scene_name(const std::string& family, int index);

/// Sets generator.measures.blind_success (successes / trials of `straight`
/// over the scene's trials with master seed `seed`) and the band.
void add_blind_measure(GeneratedScene& scene, int successes, int trials, uint64_t seed);

/// The scene as the file is written: one top-level key a line, one obstacle
/// or randomize entry a line, ending in a newline.
std::string scene_text(const nlohmann::ordered_json& document);

/// Parses and validates `text` as the scene file `name`.json; throws InputError.
Scenario parse_generated(const std::string& text, const std::string& name);

}  // namespace ranav
