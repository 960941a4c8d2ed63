#include "completion/lmscnet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ranav::completion {
namespace nn = torch::nn;
namespace F = torch::nn::functional;
namespace {

// Multiply-accumulates of a convolution from its output: every output element
// sums in_channels x kernel products.
void count_conv(MacCounter* mac, const torch::Tensor& out, int64_t in_channels, int64_t kernel_volume) {
  if (mac) mac->macs += out.numel() * in_channels * kernel_volume;
}

// A transposed convolution scatters every input element into out_channels x kernel outputs.
void count_deconv(MacCounter* mac, const torch::Tensor& in, int64_t out_channels, int64_t kernel_volume) {
  if (mac) mac->macs += in.numel() * out_channels * kernel_volume;
}

// Without gradients the convolutions go straight to oneDNN: libtorch 1.13's
// dispatcher sends a batch of one undilated Conv3d to its slow im2col path
// (about 60x slower here), which a single closed-loop frame would hit. With a
// batch of two or more it picks the same oneDNN kernels, so the results are
// bit-identical either way (tested; the 2-D convolutions are routed too, or
// their path differs by an ulp with the batch size).
template <size_t D, class ConvImpl>
torch::Tensor convolve(ConvImpl& c, const torch::Tensor& x) {
  if (torch::GradMode::is_enabled() || x.scalar_type() != torch::kFloat32 || !at::hasMKLDNN()) return c.forward(x);
  const auto& o = c.options;
  return at::mkldnn_convolution(x.contiguous(), c.weight, o.bias() ? c.bias : torch::Tensor(),
                                c10::get<torch::ExpandingArray<D>>(o.padding()), *o.stride(), *o.dilation(),
                                o.groups());
}

torch::Tensor conv(nn::Conv2d c, const torch::Tensor& x, MacCounter* mac) {
  torch::Tensor y = convolve<2>(*c, x);
  const auto& k = c->options.kernel_size();
  count_conv(mac, y, c->options.in_channels(), k->at(0) * k->at(1));
  return y;
}

torch::Tensor conv3(nn::Conv3d c, const torch::Tensor& x, MacCounter* mac) {
  torch::Tensor y = convolve<3>(*c, x);
  const auto& k = c->options.kernel_size();
  count_conv(mac, y, c->options.in_channels(), k->at(0) * k->at(1) * k->at(2));
  return y;
}

torch::Tensor deconv(nn::ConvTranspose2d c, const torch::Tensor& x, MacCounter* mac) {
  torch::Tensor y = c->forward(x);
  const auto& k = c->options.kernel_size();
  count_deconv(mac, x, c->options.out_channels(), k->at(0) * k->at(1));
  return y;
}

nn::Conv2d conv3x3(int in, int out) { return nn::Conv2d(nn::Conv2dOptions(in, out, 3).padding(1)); }
nn::Conv2d conv1x1(int in, int out) { return nn::Conv2d(nn::Conv2dOptions(in, out, 1)); }
// Upsampling by `factor`: LMSCNet uses kernel 6, padding 2 for x2 and kernel = stride for x4, x8.
nn::ConvTranspose2d upsample(int channels, int factor) {
  if (factor == 2) return nn::ConvTranspose2d(nn::ConvTranspose2dOptions(channels, channels, 6).stride(2).padding(2));
  return nn::ConvTranspose2d(nn::ConvTranspose2dOptions(channels, channels, factor).stride(factor));
}

// One encoder level: [max-pool by 2], then two 3x3 convolutions with ReLU.
nn::Sequential encoder_level(int in, int out, bool pool) {
  nn::Sequential s;
  if (pool) s->push_back(nn::MaxPool2d(nn::MaxPool2dOptions(2)));
  s->push_back(conv3x3(in, out));
  s->push_back(nn::ReLU());
  s->push_back(conv3x3(out, out));
  s->push_back(nn::ReLU());
  return s;
}

torch::Tensor encode(nn::Sequential& level, const torch::Tensor& x, MacCounter* mac) {
  torch::Tensor y = x;
  for (auto& m : *level) {
    if (auto* c = m.ptr()->as<nn::Conv2dImpl>()) {
      torch::Tensor out = convolve<2>(*c, y);
      const auto& k = c->options.kernel_size();
      count_conv(mac, out, c->options.in_channels(), k->at(0) * k->at(1));
      y = out;
    } else {
      y = m.forward(y);
    }
  }
  return y;
}

}  // namespace

