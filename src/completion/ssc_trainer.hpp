// Training of the semantic scene completion network (LMSCNet's recipe, the
// paper's Section III): per-scale class-weighted cross-entropy with ignore
// index 255 against majority-pooled labels, Adam with the learning rate
// decayed after every epoch, random X/Y flips. The frame order and the flips
// come from a RandomStream keyed by the seed, so a run is a function of
// (frames, parameters, seed, thread count).
#pragma once
#include <functional>
#include <vector>

#include "completion/class_weights.hpp"
#include "completion/lmscnet_params.hpp"
#include "completion/ssc_model.hpp"

namespace ranav::completion {

/// One epoch's summary (wall time is measurement only).
struct SscTrainingEpoch {
  int epoch = 0;               // 1-based
  double mean_loss = 0.0;      // mean over the epoch's steps
  double learning_rate = 0.0;  // used during this epoch
  double wall_s = 0.0;         // wall-clock seconds of the epoch
  double frames_per_s = 0.0;   // training throughput (frames / wall second)
};

struct SscTrainingResult {
  SscModel model;
  std::vector<SscTrainingEpoch> epochs;
  ClassCounts counts{};        // training voxels per class (at 1:1)
  std::vector<float> weights;  // the loss's class weights
};

/// Trains a new network of `net` on `frames` (all of one grid; the free-space
/// channel is used when every frame has it). Throws InputError for an empty
/// set, frames of different grids, or fewer frames than two.
SscTrainingResult train_ssc(const std::vector<ssc::SscFrame>& frames, const LmscnetParams& net,
                            const SscTrainingParams& train, uint64_t seed,
                            const std::function<void(const SscTrainingEpoch&)>& on_epoch = {});

/// The loss of `model` on `frames` (no gradient, no augmentation), as
/// train_ssc computes it, with the given class weights.
double evaluate_loss(const SscModel& model, const std::vector<ssc::SscFrame>& frames, const std::vector<float>& weights);

}  // namespace ranav::completion
