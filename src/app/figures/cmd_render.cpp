// `ranav render RESULTS_DIR --trial SCENARIO:PLANNER:INDEX [--top] [--3d]
// [--video] [--out DIR]`, `ranav render RESULTS_DIR --charts` and `ranav
// render RESULTS_DIR --paper-figures`: pictures of
// a results folder. Trials are re-simulated from provenance.json (resolved
// scenarios, master seed); the re-simulated trajectory_hash must equal the
// record's.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "app/cli.hpp"
#include "app/module_commands.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "metrics/summary.hpp"
#include "render/charts.hpp"
#include "render/paper_figures.hpp"
#include "render/png.hpp"
#include "render/results_folder.hpp"
#include "render/scene3d.hpp"
#include "render/top_down.hpp"
#include "render/video.hpp"

namespace ranav {

namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string dir;
  std::vector<std::string> trials;
  bool top = false, three_d = false, video = false, charts = false, trace = false, png_frames = false;
  bool paper_figures = false, video_3d = false;
  std::string compare;
  std::string params;
  double time = -1.0;
  std::vector<std::string> render_sets;
  std::string out;
};

class Stopwatch {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

void write_png(const std::string& path, const cv::Mat& img, const Stopwatch& sw) {
  ranav::write_png(path, img);
  std::cout << "wrote " << path << " (" << static_cast<long>(sw.ms()) << " ms)\n";
}

RenderParams render_params(const std::vector<std::string>& sets) {
  RenderParams p;
  nlohmann::json obj = nlohmann::json::object();
  for (const auto& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--render-set " + s + ": expected KEY=VALUE");
    obj[s.substr(0, eq)] = parse_set_value(s.substr(eq + 1));
  }
  load_params(p, obj, "", "--render-set");
  return p;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

void render_charts(const ResultsFolder& folder, const std::string& out, const RenderParams& params) {
  std::vector<TrialRecord> records = folder.records;
  const auto rows = summarize(records);
  {
    Stopwatch sw;
    write_png((fs::path(out) / "success_rate.png").string(), chart_success_rates(rows, params), sw);
  }
  {
    Stopwatch sw;
    write_png((fs::path(out) / "plan_time.png").string(), chart_plan_times(records, params), sw);
  }
  const auto keys = swept_keys(rows);
  std::set<std::pair<std::string, std::string>> groups;
  for (const auto& r : rows) groups.insert({r.scenario, r.planner});
  for (size_t a = 0; a < keys.size(); ++a)
    for (size_t b = a + 1; b < keys.size(); ++b)
      for (const auto& [sc, pl] : groups) {
        Stopwatch sw;
        const std::string name = "sweep_" + sc + "_" + pl + "_" + keys[a] + "_" + keys[b] + ".png";
        write_png((fs::path(out) / name).string(), chart_sweep_heatmap(rows, sc, pl, keys[a], keys[b], params), sw);
      }
}

void render_trial(const ResultsFolder& folder, const TrialKey& key, const RenderArgs& args,
                  const RenderParams& params) {
  nlohmann::json params_json;
  if (!args.params.empty()) {
    try {
      params_json = nlohmann::json::parse(args.params);
    } catch (const nlohmann::json::exception& e) {
      throw InputError("--params " + args.params + ": not JSON: " + e.what());
    }
  }
  const ResultsVariant& v = find_variant(folder, key.scenario, args.params.empty() ? nullptr : &params_json);
  const TrialRecord* rec = find_record(folder, v, key.planner, key.index);
  if (!rec)
    throw InputError(folder.dir + "/trials.jsonl: no record of " + key.scenario + ":" + key.planner + ":" +
                     std::to_string(key.index));
  Stopwatch sim;
  const TrialTrace trace = resimulate(v, folder.master_seed, key.planner, key.index, params, rec);
  std::cout << "re-simulated " << key.scenario << ":" << key.planner << ":" << key.index << " ("
            << to_string(rec->outcome) << ", trajectory_hash " << rec->trajectory_hash << " matches, "
            << static_cast<long>(sim.ms()) << " ms)\n";
  const std::string stem =
      (fs::path(args.out) / (key.scenario + "_" + key.planner + "_" + std::to_string(key.index))).string();
  const size_t frame = args.time >= 0.0 ? trace.frame_at(args.time) : trace.frames.size() - 1;
  const bool none = !args.top && !args.three_d && !args.video && !args.video_3d && !args.trace;
  if (args.top || none) {
    Stopwatch a;
    write_png(stem + "_top.png", render_top_down_trial(trace, params), a);
    Stopwatch b;
    write_png(stem + "_top_frame.png", render_top_down_frame(trace, frame, params), b);
  }
  if (args.three_d) {
    auto ctx = make_offscreen_gl_context(params.width_3d, params.height_3d);
    Stopwatch a;
    write_png(stem + "_3d_overview.png", render_3d(*ctx, {&trace}, frame, Camera3D::Overview, params), a);
    Stopwatch b;
    write_png(stem + "_3d_chase.png", render_3d(*ctx, {&trace}, frame, Camera3D::Chase, params), b);
  }
  if (args.video || args.video_3d) {
    Stopwatch sw;
    const bool with_3d = args.video_3d || args.three_d;
    const VideoResult vr = write_trial_video(trace, stem + (with_3d ? "_top_3d" : "_top"), params,
                                             with_3d ? VideoLayout::TopDownAnd3D : VideoLayout::TopDown,
                                             args.png_frames);
    std::cout << "wrote " << vr.path << " (" << vr.frames << " frames" << (vr.png_sequence ? ", PNG sequence" : "")
              << ", " << static_cast<long>(sw.ms()) << " ms)\n";
  }
  if (args.trace) {
    write_file_atomic(stem + "_trace.jsonl", trace_to_jsonl(trace));
    std::cout << "wrote " << stem << "_trace.jsonl (" << trace.frames.size() << " frames)\n";
  }
  const auto others = split_commas(args.compare);
  if (!others.empty()) {
    std::vector<TrialTrace> extra;
    for (const auto& p : others) {
      if (p == key.planner) continue;
      extra.push_back(resimulate(v, folder.master_seed, p, key.index, params, find_record(folder, v, p, key.index)));
    }
    std::vector<const TrialTrace*> all{&trace};
    for (const auto& t : extra) all.push_back(&t);
    const std::string cstem =
        (fs::path(args.out) / (key.scenario + "_" + std::to_string(key.index) + "_compare")).string();
    Stopwatch a;
    write_png(cstem + "_top.png", render_top_down_comparison(all, params), a);
    Stopwatch b;
    write_png(cstem + "_3d.png", render_3d(all, trace.frames.size() - 1, Camera3D::Overview, params), b);
  }
}

void render_paper_figures(const ResultsFolder& folder, const std::string& out, const RenderParams& params) {
  for (const PaperFigures& f : write_all_paper_figures(folder, out, params)) {
    std::cout << f.scenario << ": trial " << f.choice.trial << " (" << f.choice.rule << ");";
    for (const auto& p : f.planners) {
      std::cout << " " << p.planner << " " << to_string(p.outcome);
      if (!p.collided_with.empty()) std::cout << " with " << p.collided_with;
      std::cout << " (re-simulated in " << static_cast<long>(p.resimulate_ms) << " ms);";
    }
    std::cout << "\n  wrote " << (fs::path(out) / f.top_png).string() << " (" << static_cast<long>(f.top_ms)
              << " ms)\n  wrote " << (fs::path(out) / f.overview_png).string() << " ("
              << static_cast<long>(f.overview_ms) << " ms)\n";
  }
}

}  // namespace

void register_render(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", module_command("render").description);
  cmd->add_option("results", args->dir, "Results folder (provenance.json, trials.jsonl)")->required();
  cmd->add_option("--trial", args->trials, "SCENARIO:PLANNER:INDEX (repeatable)");
  cmd->add_flag("--top", args->top, "Top-down PNGs: the whole trial and one frame (default)");
  cmd->add_flag("--3d", args->three_d, "3-D PNGs: overview and chase camera");
  cmd->add_flag("--video", args->video, "Top-down video (MJPG AVI, else PNG frames); with --3d as --video-3d");
  cmd->add_flag("--video-3d", args->video_3d,
                "Video of the top-down view with the 3-D view beside it (render-set video_3d_camera)");
  cmd->add_flag("--png-frames", args->png_frames, "Write the video as PNG frames even if AVI works");
  cmd->add_flag("--trace", args->trace, "Write the re-simulated trace as JSON lines");
  cmd->add_flag("--charts", args->charts, "Charts: success rates, planning times, sweep heat maps");
  cmd->add_flag("--paper-figures", args->paper_figures,
                "Per scene: ranav and ego on one trial (see render/paper_figures.hpp), top-down and 3-D PNG");
  cmd->add_option("--compare", args->compare, "Other planners on the same trial, for comparison figures (a,b,...)");
  cmd->add_option("--params", args->params, "Swept values (JSON object) choosing the variant of a sweep");
  cmd->add_option("--time", args->time, "Time (s) of the frame images (default: the end)");
  cmd->add_option("--render-set", args->render_sets, "Renderer setting KEY=VALUE (see render_params.hpp)");
  cmd->add_option("--out", args->out, "Output folder (default RESULTS/render)");
  cmd->callback([args, &exit_code] {
    if (args->trials.empty() && !args->charts && !args->paper_figures)
      throw InputError("render: give --trial, --charts and/or --paper-figures");
    const RenderParams params = render_params(args->render_sets);
    if (args->out.empty()) args->out = (fs::path(args->dir) / "render").string();
    const ResultsFolder folder = read_results_folder(args->dir);
    ensure_directory(args->out);
    try {
      for (const auto& t : args->trials) render_trial(folder, parse_trial_key(t), *args, params);
      if (args->paper_figures) render_paper_figures(folder, args->out, params);
    } catch (const DeterminismError& e) {
      std::cerr << "ranav render: " << e.what() << "\n";
      exit_code = 1;
      return;
    }
    if (args->charts) render_charts(folder, args->out, params);
    exit_code = 0;
  });
}

}  // namespace ranav
