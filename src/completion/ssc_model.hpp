// A trained semantic scene completion network with what it needs to be used
// and reproduced: the variant (the `method` of ssc.csv), the grid it was
// trained on, its parameters and how it was trained. No torch in this header
// (the network lives behind a pointer), so the app and the closed loop can use
// it without compiling libtorch's headers.
#pragma once
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "completion/lmscnet_params.hpp"
#include "perception/ssc/ssc_grid.hpp"

namespace ranav::completion {

/// Sets libtorch's intra-op threads for this process (1 for deterministic
/// single-core timing). Inter-op parallelism is not used.
void set_torch_threads(int threads);

class SscModel {
 public:
  /// A freshly initialised network. The initial weights come from libtorch's
  /// generator seeded with `seed` here (the one place libtorch's global
  /// generator is used, so a model is a function of its seed).
  /// Throws InputError when the grid or the parameters do not fit LMSCNet.
  static SscModel create(const LmscnetParams& params, const ssc::GridSpec& grid, int input_channels, uint64_t seed);
  /// Reads a model written by save(). Throws InputError naming `path` when the
  /// file is missing, not a model, or its weights do not fit its description.
  static SscModel load(const std::string& path);
  /// Writes the model atomically (temporary file + rename).
  void save(const std::string& path) const;

  /// The variant name: lmscnet, lmscnet-ss or lmscnet-xattn.
  const std::string& method() const;
  const LmscnetParams& params() const;
  const ssc::GridSpec& grid() const;
  /// 1 (occupancy) or 2 (occupancy and free space).
  int input_channels() const;
  /// Provenance stored with the model (training data, command, final loss...).
  const nlohmann::json& training_info() const;
  void set_training_info(nlohmann::json info);

  int64_t parameter_count() const;
  /// Multiply-accumulates of one frame's forward pass (all heads).
  int64_t macs_per_frame() const;

  /// The completed semantic grid (argmax of the 1:1 head, an ssc::SscClass per
  /// voxel, layout of `grid()`) of each frame. Frames are run in batches of
  /// `batch` (any size: the 3-D convolutions call oneDNN directly, so a
  /// single frame is as fast per frame as a batch, and a frame's result does
  /// not depend on the batch it ran in). Throws
  /// InputError when a frame does not fit the model's grid or input channels.
  std::vector<std::vector<uint8_t>> complete(const std::vector<const ssc::SscFrame*>& frames, int batch = 1) const;

  /// The network behind the model (libtorch's types, for the trainer).
  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace ranav::completion
