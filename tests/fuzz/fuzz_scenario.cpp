// Fuzz target: a scenario file with --set overrides, through the whole
// reading pipeline (JSON syntax, overrides, schema, semantic checks), then
// what every trial does with a valid scenario: draw its randomised values
// and build the physics world from it.
//
// Input: scenario JSON text, optionally followed by "\n%%\n" and one --set
// KEY=VALUE per line.
#include <cstddef>
#include <cstdint>

#include "common/error.hpp"
#include "common/params.hpp"
#include "fuzz_input.hpp"
#include "scenario/randomize.hpp"
#include "scenario/scenario_io.hpp"
#include "world/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = ranav::fuzz::split_parts(data, size, 2);
  const std::vector<std::string> sets = parts.size() > 1 ? ranav::fuzz::split_lines(parts[1]) : std::vector<std::string>{};
  for (const auto& kv : sets) ranav::parse_set_value(kv.substr(kv.find('=') + 1));
  ranav::Scenario s;
  try {
    // The pipeline `ranav validate` runs too (validate_scenario_text), once.
    s = ranav::parse_scenario(parts[0], "fuzz.json", sets);
  } catch (const ranav::InputError&) {
    return 0;
  }
  try {
    const ranav::Scenario drawn = ranav::draw_trial(s, 1, 0);
    ranav::World world(drawn);
  } catch (const ranav::InputError&) {
  }
  return 0;
}
