// Provenance of a results folder: who made it, with what, from what.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace ranav {

/// Version, git revision, compiler and flags, host and CPU, UTC date, the
/// resolved configuration with its hash, and the master seed.
nlohmann::json make_provenance(const nlohmann::json& resolved_config, uint64_t master_seed,
                               const std::string& command_line);

/// FNV-1a hash of a JSON document's canonical dump, as 16 hex digits.
std::string config_hash(const nlohmann::json& config);

}  // namespace ranav