// ---- segmentation head --------------------------------------------------------

SegmentationHeadImpl::SegmentationHeadImpl(int in_planes, int planes, int classes, const std::vector<int>& dilations) {
  conv0_ = register_module("conv0", nn::Conv3d(nn::Conv3dOptions(in_planes, planes, 3).padding(1)));
  for (int d : dilations) {
    conv1_->push_back(nn::Conv3d(nn::Conv3dOptions(planes, planes, 3).padding(d).dilation(d).bias(false)));
    bn1_->push_back(nn::BatchNorm3d(planes));
    conv2_->push_back(nn::Conv3d(nn::Conv3dOptions(planes, planes, 3).padding(d).dilation(d).bias(false)));
    bn2_->push_back(nn::BatchNorm3d(planes));
  }
  register_module("conv1", conv1_);
  register_module("bn1", bn1_);
  register_module("conv2", conv2_);
  register_module("bn2", bn2_);
  conv_classes_ = register_module("conv_classes", nn::Conv3d(nn::Conv3dOptions(planes, classes, 3).padding(1)));
}

torch::Tensor SegmentationHeadImpl::forward(const torch::Tensor& x, MacCounter* mac) {
  torch::Tensor h = torch::relu(conv3(conv0_, x, mac));
  torch::Tensor sum;
  for (size_t i = 0; i < conv1_->size(); ++i) {
    nn::Conv3d m1(conv1_->ptr<nn::Conv3dImpl>(i)), m2(conv2_->ptr<nn::Conv3dImpl>(i));
    torch::Tensor y = torch::relu(bn1_->ptr<nn::BatchNorm3dImpl>(i)->forward(conv3(m1, h, mac)));
    y = bn2_->ptr<nn::BatchNorm3dImpl>(i)->forward(conv3(m2, y, mac));
    sum = i == 0 ? y : sum + y;
  }
  h = torch::relu(sum + h);
  return conv3(conv_classes_, h, mac);
}

// ---- cross-attention at a skip connection ---------------------------------------

CrossAttentionSkipImpl::CrossAttentionSkipImpl(int high_channels, int low_channels, int qk_channels, int heads)
    : heads_(heads), qk_channels_(qk_channels), high_channels_(high_channels) {
  if (heads < 1 || qk_channels % heads != 0 || high_channels % heads != 0)
    throw std::invalid_argument("cross-attention: " + std::to_string(heads) + " heads must divide the query/key channels (" +
                                std::to_string(qk_channels) + ") and the skip channels (" +
                                std::to_string(high_channels) + ")");
  query_ = register_module("query", conv1x1(high_channels, qk_channels));
  key_ = register_module("key", conv1x1(low_channels, qk_channels));
  value_ = register_module("value", conv1x1(low_channels, high_channels));
  out_ = register_module("out", conv1x1(high_channels, high_channels));
}

torch::Tensor CrossAttentionSkipImpl::forward(const torch::Tensor& high, const torch::Tensor& low, MacCounter* mac) {
  const int64_t b = high.size(0), h = high.size(2), w = high.size(3);
  const int64_t nq = h * w, nk = low.size(2) * low.size(3);
  const int64_t dqk = qk_channels_ / heads_, dv = high_channels_ / heads_;
  // [B, heads, tokens, channels per head]
  torch::Tensor q = conv(query_, high, mac).reshape({b, heads_, dqk, nq}).transpose(2, 3);
  torch::Tensor k = conv(key_, low, mac).reshape({b, heads_, dqk, nk});
  torch::Tensor v = conv(value_, low, mac).reshape({b, heads_, dv, nk}).transpose(2, 3);
  torch::Tensor a = torch::softmax(torch::matmul(q, k) / std::sqrt(static_cast<double>(dqk)), -1);
  torch::Tensor fused = torch::matmul(a, v).transpose(2, 3).reshape({b, high_channels_, h, w});
  if (mac) mac->macs += b * heads_ * nq * nk * (dqk + dv);
  return high + conv(out_, fused, mac);
}

// ---- the network ----------------------------------------------------------------

