// The rules of a generated scene's `generator` block (docs/suite.md) that the
// schema cannot express.
#pragma once
#include <vector>

#include "scenario/json_schema.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// Appends to `out` every problem of `s.generator` (schema-valid): each
/// measured starter names a sudden_start obstacle of the scene, once; only a
/// static_control scene names a base_family.
void check_generator_block(const Scenario& s, std::vector<SchemaError>& out);

}  // namespace ranav
