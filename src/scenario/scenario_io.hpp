// Reading scenarios: JSON text -> checked document (--set applied) ->
// Scenario. Every command that reads a scenario goes through here, so the
// file and its overrides are validated the same way everywhere.
//
// Messages: "FILE:LINE:COL: reason" for JSON syntax, "FILE: /pointer: reason"
// for schema and semantic errors, "--set KEY=VALUE: /pointer: reason" for
// errors in or caused by an override.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/json_schema.hpp"
#include "scenario/scenario.hpp"

namespace ranav {

/// The scenario schema embedded at build time (scenarios/schema.json).
const JsonSchema& scenario_schema();

/// Parses, overrides and validates a scenario; throws InputError with every
/// message, one per line. `filename` names the source in messages and gives
/// the default name (its stem).
Scenario parse_scenario(const std::string& text, const std::string& filename,
                        const std::vector<std::string>& sets = {});

/// Reads `path` (at most kMaxJsonBytes) and parses it as parse_scenario does.
Scenario load_scenario_file(const std::string& path, const std::vector<std::string>& sets = {});

/// Every message parse_scenario would throw; empty when the text is valid.
std::vector<std::string> validate_scenario_text(const std::string& text, const std::string& filename,
                                                const std::vector<std::string>& sets = {});

/// Every message load_scenario_file would throw; empty when the file is valid.
std::vector<std::string> validate_scenario_file(const std::string& path,
                                                const std::vector<std::string>& sets = {});

/// Reads a whole file of at most kMaxJsonBytes; throws InputError naming it.
std::string read_text_file(const std::string& path);

/// Applies one `--set a.b.c=value` override to `doc`: the dotted path walks
/// objects (keys the schema allows there), arrays (an index, or an obstacle
/// id), and creates missing objects; the value is parsed by parse_set_value.
/// Throws InputError "--set a.b.c=value: /a/b/c: reason". Range checks are
/// left to the validation of the whole document.
void apply_set(nlohmann::json& doc, const std::string& key_eq_value);

/// As apply_set, and returns the JSON pointer it set.
std::string apply_set_at(nlohmann::json& doc, const std::string& key_eq_value);

/// The model of a schema-valid document (no semantic checks, vertices as written).
Scenario scenario_from_json(const nlohmann::json& doc, std::vector<std::string>& errors);

}  // namespace ranav