LmscnetImpl::LmscnetImpl(const LmscnetParams& params, const ssc::GridSpec& grid, int input_channels)
    : params_(params), grid_(grid), input_channels_(input_channels) {
  if (grid.nx <= 0 || grid.ny <= 0 || grid.nz <= 0 || grid.nx % 8 || grid.ny % 8 || grid.nz % 8)
    throw std::invalid_argument("LMSCNet needs a grid whose nx, ny, nz are positive multiples of 8, got " +
                                std::to_string(grid.nx) + "x" + std::to_string(grid.ny) + "x" + std::to_string(grid.nz));
  if (input_channels != 1 && input_channels != 2)
    throw std::invalid_argument("LMSCNet input channels must be 1 or 2, got " + std::to_string(input_channels));
  bool known = false;
  for (const auto& v : lmscnet_variants()) known = known || v == params.variant;
  if (!known) throw std::invalid_argument("unknown LMSCNet variant '" + params.variant + "'");

  const int f = grid.nz;
  const int f2 = f * 3 / 2, f3 = 2 * f, f4 = f * 5 / 2;  // LMSCNet's 1.5 f, 2 f, 2.5 f
  const int h8 = f / 8, h4 = f / 4, h2 = f / 2;          // heights of the coarse grids
  enc1_ = register_module("enc1", encoder_level(input_channels * f, f, false));
  enc2_ = register_module("enc2", encoder_level(f, f2, true));
  enc3_ = register_module("enc3", encoder_level(f2, f3, true));
  enc4_ = register_module("enc4", encoder_level(f3, f4, true));
  out_1_8_ = register_module("out_1_8", conv3x3(f4, h8));
  up_1_8_ = register_module("up_1_8", upsample(h8, 2));
  conv_1_4_ = register_module("conv_1_4", conv3x3(f3 + h8, f3));
  out_1_4_ = register_module("out_1_4", conv3x3(f3, h4));
  up_1_4_ = register_module("up_1_4", upsample(h4, 2));
  up_1_8_to_1_2_ = register_module("up_1_8_to_1_2", upsample(h8, 4));
  conv_1_2_ = register_module("conv_1_2", conv3x3(f2 + h4 + h8, f2));
  out_1_2_ = register_module("out_1_2", conv3x3(f2, h2));
  up_1_2_ = register_module("up_1_2", upsample(h2, 2));
  up_1_4_to_1_1_ = register_module("up_1_4_to_1_1", upsample(h4, 4));
  up_1_8_to_1_1_ = register_module("up_1_8_to_1_1", upsample(h8, 8));
  conv_1_1_ = register_module("conv_1_1", conv3x3(f + h2 + h4 + h8, f));

  const int k = ssc::kNumClasses;
  const std::vector<int> dil = params.aspp_dilations();
  head_1_1_ = register_module("head_1_1", SegmentationHead(1, params.head_channels, k, dil));
  if (params.multi_scale()) {
    head_1_2_ = register_module("head_1_2", SegmentationHead(1, params.head_channels, k, dil));
    head_1_4_ = register_module("head_1_4", SegmentationHead(1, params.head_channels, k, dil));
    head_1_8_ = register_module("head_1_8", SegmentationHead(1, params.head_channels, k, dil));
  }
  if (params.cross_attention()) {
    const int qk = params.attention_qk_channels, nh = params.attention_heads;
    att_1_4_ = register_module("att_1_4", CrossAttentionSkip(f3, f4, qk, nh));
    att_1_2_ = register_module("att_1_2", CrossAttentionSkip(f2, f3, qk, nh));
    att_1_1_ = register_module("att_1_1", CrossAttentionSkip(f, f2, qk, nh));
  }
}

std::vector<int> LmscnetImpl::scales() const {
  if (params_.multi_scale()) return {1, 2, 4, 8};
  return {1};
}

