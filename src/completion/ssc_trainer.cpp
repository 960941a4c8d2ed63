#include "completion/ssc_trainer.hpp"

#include <chrono>
#include <string>

#include "common/error.hpp"
#include "common/rng.hpp"
#include "completion/ssc_model_impl.hpp"

namespace ranav::completion {
namespace {

// The frames as uint8 tensors: inputs [N, C*nz, ny, nx] and one label tensor
// [N, nz/s, ny/s, nx/s] per scale s of the network.
struct FrameTensors {
  torch::Tensor input;
  std::vector<torch::Tensor> labels;
};

FrameTensors to_tensors(const std::vector<ssc::SscFrame>& frames, const ssc::GridSpec& grid, int input_channels,
                        const std::vector<int>& scales) {
  FrameTensors t;
  std::vector<const ssc::SscFrame*> ptrs;
  for (const auto& f : frames) ptrs.push_back(&f);
  try {
    t.input = frames_to_input(ptrs, grid, input_channels).to(torch::kUInt8);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("training frames: ") + e.what());
  }
  const int64_t n = static_cast<int64_t>(frames.size());
  for (int s : scales) {
    const ssc::GridSpec g = grid.scaled(s);
    torch::Tensor l = torch::empty({n, g.nz, g.ny, g.nx}, torch::kUInt8);
    uint8_t* dst = l.data_ptr<uint8_t>();
    for (size_t i = 0; i < frames.size(); ++i) {
      if (frames[i].label.size() != grid.voxel_count())
        throw InputError("training frame " + std::to_string(i) + ": label size does not match the grid");
      const std::vector<uint8_t> pooled = ssc::pool_labels(frames[i].label, grid, s);
      std::copy(pooled.begin(), pooled.end(), dst + i * g.voxel_count());
    }
    t.labels.push_back(l);
  }
  return t;
}

// A batch: the frames `idx`, each flipped along X and/or Y as `flips` says
// (bit 0: X, bit 1: Y), inputs as float and labels as int64.
std::pair<torch::Tensor, std::vector<torch::Tensor>> make_batch(const FrameTensors& t, const std::vector<int64_t>& idx,
                                                                const std::vector<int>& flips) {
  auto flip = [](torch::Tensor x, int f) {
    if (f & 1) x = torch::flip(x, {-1});
    if (f & 2) x = torch::flip(x, {-2});
    return x;
  };
  std::vector<torch::Tensor> in;
  std::vector<std::vector<torch::Tensor>> lab(t.labels.size());
  for (size_t i = 0; i < idx.size(); ++i) {
    in.push_back(flip(t.input[idx[i]], flips[i]));
    for (size_t s = 0; s < t.labels.size(); ++s) lab[s].push_back(flip(t.labels[s][idx[i]], flips[i]));
  }
  std::vector<torch::Tensor> labels;
  for (auto& l : lab) labels.push_back(torch::stack(l).to(torch::kLong));
  return {torch::stack(in).to(torch::kFloat32), labels};
}

// Consecutive batches of `size` over `order`; a last batch of one frame joins
// the one before (libtorch's 3-D convolutions are slow on a batch of 1).
std::vector<std::vector<int64_t>> batches(const std::vector<int64_t>& order, int size) {
  std::vector<std::vector<int64_t>> out;
  for (size_t i = 0; i < order.size(); i += static_cast<size_t>(size)) {
    std::vector<int64_t> b(order.begin() + static_cast<std::ptrdiff_t>(i),
                           order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), i + size)));
    if (b.size() == 1 && !out.empty())
      out.back().push_back(b.front());
    else
      out.push_back(std::move(b));
  }
  return out;
}

int frames_input_channels(const std::vector<ssc::SscFrame>& frames) {
  for (const auto& f : frames)
    if (f.free.empty()) return 1;
  return 2;
}

}  // namespace

SscTrainingResult train_ssc(const std::vector<ssc::SscFrame>& frames, const LmscnetParams& net,
                            const SscTrainingParams& train, uint64_t seed,
                            const std::function<void(const SscTrainingEpoch&)>& on_epoch) {
  if (frames.size() < 2) throw InputError("training needs at least 2 frames, got " + std::to_string(frames.size()));
  const ssc::GridSpec grid = frames.front().spec;
  for (size_t i = 1; i < frames.size(); ++i)
    if (frames[i].spec != grid) throw InputError("training frame " + std::to_string(i) + " has another grid than frame 0");
  set_torch_threads(train.threads);

  SscTrainingResult r{SscModel::create(net, grid, frames_input_channels(frames), seed), {}, {}, {}};
  Lmscnet& model = r.model.impl().net;
  for (const auto& f : frames) count_classes(f.label, r.counts);
  r.weights = class_weights(r.counts, train.frequency_offset);
  const torch::Tensor weights = torch::tensor(r.weights, torch::kFloat32);
  const FrameTensors data = to_tensors(frames, grid, r.model.input_channels(), model->scales());

  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(train.learning_rate)
                                                   .betas({train.adam_beta1, train.adam_beta2}));
  RandomStream stream(seed, "ssc-train", 0, "order-and-flips");
  double lr = train.learning_rate;
  model->train();
  for (int epoch = 1; epoch <= train.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<int64_t> order(frames.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
    for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[stream.index(i + 1)]);
    double loss_sum = 0.0;
    int steps = 0;
    for (const auto& b : batches(order, train.batch_size)) {
      std::vector<int> flips(b.size(), 0);
      if (train.random_flips)
        for (int& f : flips) f = static_cast<int>(stream.index(4));
      auto [input, labels] = make_batch(data, b, flips);
      adam.zero_grad();
      torch::Tensor loss = lmscnet_loss(model->forward(input), labels, weights);
      loss.backward();
      adam.step();
      loss_sum += loss.item<double>();
      ++steps;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    SscTrainingEpoch e{epoch, loss_sum / std::max(1, steps), lr, wall, static_cast<double>(frames.size()) / wall};
    r.epochs.push_back(e);
    if (on_epoch) on_epoch(e);
    lr *= train.lr_decay;
    for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
  }
  model->eval();
  return r;
}

double evaluate_loss(const SscModel& model, const std::vector<ssc::SscFrame>& frames, const std::vector<float>& weights) {
  torch::NoGradGuard no_grad;
  Lmscnet& net = model.impl().net;
  const FrameTensors data = to_tensors(frames, model.grid(), model.input_channels(), net->scales());
  std::vector<int64_t> all(frames.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int64_t>(i);
  double sum = 0.0;
  int n = 0;
  for (const auto& b : batches(all, 4)) {
    auto [input, labels] = make_batch(data, b, std::vector<int>(b.size(), 0));
    sum += lmscnet_loss(net->forward(input), labels, torch::tensor(weights, torch::kFloat32)).item<double>();
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace ranav::completion
