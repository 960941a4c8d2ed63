// `ranav perceive CLOUD [--model MODEL] [--out DIR] [--pose x,y,height,yaw_deg]`:
// the paper's real-world test on a point cloud recorded elsewhere. Reads a
// KITTI `.bin` or a PCD (sensor frame: x forward, y left, z up, metres),
// voxelises it into the model's grid around the sensor (cloud_frame.hpp),
// completes it with the network on one thread, reads obstacles off the
// completed grid (column_objects.hpp), rasterises their risk field and writes
// into DIR (default results/perceive/<cloud file name without extension>),
// each file atomically:
//   semantic.png  the completed grid from above (class of each column's highest voxel)
//   input.png     the voxelised scan from above (each column's highest occupied layer)
//   risk.png      the risk field of the completed grid's obstacles (default RiskParams)
//   perceive.json voxel counts per class, risk maximum, model, pose, thread CPU
//                 times (`_ms`; inference_cpu_ms after one warm-up pass)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli.hpp"
#include "app/figures_module.hpp"
#include "app/module_commands.hpp"
#include "app/trial_args.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "completion/data/point_cloud_io.hpp"
#include "completion/ssc_model.hpp"
#include "perception/ssc/cloud_frame.hpp"
#include "perception/ssc/column_objects.hpp"
#include "planning/planner_belief.hpp"
#include "risk/risk_grid_map.hpp"
#include "common/thread_cpu_clock.hpp"

namespace ranav {

namespace {

nlohmann::json class_counts(const std::vector<uint8_t>& grid) {
  std::vector<size_t> n(ssc::kNumClasses, 0);
  for (uint8_t c : grid)
    if (c < ssc::kNumClasses) ++n[c];
  nlohmann::json j = nlohmann::json::object();
  for (int c = 0; c < ssc::kNumClasses; ++c) j[ssc::class_name(static_cast<uint8_t>(c))] = n[static_cast<size_t>(c)];
  return j;
}

}  // namespace

void register_perceive(CLI::App& app, int& exit_code) {
  struct Args {
    std::string cloud, model = "results/models/lmscnet.pt", out;
    std::vector<double> pose{0.0, 0.0, ssc::SensorPose{}.height, 0.0};
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("perceive", module_command("perceive").description);
  cmd->add_option("cloud", args->cloud, "Point cloud in the sensor frame (x forward, y left, z up, m): .bin or .pcd")
      ->required();
  cmd->add_option("--model", args->model, "Model file written by `ranav train`")->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder (default results/perceive/<cloud file stem>)");
  cmd->add_option("--pose", args->pose,
                  "Sensor pose x,y,height,yaw_deg: world position of the grid centre (m, places the risk map), "
                  "height above the ground (m, KITTI: 1.73), heading of the sensor's x axis (deg)")
      ->delimiter(',')
      ->expected(4)
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "block.key=value for the risk map: risk.* (RiskParams, e.g. risk.sigma_factor=2) and types.* "
                  "(obstacle types of the completed classes); repeatable");
  cmd->callback([args, &exit_code] {
    RiskParams risk_params;
    ObstacleTypeParams types;
    const nlohmann::json sets = block_sets_to_json(args->sets, "risk, types");
    for (const auto& [block, keys] : sets.items()) {
      if (block == "risk")
        load_params(risk_params, keys, "/risk", "--set");
      else if (block == "types")
        load_params(types, keys, "/types", "--set");
      else
        throw InputError("--set " + block + ".*: unknown block '" + block + "'; blocks are risk, types");
    }
    for (double v : args->pose)
      if (!std::isfinite(v)) throw InputError("--pose: every value must be a finite number");
    const ssc::SensorPose pose{args->pose[0], args->pose[1], args->pose[2], args->pose[3]};
    const std::string out =
        args->out.empty() ? "results/perceive/" + std::filesystem::path(args->cloud).stem().string() : args->out;
    const ssc::PointCloud cloud = ssc::read_point_cloud(args->cloud);
    const completion::SscModel model = completion::SscModel::load(args->model);
    const ssc::GridSpec& grid = model.grid();

    double t0 = thread_cpu_seconds();
    const ssc::SscFrame frame = ssc::voxelize_cloud(cloud, grid, pose, model.input_channels() == 2);
    const double voxelise_ms = 1e3 * (thread_cpu_seconds() - t0);
    // One thread: the completion is then bit-identical run to run.
    completion::set_torch_threads(1);
    // The first pass also pays libtorch's one-time set-up; the second is the
    // per-frame cost a running robot would see. Both give the same grid.
    t0 = thread_cpu_seconds();
    model.complete({&frame});
    const double first_inference_ms = 1e3 * (thread_cpu_seconds() - t0);
    t0 = thread_cpu_seconds();
    const std::vector<uint8_t> completed = model.complete({&frame}).front();
    const double inference_ms = 1e3 * (thread_cpu_seconds() - t0);

    const Vec2 centre(pose.x, pose.y), half = 0.5 * grid.voxel_m * Vec2(grid.nx, grid.ny);
    const std::vector<PerceivedObject> objects = ssc::column_objects(completed, grid, centre, types);
    std::vector<RiskSource> sources;
    for (const PerceivedObject& o : objects) sources.push_back(risk_source_of(o));
    t0 = thread_cpu_seconds();
    RiskGridMap risk = RiskGridMap::covering(centre - half, centre + half, risk_params);
    risk.add_sources(sources);
    const double risk_ms = 1e3 * (thread_cpu_seconds() - t0);
    double risk_max = 0.0;
    for (const RiskSample& s : risk.samples().data()) risk_max = std::max(risk_max, s.risk);

    ensure_directory(out);
    PerceiveFigures figures{std::filesystem::path(args->cloud).filename().string(),
                            model.method(),
                            grid,
                            frame.input,
                            completed,
                            &risk,
                            centre - half,
                            centre + half};
    figure_writer().perceive_figures(figures, out);
    size_t in_grid = 0;
    for (uint8_t v : frame.input) in_grid += v;
    const nlohmann::json summary = {
        {"cloud", args->cloud},
        {"points", cloud.points.size()},
        {"model", args->model},
        {"method", model.method()},
        {"grid", {{"nx", grid.nx}, {"ny", grid.ny}, {"nz", grid.nz}, {"voxel_m", grid.voxel_m}, {"z_min", grid.z_min}}},
        {"pose", {{"x", pose.x}, {"y", pose.y}, {"height", pose.height}, {"yaw_deg", pose.yaw_deg}}},
        {"input_occupied_voxels", in_grid},
        {"voxels_per_class", class_counts(completed)},
        {"risk_sources", sources.size()},
        {"risk_max", risk_max},
        {"voxelise_cpu_ms", voxelise_ms},
        {"first_inference_cpu_ms", first_inference_ms},
        {"inference_cpu_ms", inference_ms},
        {"risk_cpu_ms", risk_ms},
        {"risk_params", params_to_json(risk_params)},
        {"command", joined_command_line()}};
    write_file_atomic(out + "/perceive.json", summary.dump(2) + "\n");
    std::printf("%s: %zu points, %zu occupied input voxels; %s completed in %.1f ms (one thread); %zu risk sources, "
                "risk max %.3g\n",
                args->cloud.c_str(), cloud.points.size(), in_grid, model.method().c_str(), inference_ms,
                sources.size(), risk_max);
    std::printf("wrote %s/semantic.png, input.png, risk.png and perceive.json\n", out.c_str());
    exit_code = 0;
  });
}

}  // namespace ranav
