// A family of generated scenes (docs/suite.md): its parameters and how one
// draft of a scene is drawn. The generator (scene_generator.hpp) checks each
// draft and redraws a failed one; `static_control` is made by the generator
// from the other families' checked scenes and has no draft of its own.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "common/rng.hpp"

namespace ranav {

class Family {
 public:
  virtual ~Family() = default;
  /// The family's name, as on the command line and in a scene's `generator.family`.
  virtual std::string name() const = 0;
  /// Every parameter (the common ones included), for --set FAMILY.key=value.
  virtual void describe(ParamTable& t) = 0;
  /// One draft of a scene named `scene_name` from `rng`: a scenario document
  /// without its `generator` block.
  virtual nlohmann::ordered_json draft(RandomStream& rng, const std::string& scene_name) const = 0;
};

/// The name of the family made from the others with nobody moving.
inline constexpr const char* kStaticControl = "static_control";

/// Every family in the suite's order, static_control last.
const std::vector<std::string>& family_names();

/// The families whose geometry static_control reuses, in its order (scene i
/// of static_control is scene i of base_families()[i % size]).
const std::vector<std::string>& base_families();

/// A drafting family with its default parameters, or nullptr for a name
/// that is not one (static_control included).
std::unique_ptr<Family> make_family(const std::string& name);

}  // namespace ranav
