#include "render/failure_renders.hpp"

#include <chrono>
#include <filesystem>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "render/path_figures.hpp"
#include "render/png.hpp"
#include "render/top_down.hpp"

namespace ranav {

namespace {

/// The variant a record belongs to and its index in the folder.
std::pair<const ResultsVariant*, size_t> variant_of(const ResultsFolder& folder, const TrialRecord& r) {
  const auto it = r.extra.find("params");
  const nlohmann::json params = it == r.extra.end() ? nlohmann::json::object() : *it;
  for (size_t i = 0; i < folder.variants.size(); ++i)
    if (folder.variants[i].scenario.name == r.scenario && folder.variants[i].params == params)
      return {&folder.variants[i], i};
  return {nullptr, 0};
}

}  // namespace

std::string failure_png_name(const ResultsFolder& folder, const TrialRecord& record) {
  const auto [variant, index] = variant_of(folder, record);
  const std::string swept = variant && !variant->params.empty() ? "_v" + std::to_string(index) : "";
  return record.scenario + swept + "_" + record.planner + "_" + std::to_string(record.trial) + "_top.png";
}

FailureRenders render_failures(const ResultsFolder& folder, const std::string& out_dir, const RenderParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  FailureRenders out;
  ensure_directory(out_dir);
  for (const TrialRecord& r : folder.records) {
    if (r.outcome == Outcome::Success) continue;
    const std::string key = r.scenario + ":" + r.planner + ":" + std::to_string(r.trial);
    if (r.outcome == Outcome::Crash) {
      out.skipped.push_back(key);
      continue;
    }
    const ResultsVariant* variant = variant_of(folder, r).first;
    if (!variant)
      throw InputError(folder.dir + "/trials.jsonl: record " + key + " has no scenario in provenance.json");
    // A record written after an exception escaped the trial has no hash to check.
    const TrialRecord* expected = r.trajectory_hash.empty() ? nullptr : &r;
    const TrialTrace trace = resimulate(*variant, folder.master_seed, r.planner, r.trial, params, expected);
    const std::string path = (std::filesystem::path(out_dir) / failure_png_name(folder, r)).string();
    write_png(path, render_top_down_trial(trace, params));
    out.files.push_back(path);
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ranav
