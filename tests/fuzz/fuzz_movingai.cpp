// Fuzz target: the Moving AI benchmark formats. Input: a .map, optionally
// followed by "\n%%\n" and a .scen; each is parsed, and when both parse the
// scen's problems are checked against the map.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "scenario/moving_ai.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parts = ranav::fuzz::split_parts(data, size, 2);
  ranav::MovingAiMap map;
  bool have_map = false;
  try {
    std::istringstream in(parts[0]);
    map = ranav::parse_moving_ai_map(in, "fuzz.map");
    have_map = true;
  } catch (const ranav::InputError&) {
  }
  if (parts.size() < 2) return 0;
  try {
    std::istringstream in(parts[1]);
    const ranav::MovingAiScenario scen = ranav::parse_moving_ai_scen(in, "fuzz.scen");
    if (have_map) ranav::check_scen_fits_map(scen, map);
  } catch (const ranav::InputError&) {
  }
  return 0;
}
