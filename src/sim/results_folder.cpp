#include "sim/results_folder.hpp"

#include <filesystem>

#include "common/error.hpp"
#include "metrics/results_io.hpp"
#include "scenario/scenario_io.hpp"

namespace ranav {

namespace {

const nlohmann::json& member(const nlohmann::json& j, const std::string& key, const std::string& file,
                             const std::string& pointer) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file + ": " + pointer + "/" + key + ": missing");
  return j.at(key);
}

}  // namespace

ResultsFolder read_results_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  ResultsFolder f;
  f.dir = dir;
  if (!fs::is_directory(dir)) throw InputError(dir + ": not a results folder (no such directory)");
  const std::string prov_path = (fs::path(dir) / "provenance.json").string();
  if (!fs::exists(prov_path)) throw InputError(prov_path + ": missing");
  nlohmann::json prov;
  try {
    prov = nlohmann::json::parse(read_text_file(prov_path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(prov_path + ": not JSON: " + e.what());
  }
  const auto& seed = member(prov, "master_seed", prov_path, "");
  if (!seed.is_number_unsigned()) throw InputError(prov_path + ": /master_seed: expected an unsigned integer");
  f.master_seed = seed.get<uint64_t>();
  const auto& config = member(prov, "config", prov_path, "");
  const auto& scenarios = member(config, "scenarios", prov_path, "/config");
  if (!scenarios.is_array()) throw InputError(prov_path + ": /config/scenarios: expected an array");
  const nlohmann::json* variants = config.contains("variants") ? &config["variants"] : nullptr;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const std::string ptr = "/config/scenarios/" + std::to_string(i);
    const auto& doc = member(scenarios[i], "scenario", prov_path, ptr);
    // The document's name, else the name the run gave it (its file stem).
    std::string name = doc.is_object() ? doc.value("name", std::string()) : std::string();
    if (name.empty() && variants && variants->is_array() && i < variants->size())
      name = (*variants)[i].value("name", std::string());
    if (name.empty()) name = "scenario" + std::to_string(i);
    ResultsVariant v;
    try {
      v.scenario = parse_scenario(doc.dump(), name + ".json");
    } catch (const InputError& e) {
      throw InputError(prov_path + ": " + ptr + "/scenario: " + e.what());
    }
    v.params = scenarios[i].value("params", nlohmann::json::object());
    f.variants.push_back(std::move(v));
  }
  const std::string jsonl = (fs::path(dir) / "trials.jsonl").string();
  if (!fs::exists(jsonl)) throw InputError(jsonl + ": missing");
  f.records = read_trials_jsonl(jsonl, /*tolerate_truncated_tail=*/true);
  return f;
}

}  // namespace ranav
