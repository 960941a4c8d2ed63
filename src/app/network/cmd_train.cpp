// `ranav train --data DIR --out MODEL [--epochs E] [--variant V] [--seed S]
// [--threads T] [--set lmscnet.key=value|train.key=value]...`: trains the
// semantic scene completion network (LMSCNet, the paper's Section III) on a
// dataset written by `ranav dataset` and saves it atomically with how it was
// made. Epoch timings go to stdout only, so the model file is a function of
// the data, the parameters, the seed and the thread count.
#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "app/module_commands.hpp"
#include "app/trial_args.hpp"
#include "common/error.hpp"
#include "completion/data/ssc_dataset.hpp"
#include "completion/ssc_trainer.hpp"

namespace ranav {

void register_train(CLI::App& app, int& exit_code) {
  struct Args {
    std::string data, out, variant;
    int epochs = 0, threads = 0;
    uint64_t seed = 1;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("train", module_command("train").description);
  cmd->add_option("--data", args->data, "Dataset folder written by `ranav dataset`")->required();
  cmd->add_option("--out", args->out, "Model file to write (e.g. results/models/lmscnet.pt)")->required();
  cmd->add_option("--epochs", args->epochs, "Passes over the data (default: train.epochs)")->check(CLI::PositiveNumber);
  cmd->add_option("--variant", args->variant, "lmscnet, lmscnet-ss or lmscnet-xattn (default: lmscnet.variant)")
      ->check(CLI::IsMember(completion::lmscnet_variants()));
  cmd->add_option("--seed", args->seed, "Seed of the initial weights, the frame order and the flips")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "libtorch threads (default: train.threads)")->check(CLI::PositiveNumber);
  cmd->add_option("--set", args->sets,
                  "Override a parameter: lmscnet.key=value or train.key=value, e.g. train.batch_size=8 (repeatable)");
  cmd->callback([args, &exit_code] {
    completion::LmscnetParams net;
    completion::SscTrainingParams train;
    completion::apply_completion_sets(args->sets, net, train);
    if (!args->variant.empty()) net.variant = args->variant;
    if (args->epochs > 0) train.epochs = args->epochs;
    if (args->threads > 0) train.threads = args->threads;

    const ssc::SscDataset data = ssc::SscDataset::open(args->data);
    size_t n = data.size();
    if (train.max_frames > 0 && static_cast<size_t>(train.max_frames) < n) n = static_cast<size_t>(train.max_frames);
    std::vector<ssc::SscFrame> frames;
    frames.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      frames.push_back(data.load(i));
      frames.back().hit_class.clear();
    }
    std::printf("training %s on %zu frames of %s (grid %dx%dx%d, %s), %d epochs, batch %d, %d thread(s)\n",
                net.variant.c_str(), n, args->data.c_str(), data.spec().nx, data.spec().ny, data.spec().nz,
                data.has_free() ? "occupancy + free space" : "occupancy", train.epochs, train.batch_size,
                train.threads);
    std::fflush(stdout);
    double wall = 0.0;
    completion::SscTrainingResult r =
        completion::train_ssc(frames, net, train, args->seed, [&wall](const completion::SscTrainingEpoch& e) {
          wall += e.wall_s;
          std::printf("epoch %3d  loss %.4f  lr %.6f  %.1f frames/s  (%.0f s)\n", e.epoch, e.mean_loss,
                      e.learning_rate, e.frames_per_s, wall);
          std::fflush(stdout);
        });

    nlohmann::json losses = nlohmann::json::array();
    for (const auto& e : r.epochs) losses.push_back(e.mean_loss);
    nlohmann::json counts = nlohmann::json::object();
    for (int c = 0; c < ssc::kNumClasses; ++c) counts[ssc::class_name(static_cast<uint8_t>(c))] = r.counts[c];
    nlohmann::json info;
    info["command"] = joined_command_line();
    info["data"] = args->data;
    info["data_generator"] = data.meta().value("generator", nlohmann::json::object());
    info["frames"] = n;
    info["seed"] = args->seed;
    info["train"] = params_to_json(train);
    info["loss_per_epoch"] = losses;
    info["final_loss"] = r.epochs.back().mean_loss;
    info["class_counts"] = counts;
    info["class_weights"] = r.weights;
    r.model.set_training_info(info);
    r.model.save(args->out);
    std::printf("final loss %.4f; %lld parameters, %.3f GMAC per frame; wrote %s\n", r.epochs.back().mean_loss,
                static_cast<long long>(r.model.parameter_count()), 1e-9 * static_cast<double>(r.model.macs_per_frame()),
                args->out.c_str());
    exit_code = 0;
  });
}

}  // namespace ranav
