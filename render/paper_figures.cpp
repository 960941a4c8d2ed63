#include "render/paper_figures.hpp"

#include <chrono>
#include <filesystem>
#include <map>
#include <set>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "render/path_figures.hpp"
#include "render/png.hpp"
#include "render/scene3d.hpp"
#include "render/top_down.hpp"

namespace ranav {

namespace {

namespace fs = std::filesystem;

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The records of `planner` on `variant`, by trial index.
std::map<int, const TrialRecord*> records_by_trial(const ResultsFolder& folder, const ResultsVariant& variant,
                                                   const std::string& planner) {
  std::map<int, const TrialRecord*> out;
  for (const auto& r : folder.records) {
    if (r.scenario != variant.scenario.name || r.planner != planner) continue;
    const auto it = r.extra.find("params");
    const nlohmann::json params = it == r.extra.end() ? nlohmann::json::object() : *it;
    if (params == variant.params) out.emplace(r.trial, &r);
  }
  return out;
}

bool has_both(const ResultsFolder& folder, const ResultsVariant& variant, const PaperFigureSpec& spec) {
  const auto a = records_by_trial(folder, variant, spec.ours), b = records_by_trial(folder, variant, spec.baseline);
  for (const auto& [trial, rec] : a)
    if (b.count(trial)) return true;
  return false;
}

}  // namespace

PaperTrialChoice choose_paper_trial(const ResultsFolder& folder, const ResultsVariant& variant,
                                    const PaperFigureSpec& spec) {
  const auto ours = records_by_trial(folder, variant, spec.ours);
  const auto base = records_by_trial(folder, variant, spec.baseline);
  std::vector<int> common;
  for (const auto& [trial, rec] : ours)
    if (base.count(trial)) common.push_back(trial);  // ascending: std::map order
  if (common.empty())
    throw InputError(folder.dir + "/trials.jsonl: no trial of '" + variant.scenario.name + "' has records of both '" +
                     spec.ours + "' and '" + spec.baseline + "'");
  auto success = [](const TrialRecord* r) { return r->outcome == Outcome::Success; };
  for (int t : common)
    if (success(ours.at(t)) && !success(base.at(t)))
      return {t, "lowest trial where " + spec.ours + " succeeds and " + spec.baseline + " does not"};
  for (int t : common)
    if (success(ours.at(t)) && success(base.at(t))) return {t, "lowest trial where both succeed"};
  return {common.front(), "lowest trial with records of both (neither rule 1 nor 2 applies)"};
}

std::string paper_top_png_name(const std::string& scenario, const PaperFigureSpec& spec) {
  return scenario + "_" + spec.ours + "_vs_" + spec.baseline + "_top.png";
}

std::string paper_3d_png_name(const std::string& scenario, const PaperFigureSpec& spec) {
  return scenario + "_" + spec.ours + "_vs_" + spec.baseline + "_3d.png";
}

PaperFigures write_paper_figures(const ResultsFolder& folder, const std::string& scenario, const std::string& out_dir,
                                 const RenderParams& params, const PaperFigureSpec& spec) {
  const ResultsVariant& variant = find_variant(folder, scenario, nullptr);
  PaperFigures out;
  out.scenario = scenario;
  out.choice = choose_paper_trial(folder, variant, spec);
  std::vector<TrialTrace> traces;
  for (const std::string& planner : {spec.ours, spec.baseline}) {
    const TrialRecord* rec = find_record(folder, variant, planner, out.choice.trial);
    const auto t0 = std::chrono::steady_clock::now();
    traces.push_back(resimulate(variant, folder.master_seed, planner, out.choice.trial, params, rec));
    PaperFigurePlanner p;
    p.planner = planner;
    p.outcome = rec->outcome;
    p.collided_with = rec->collided_with;
    p.flight_s = rec->flight_s;
    p.resimulate_ms = ms_since(t0);
    out.planners.push_back(p);
  }
  const std::vector<const TrialTrace*> both{&traces[0], &traces[1]};
  ensure_directory(out_dir);
  out.top_png = paper_top_png_name(scenario, spec);
  out.overview_png = paper_3d_png_name(scenario, spec);
  {
    const auto t0 = std::chrono::steady_clock::now();
    write_png((fs::path(out_dir) / out.top_png).string(), render_top_down_comparison(both, params));
    out.top_ms = ms_since(t0);
  }
  {
    const auto t0 = std::chrono::steady_clock::now();
    const size_t last = traces[0].frames.empty() ? 0 : traces[0].frames.size() - 1;
    write_png((fs::path(out_dir) / out.overview_png).string(), render_3d(both, last, Camera3D::Overview, params));
    out.overview_ms = ms_since(t0);
  }
  return out;
}

std::vector<PaperFigures> write_all_paper_figures(const ResultsFolder& folder, const std::string& out_dir,
                                                  const RenderParams& params, const PaperFigureSpec& spec) {
  std::vector<PaperFigures> out;
  std::set<std::string> done;
  for (const auto& v : folder.variants)
    if (!done.count(v.scenario.name) && has_both(folder, v, spec)) {
      done.insert(v.scenario.name);
      out.push_back(write_paper_figures(folder, v.scenario.name, out_dir, params, spec));
    }
  if (out.empty())
    throw InputError(folder.dir + "/trials.jsonl: no scenario has records of both '" + spec.ours + "' and '" +
                     spec.baseline + "'");
  return out;
}

}  // namespace ranav
