// Parameters of the learned semantic scene completion (the paper's Section
// III): the LMSCNet network (Roldão et al., 3DV 2020) and its training. Plain
// structs without torch, so that the command line and JSON reach them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/params.hpp"

namespace ranav::completion {

/// The three networks of the comparison (`method` column of ssc.csv).
///   lmscnet        multi-scale LMSCNet: segmentation heads at 1:1, 1:2, 1:4, 1:8
///   lmscnet-ss     LMSCNet-SS: the same backbone with the 1:1 head only
///   lmscnet-xattn  lmscnet with the paper's cross-attention at the skips
const std::vector<std::string>& lmscnet_variants();

/// The network. The U-Net's widths follow LMSCNet: with f = nz (the height
/// becomes the channels of the 2-D convolutions) the four encoder levels have
/// f, 1.5 f, 2 f and 2.5 f channels, and the decoder narrows to nz/8, nz/4,
/// nz/2 channels before each 3-D head so that those channels are the height
/// of the 1:8, 1:4, 1:2 grids.
struct LmscnetParams {
  std::string variant = "lmscnet";  // one of lmscnet_variants()
  int head_channels = 8;            // channels inside each 3-D segmentation head (LMSCNet: 8)
  int aspp_dilation_1 = 1;          // the ASPP block's three dilated 3-D convolutions (LMSCNet: 1, 2, 3)
  int aspp_dilation_2 = 2;
  int aspp_dilation_3 = 3;
  int attention_heads = 2;          // lmscnet-xattn: heads of the multi-head cross-attention
  int attention_qk_channels = 8;    // lmscnet-xattn: query/key width after the 1x1 reduction

  bool multi_scale() const { return variant != "lmscnet-ss"; }
  bool cross_attention() const { return variant == "lmscnet-xattn"; }
  std::vector<int> aspp_dilations() const { return {aspp_dilation_1, aspp_dilation_2, aspp_dilation_3}; }
  void describe(ParamTable& t);
};

/// Training (LMSCNet's recipe: Adam, per-scale weighted cross-entropy,
/// random X/Y flips; the paper trains 80 epochs with batch 4).
struct SscTrainingParams {
  int epochs = 6;                  // passes over the training set (the committed model: 2000 frames, about 20 min on one core)
  int batch_size = 4;              // frames per step (>= 2: batch 1 falls off libtorch's fast Conv3d path)
  double learning_rate = 1e-3;     // Adam's initial step size
  double lr_decay = 0.98;          // learning rate multiplied by this after every epoch
  double adam_beta1 = 0.9;         // Adam's moment decays (LMSCNet: 0.9, 0.999)
  double adam_beta2 = 0.999;
  bool random_flips = true;        // flip each frame along X and along Y with probability 1/2 each
  double frequency_offset = 0.001; // class weight 1 / ln(n_c + offset), n_c = voxel count of class c
  int threads = 1;                 // libtorch intra-op threads while training (1: the weights are a function of data, parameters and seed)
  int max_frames = 0;              // use only the first N frames of the data (0 = all)
  void describe(ParamTable& t);
};

/// Applies `--set section.key=value` overrides; sections `lmscnet` and
/// `train`. Throws InputError naming the offending --set.
void apply_completion_sets(const std::vector<std::string>& sets, LmscnetParams& net, SscTrainingParams& train);

}  // namespace ranav::completion