LmscnetOutput LmscnetImpl::forward(const torch::Tensor& input, MacCounter* mac, bool finest_only) {
  const torch::Tensor e1 = encode(enc1_, input, mac);
  const torch::Tensor e2 = encode(enc2_, e1, mac);
  const torch::Tensor e3 = encode(enc3_, e2, mac);
  const torch::Tensor e4 = encode(enc4_, e3, mac);
  const bool att = params_.cross_attention();

  const torch::Tensor o8 = conv(out_1_8_, e4, mac);
  const torch::Tensor s3 = att ? att_1_4_->forward(e3, e4, mac) : e3;
  const torch::Tensor d4 = torch::relu(conv(conv_1_4_, torch::cat({deconv(up_1_8_, o8, mac), s3}, 1), mac));
  const torch::Tensor o4 = conv(out_1_4_, d4, mac);
  const torch::Tensor s2 = att ? att_1_2_->forward(e2, d4, mac) : e2;
  const torch::Tensor d2 = torch::relu(
      conv(conv_1_2_, torch::cat({deconv(up_1_4_, o4, mac), s2, deconv(up_1_8_to_1_2_, o8, mac)}, 1), mac));
  const torch::Tensor o2 = conv(out_1_2_, d2, mac);
  const torch::Tensor s1 = att ? att_1_1_->forward(e1, d2, mac) : e1;
  const torch::Tensor d1 = torch::relu(conv(
      conv_1_1_,
      torch::cat({deconv(up_1_2_, o2, mac), s1, deconv(up_1_4_to_1_1_, o4, mac), deconv(up_1_8_to_1_1_, o8, mac)}, 1),
      mac));

  // The 2-D channels become the height of a one-channel 3-D grid for each head.
  LmscnetOutput out;
  out.scores.push_back(head_1_1_->forward(d1.unsqueeze(1), mac));
  if (params_.multi_scale() && !finest_only) {
    out.scores.push_back(head_1_2_->forward(o2.unsqueeze(1), mac));
    out.scores.push_back(head_1_4_->forward(o4.unsqueeze(1), mac));
    out.scores.push_back(head_1_8_->forward(o8.unsqueeze(1), mac));
  }
  return out;
}

int64_t parameter_count(const torch::nn::Module& m) {
  int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

void best_class_per_voxel(const float* scores, int64_t frames, int64_t classes, int64_t voxels, uint8_t* out) {
  if (classes < 1 || classes > 256) throw std::invalid_argument("best_class_per_voxel: 1 to 256 classes");
  for (int64_t f = 0; f < frames; ++f) {
    const float* s = scores + f * classes * voxels;
    uint8_t* labels = out + f * voxels;
    std::fill(labels, labels + voxels, uint8_t{0});
    std::vector<float> best(s, s + voxels);
    // Class by class over contiguous rows: a later class wins only when
    // strictly larger, or a NaN over a number.
    for (int64_t c = 1; c < classes; ++c) {
      const float* row = s + c * voxels;
      for (int64_t v = 0; v < voxels; ++v) {
        const float x = row[v];
        if (x > best[v] || (std::isnan(x) && !std::isnan(best[v]))) {
          best[v] = x;
          labels[v] = static_cast<uint8_t>(c);
        }
      }
    }
  }
}

torch::Tensor frames_to_input(const std::vector<const ssc::SscFrame*>& frames, const ssc::GridSpec& grid,
                              int input_channels) {
  const size_t v = grid.voxel_count();
  const int64_t b = static_cast<int64_t>(frames.size());
  torch::Tensor bytes = torch::empty({b, input_channels, static_cast<int64_t>(v)}, torch::kUInt8);
  uint8_t* dst = bytes.data_ptr<uint8_t>();
  for (size_t i = 0; i < frames.size(); ++i) {
    const ssc::SscFrame& fr = *frames[i];
    if (fr.spec != grid || fr.input.size() != v)
      throw std::invalid_argument("frame " + std::to_string(i) + " does not fit the network's grid");
    std::copy(fr.input.begin(), fr.input.end(), dst + (i * input_channels) * v);
    if (input_channels == 2) {
      if (fr.free.size() != v) throw std::invalid_argument("frame " + std::to_string(i) + " has no free-space channel");
      std::copy(fr.free.begin(), fr.free.end(), dst + (i * input_channels + 1) * v);
    }
  }
  return bytes.reshape({b, input_channels * grid.nz, grid.ny, grid.nx}).to(torch::kFloat32);
}

torch::Tensor lmscnet_loss(const LmscnetOutput& out, const std::vector<torch::Tensor>& labels,
                           const torch::Tensor& class_weights) {
  torch::Tensor total = torch::zeros({}, torch::kFloat32);
  int terms = 0;
  for (size_t s = 0; s < out.scores.size(); ++s) {
    if (!(labels[s] != ssc::kIgnore).any().item<bool>()) continue;
    total = total + F::cross_entropy(out.scores[s], labels[s],
                                     F::CrossEntropyFuncOptions().weight(class_weights).ignore_index(ssc::kIgnore));
    ++terms;
  }
  return terms > 0 ? total / terms : total;
}

}  // namespace ranav::completion
