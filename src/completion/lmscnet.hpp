// LMSCNet (Roldão, de Charette, Verroust-Blondet: "LMSCNet: Lightweight
// Multiscale 3D Semantic Completion", 3DV 2020) as the paper's Section III
// describes it, in libtorch. This header includes torch: only the .cpp files
// of src/completion and its tests include it (everything else goes through
// ssc_model.hpp), because each file that includes torch compiles for ~25 s.
//
// Tensors: input [B, C_in*nz, ny, nx] (the occupancy, and optionally the free
// space, with the height as channels); outputs [B, K, nz/s, ny/s, nx/s] class
// scores for s = 1 (and 2, 4, 8 with the multi-scale heads), matching the
// label layout index = (z*ny + y)*nx + x.
#pragma once
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "completion/lmscnet_params.hpp"
#include "perception/ssc/ssc_grid.hpp"

namespace ranav::completion {

/// Multiply-accumulate counter filled by a forward pass when set (for the
/// MAC figure of `ranav eval-ssc`); measurement only.
struct MacCounter {
  int64_t macs = 0;
};

/// LMSCNet's 3-D segmentation head: a dense 3x3x3 convolution to
/// `planes` channels, an ASPP block (for each dilation d: conv_d, BN, ReLU,
/// conv_d, BN, summed over d) with a residual connection, and a 3x3x3
/// convolution to the class scores.
class SegmentationHeadImpl : public torch::nn::Module {
 public:
  SegmentationHeadImpl(int in_planes, int planes, int classes, const std::vector<int>& dilations);
  torch::Tensor forward(const torch::Tensor& x, MacCounter* mac = nullptr);

 private:
  torch::nn::Conv3d conv0_{nullptr}, conv_classes_{nullptr};
  torch::nn::ModuleList conv1_, bn1_, conv2_, bn2_;
};
TORCH_MODULE(SegmentationHead);

/// The paper's cross-attention at a skip connection: the high-resolution skip
/// features are the queries, the next-coarser decoder features the keys and
/// values; 1x1 convolutions reduce queries and keys to `qk_channels`, a
/// multi-head softmax attention fuses, and a residual connection adds the
/// result to the skip features.
class CrossAttentionSkipImpl : public torch::nn::Module {
 public:
  CrossAttentionSkipImpl(int high_channels, int low_channels, int qk_channels, int heads);
  torch::Tensor forward(const torch::Tensor& high, const torch::Tensor& low, MacCounter* mac = nullptr);

 private:
  int heads_, qk_channels_, high_channels_;
  torch::nn::Conv2d query_{nullptr}, key_{nullptr}, value_{nullptr}, out_{nullptr};
};
TORCH_MODULE(CrossAttentionSkip);

/// Class scores at the scales the variant predicts, finest first: index 0 is
/// 1:1, then 1:2, 1:4, 1:8 for the multi-scale variants.
struct LmscnetOutput {
  std::vector<torch::Tensor> scores;
};

/// The network: a 2-D U-Net over X-Y (four levels, max-pooling by 2), skip
/// connections, transposed-convolution upsampling, and 3-D heads.
class LmscnetImpl : public torch::nn::Module {
 public:
  /// `input_channels` is 1 (occupancy) or 2 (occupancy and free space).
  /// Throws std::invalid_argument for a grid or parameters the network cannot take.
  LmscnetImpl(const LmscnetParams& params, const ssc::GridSpec& grid, int input_channels);
  /// All the variant's scales, or with `finest_only` the 1:1 scores alone
  /// (inference reads only those; the coarse heads serve the training loss).
  LmscnetOutput forward(const torch::Tensor& input, MacCounter* mac = nullptr, bool finest_only = false);

  const LmscnetParams& params() const { return params_; }
  const ssc::GridSpec& grid() const { return grid_; }
  int input_channels() const { return input_channels_; }
  /// The label downsampling factor of each output (1, 2, 4, 8 or just 1).
  std::vector<int> scales() const;

 private:
  LmscnetParams params_;
  ssc::GridSpec grid_;
  int input_channels_;
  torch::nn::Sequential enc1_{nullptr}, enc2_{nullptr}, enc3_{nullptr}, enc4_{nullptr};
  torch::nn::Conv2d out_1_8_{nullptr}, conv_1_4_{nullptr}, out_1_4_{nullptr}, conv_1_2_{nullptr},
      out_1_2_{nullptr}, conv_1_1_{nullptr};
  torch::nn::ConvTranspose2d up_1_8_{nullptr}, up_1_4_{nullptr}, up_1_2_{nullptr}, up_1_8_to_1_2_{nullptr},
      up_1_8_to_1_1_{nullptr}, up_1_4_to_1_1_{nullptr};
  SegmentationHead head_1_1_{nullptr}, head_1_2_{nullptr}, head_1_4_{nullptr}, head_1_8_{nullptr};
  CrossAttentionSkip att_1_4_{nullptr}, att_1_2_{nullptr}, att_1_1_{nullptr};
};
TORCH_MODULE(Lmscnet);

/// Number of trainable parameters.
int64_t parameter_count(const torch::nn::Module& m);

/// The class of the largest score of each voxel, as torch's argmax over the
/// class axis: the first class among equal scores, a NaN above any number.
/// `scores` is [frames, classes, voxels] contiguous; `out` gets
/// frames x voxels labels. On the default 64 x 64 x 8 grid 0.17 ms a frame
/// where libtorch 1.13's argmax over that strided axis takes 2.9 ms (a
/// quarter of the frame's inference).
void best_class_per_voxel(const float* scores, int64_t frames, int64_t classes, int64_t voxels, uint8_t* out);

/// The network input of a batch of frames: float [B, C_in*nz, ny, nx], the
/// occupancy channels first and then the free-space channels when
/// `input_channels` is 2. Throws std::invalid_argument when a frame does not
/// fit the grid or lacks the free channel.
torch::Tensor frames_to_input(const std::vector<const ssc::SscFrame*>& frames, const ssc::GridSpec& grid,
                              int input_channels);

/// LMSCNet's loss: the mean over the predicted scales of the class-weighted
/// cross-entropy (ignore index 255) of scores against the labels pooled to
/// that scale ([B, nz/s, ny/s, nx/s], int64). A scale whose labels are all
/// ignored adds nothing.
torch::Tensor lmscnet_loss(const LmscnetOutput& out, const std::vector<torch::Tensor>& labels,
                           const torch::Tensor& class_weights);

}  // namespace ranav::completion
