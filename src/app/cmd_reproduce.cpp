// `ranav reproduce [--out DIR] [--trials 40] [--maps 1000] [--jobs J]`: every
// experiment of the paper in one command, written to DIR (default
// results/paper/):
//   pathsearch/       the path-search experiment (Sec. V-A)
//   closed_loop/      scenes 1 and 2, ego, ranav-rastar, ranav, astar, dstar
//   learned_perception/ the semantic planners again on LMSCNet's semantics
//   label_noise_NN/   the semantic planners again with NN % of hit labels confused
//   ablation/         the reaction ablation: the closed loop with one change each
//   figures/          charts and the ranav-vs-ego figures of both scenes
//   REPORT.md         the paper's numbers beside ours, with paragraphs
// The files depend on the seed, the trial and map counts and the build only;
// --jobs changes the timings and nothing else. The learned-perception trials
// run first, in a child process (forked_stage.hpp), so that libtorch is
// loaded only while they run.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "app/batch.hpp"
#include "app/cli.hpp"
#include "app/figures_module.hpp"
#include "app/forked_stage.hpp"
#include "app/paper_report.hpp"
#include "app/pathbench_output.hpp"
#include "app/trial_args.hpp"
#include "common/file_io.hpp"
#include "metrics/results_io.hpp"
#include "scenario/scenario_io.hpp"

namespace ranav {
namespace {

struct ReproduceArgs {
  std::string out = "results/paper";
  std::string scenarios_dir = "scenarios";
  std::string ssc_model = "results/models/lmscnet.pt";
  int trials = 40;
  int maps = 1000;
  int jobs = std::max(1u, std::thread::hardware_concurrency());
  uint64_t seed = 1;
  bool resume = false;
};

/// The planners of the closed-loop table and those that read semantic labels.
const std::vector<std::string> kClosedLoopPlanners{"ego", "ranav-rastar", "ranav", "astar", "dstar"};
const std::vector<std::string> kSemanticPlanners{"ranav-rastar", "ranav"};
/// Confusion probabilities of the label-noise tables.
const std::vector<double> kConfusions{0.1, 0.3};

/// `--set` lines that confuse every class's hit labels with probability p
/// for the planners that read labels.
std::vector<std::string> label_noise_sets(double p) {
  std::vector<std::string> sets;
  char value[32];
  std::snprintf(value, sizeof value, "%.2f", p);
  for (const auto& planner : kSemanticPlanners) {
    const std::string k = "planner." + planner + ".";
    sets.push_back(k + "perception_mode=noisy");
    for (const char* c : {"building", "wall", "tree", "vehicle", "person", "unknown"})
      sets.push_back(k + "label_noise_p_" + c + "=" + value);
  }
  return sets;
}

/// The `--set`s that give `ego` back what this project did before it took
/// the released behaviour (docs/deviations.md): one replan attempt, a fresh
/// plan after a failed replan from the measured acceleration, the safety
/// check of the first 2/3 only with the outside free and none while braking,
/// the rebound test at every evaluation, runs of control points, a plan
/// failed by a missing guide path, four repair solves, three uniform
/// reallocations, v_max at the target and the pair memory; the target on
/// the line, a braking stop, the replan in the same call, a pinned start,
/// the trapezoidal time of a short plan and a straight replan path; 20
/// line-search trials, the check of the examined part with repairs, solver
/// errors ignored, pairs for the new points only, two quintics for the random
/// retry, the safety check's samples by distance and every failure counted;
/// LBFGS++'s line search, the stop at the evaluation that finds an obstacle,
/// a guide A* without corner cutting, a run without a guide path kept, runs
/// that share their ends, the nearest pair copied, floor(2N/3) examined, the
/// rebound's scan from Q3 and p on a lattice from the control point.
std::vector<std::string> ego_reimplementation_sets() {
  std::vector<std::string> sets;
  for (const char* s :
       {"replan_attempts=1", "failed_replan=restart", "fresh_start_acceleration=measured",
        "safety_check_remainder=false", "safety_outside_map_blocked=false",
        "safety_in_every_state=false", "rebound_trigger=every_evaluation",
        "segmentation=control_points", "guide_failure=fail_plan", "max_collision_doublings=3",
        "max_reallocations=3", "reallocation_stretch=uniform", "target_velocity=v_max", "pair_memory=true",
        "local_target=line", "emergency_stop=brake", "replan_in=same_call", "pin_start=true",
        "short_plan_duration=trapezoid", "replan_path=straight", "lbfgs_max_linesearch=20",
        "post_check=examined", "solver_error=keep_best", "new_pairs=new_points",
        "random_retry_path=two_quintics", "safety_sample_step_s=0", "failure_count=every_failure",
        "lbfgs_line_search=nocedal_wright", "rebound_stop=at_evaluation", "guide_corner_cutting=false",
        "rebound_runs=keep", "run_ends=shared", "pair_copies=nearest", "examined_end=fraction",
        "rebound_scan_start=free_points", "pair_march=from_point"})
    sets.push_back(std::string("planner.ego.") + s);
  return sets;
}

/// The reaction ablation (docs/reaction.md): each entry reruns `planners` on
/// both scenes with one change from the default configuration.
struct AblationSpec {
  const char* folder;
  const char* what;
  std::vector<std::string> planners;
  std::vector<std::string> sets;
};

const std::vector<AblationSpec>& ablation_specs() {
  static const std::vector<AblationSpec> specs{
      {"ideal", "`ideal` plant (no latency, no lag)", kClosedLoopPlanners, {"robot.reaction=ideal"}},
      {"ego_no_sensor_latency", "no sensor latency", {"ego"}, {"sensor.latency_s=0"}},
      {"ego_no_planning_latency", "no planning latency", {"ego"}, {"robot.planning_latency_s=0"}},
      {"ego_no_actuation_lag", "no actuation lag or jerk limit", {"ego"},
       {"robot.actuation_tau_s=0", "robot.jerk_max=0"}},
      {"ego_no_emergency_stop", "no emergency stop", {"ego"}, {"planner.ego.emergency_time=0"}},
      {"ego_absolute_lbfgs", "absolute L-BFGS test", {"ego"}, {"planner.ego.lbfgs_tolerance=absolute"}},
      {"ego_point_robot_inflation", "inflation without the robot radius (released EGO)", {"ego"},
       {"planner.ego.inflate_by_robot_radius=false"}},
      {"ego_reimplementation", "this project's former choices where it differed from the released code",
       {"ego"}, ego_reimplementation_sets()},
  };
  return specs;
}

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

ReportBatch run_report_batch(const std::vector<std::string>& scenarios, const std::vector<std::string>& planners,
                             const std::vector<std::string>& sets, const ReproduceArgs& args,
                             const std::string& sub, const nlohmann::json& describe) {
  BatchOptions opt;
  opt.trials = args.trials;
  opt.jobs = args.jobs;
  opt.seed = args.seed;
  opt.out_dir = args.out + "/" + sub;
  opt.resume = args.resume;
  opt.describe = describe;
  opt.describe["sets"] = sets;
  opt.command_line = joined_command_line();
  BatchResult res = run_batch(load_variants(scenarios, sets, {}), planners, opt);
  ReportBatch b;
  b.dir = sub;
  b.records = std::move(res.records);
  b.rows = std::move(res.rows);
  return b;
}

/// The batch a finished stage wrote to out/sub: its records in canonical
/// order and the rows summarize() makes of them, as run_batch returns them.
ReportBatch read_report_batch(const std::string& out, const std::string& sub) {
  ReportBatch b;
  b.dir = sub;
  b.records = read_trials_jsonl(out + "/" + sub + "/trials.jsonl", /*tolerate_truncated_tail=*/false);
  b.rows = summarize(b.records);
  return b;
}

/// The learned-perception trials (LMSCNet's semantics), in a child process:
/// the only stage that needs libtorch, run first so that this process forks
/// while it has no other thread and a bad model stops the command before the
/// long runs. The parent reads the folder the child wrote.
int run_learned_stage(const std::vector<std::string>& scenes, const ReproduceArgs& args,
                      const nlohmann::json& describe, ReproduceReport& rep) {
  std::cerr << "reproduce: closed loop with learned perception (" << args.ssc_model << ")\n";
  std::vector<std::string> learned_sets;
  for (const auto& planner : kSemanticPlanners) {
    learned_sets.push_back("planner." + planner + ".perception_mode=lmscnet");
    learned_sets.push_back("planner." + planner + ".lmscnet_model=" + args.ssc_model);
  }
  const std::string sub = "learned_perception";
  rep.learned_process_rss_beside_mb = resident_mb_now();
  const ForkedStage child =
      run_forked_stage([&] { run_report_batch(scenes, kSemanticPlanners, learned_sets, args, sub, describe); });
  rep.learned_process_peak_mb = child.peak_rss_mb;
  rep.learned_process_cpu_s = child.cpu_s;
  if (!child.killed_by.empty())
    std::cerr << "ranav: reproduce: the learned-perception process was killed by " << child.killed_by << "\n";
  if (child.exit_code != 0) return child.exit_code;
  rep.learned = read_report_batch(args.out, sub);
  rep.learned_model = args.ssc_model;
  return 0;
}

/// The semantic planners again with each confusion probability's label noise.
std::vector<ReportNoiseLevel> run_label_noise_stage(const std::vector<std::string>& scenes, const ReproduceArgs& args,
                                                    const nlohmann::json& describe) {
  std::vector<ReportNoiseLevel> out;
  for (double p : kConfusions) {
    char sub[32];
    std::snprintf(sub, sizeof sub, "label_noise_%02d", static_cast<int>(p * 100.0 + 0.5));
    std::cerr << "reproduce: closed loop with " << 100.0 * p << " % label confusion\n";
    ReportNoiseLevel level;
    level.confusion = p;
    level.batch = run_report_batch(scenes, kSemanticPlanners, label_noise_sets(p), args, sub, describe);
    out.push_back(std::move(level));
  }
  return out;
}

std::vector<ReportAblation> run_ablation_stage(const std::vector<std::string>& scenes, const ReproduceArgs& args,
                                               const nlohmann::json& describe) {
  std::vector<ReportAblation> out;
  for (const AblationSpec& a : ablation_specs()) {
    std::cerr << "reproduce: ablation, " << a.what << "\n";
    ReportAblation row{a.what, a.planners, a.sets, {}};
    row.batch = run_report_batch(scenes, a.planners, a.sets, args, std::string("ablation/") + a.folder, describe);
    out.push_back(std::move(row));
  }
  return out;
}

/// The charts and the paper's trajectory figures (ranav and ego on the same
/// trial of each scene), with the path search's two, as the report lists them.
std::vector<ReportFigure> write_figures(const ReportBatch& closed_loop, const std::string& out) {
  std::vector<ReportFigure> listed;
  const FigureWriter& figures = figure_writer();
  figures.success_rates(closed_loop.rows, out + "/figures/success_rates.png");
  listed.push_back({"figures/success_rates.png",
                    "Success rate per scene and planner with Wilson 95 % whiskers (closed_loop/)"});
  for (const PaperFigures& f : figures.paper_figures(out + "/closed_loop", out + "/figures")) {
    std::string outcomes;
    for (const auto& p : f.planners)
      outcomes += (outcomes.empty() ? "" : ", ") + p.planner + " " + to_string(p.outcome);
    const std::string what = f.scenario + ", trial " + std::to_string(f.choice.trial) + " (" + f.choice.rule +
                             "): " + outcomes;
    listed.push_back({"figures/" + f.top_png, "Top-down, " + what});
    listed.push_back({"figures/" + f.overview_png, "3-D overview, " + what});
  }
  listed.push_back({"pathsearch/paths_static.png",
                    "Path search on the representative map: static environment, planned paths"});
  listed.push_back({"pathsearch/paths_dynamic.png",
                    "Path search on the representative map: dynamic environment, executed paths"});
  return listed;
}

/// The closed-loop table and the timings on the terminal.
void print_summary(const ReproduceReport& rep, const std::string& out) {
  std::cout << summary_text_table(rep.closed_loop.rows);
  std::printf("reproduce: %.1f s wall (", rep.total_wall_s);
  for (size_t i = 0; i < rep.stages.size(); ++i)
    std::printf("%s%s %.1f s", i ? ", " : "", rep.stages[i].name.c_str(), rep.stages[i].wall_s);
  std::printf("), %.1f s CPU, peak memory %.0f MB (both processes)\nwrote %s/REPORT.md\n", rep.process_cpu_s,
              command_peak_rss_mb(rep), out.c_str());
}

int reproduce(const ReproduceArgs& args) {
  Stopwatch total, stage;
  ReproduceReport rep;
  // The output folder is left out: the files do not depend on where they are written.
  rep.command = "ranav reproduce --trials " + std::to_string(args.trials) + " --maps " + std::to_string(args.maps) +
                " --seed " + std::to_string(args.seed);
  if (args.ssc_model != ReproduceArgs().ssc_model) rep.command += " --ssc-model " + args.ssc_model;
  rep.seed = args.seed;
  rep.trials = args.trials;
  rep.maps = args.maps;
  rep.jobs = args.jobs;
  ensure_directory(args.out);
  ensure_directory(args.out + "/figures");
  const std::vector<std::string> scenes{args.scenarios_dir + "/scene1_urban.json",
                                        args.scenarios_dir + "/scene2_outdoor.json"};
  const nlohmann::json describe{{"command", "reproduce"}};
  if (const int code = run_learned_stage(scenes, args, describe, rep); code != 0) return code;
  rep.stages.push_back({"learned perception", stage.lap()});

  std::cerr << "reproduce: path search on " << args.maps << " maps\n";
  rep.pathsearch_dir = "pathsearch";
  const PathBenchOutput path =
      write_pathbench(PathBenchConfig(), args.seed, args.maps, args.jobs, args.out + "/pathsearch", rep.command);
  rep.pathsearch = &path;
  rep.stages.push_back({"path search", stage.lap()});

  std::cerr << "reproduce: closed loop, " << args.trials << " trials x 2 scenes x " << kClosedLoopPlanners.size()
            << " planners\n";
  rep.closed_loop = run_report_batch(scenes, kClosedLoopPlanners, {}, args, "closed_loop", describe);
  rep.stages.push_back({"closed loop", stage.lap()});

  rep.noise = run_label_noise_stage(scenes, args, describe);
  rep.stages.push_back({"label noise", stage.lap()});

  rep.reaction = load_scenario_file(scenes.front()).robot.reaction;
  rep.ablation = run_ablation_stage(scenes, args, describe);
  rep.stages.push_back({"ablation", stage.lap()});

  std::cerr << "reproduce: figures\n";
  rep.figures = write_figures(rep.closed_loop, args.out);
  rep.stages.push_back({"figures", stage.lap()});

  rep.total_wall_s = total.lap();
  const ProcessUse self = this_process_use();
  rep.process_cpu_s = self.cpu_s + rep.learned_process_cpu_s;
  rep.peak_rss_mb = self.peak_rss_mb;
  write_file_atomic(args.out + "/REPORT.md", reproduce_report_markdown(rep));
  print_summary(rep, args.out);
  return 0;
}

}  // namespace

void register_reproduce(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Every experiment of the paper in one command: tables, figures and DIR/REPORT.md");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--trials", args->trials, "Closed-loop trials per scene and planner")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--maps", args->maps, "Path-search maps")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--jobs,-j", args->jobs, "Worker threads (the files are the same for any value)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Master seed")->capture_default_str();
  cmd->add_option("--scenarios-dir", args->scenarios_dir,
                  "Folder holding scene1_urban.json and scene2_outdoor.json")
      ->capture_default_str();
  cmd->add_option("--ssc-model", args->ssc_model,
                  "Scene completion model of the learned-perception table (a `ranav train` file)")
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "Keep finished closed-loop trials found in the folders");
  cmd->callback([args, &exit_code] { exit_code = reproduce(*args); });
}

}  // namespace ranav
