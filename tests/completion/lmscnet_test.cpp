// libtorch includes glog, whose CHECK macro would replace Catch's: torch first,
// then Catch's CHECK in its place.
#include "completion/ssc_model_impl.hpp"
#include "completion/ssc_trainer.hpp"
#undef CHECK
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "common/error.hpp"
#include "common/rng.hpp"

using namespace ranav;
using namespace ranav::completion;

namespace {

ssc::GridSpec tiny_grid() {
  ssc::GridSpec g;
  g.nx = 16;
  g.ny = 16;
  g.nz = 8;
  return g;
}

// A synthetic scene: a ground layer and a few box "buildings" of random
// height; the input sees the ground near the centre and the top and the
// south face of every box, the label is the complete grid.
ssc::SscFrame synthetic_frame(const ssc::GridSpec& g, uint64_t seed, bool with_free) {
  RandomStream rng(seed, "lmscnet-test", 0, "frame");
  ssc::SscFrame f;
  f.spec = g;
  f.input.assign(g.voxel_count(), 0);
  f.label.assign(g.voxel_count(), ssc::Empty);
  for (int y = 0; y < g.ny; ++y)
    for (int x = 0; x < g.nx; ++x) {
      f.label[g.index(x, y, 0)] = ssc::Ground;
      if ((x + y) % 3 == 0) f.input[g.index(x, y, 0)] = 1;
    }
  for (int b = 0; b < 3; ++b) {
    const int x0 = static_cast<int>(rng.index(g.nx - 4)), y0 = static_cast<int>(rng.index(g.ny - 4));
    const int h = 2 + static_cast<int>(rng.index(g.nz - 2));
    const uint8_t cls = b == 2 ? ssc::Vehicle : ssc::Building;
    for (int z = 1; z < h; ++z)
      for (int y = y0; y < y0 + 3; ++y)
        for (int x = x0; x < x0 + 3; ++x) {
          f.label[g.index(x, y, z)] = cls;
          if (z == h - 1 || y == y0) f.input[g.index(x, y, z)] = 1;
        }
  }
  if (with_free) {
    f.free.assign(g.voxel_count(), 0);
    for (size_t i = 0; i < f.free.size(); ++i) f.free[i] = f.label[i] == ssc::Empty && i % 2 == 0;
  }
  return f;
}

LmscnetParams variant(const std::string& name) {
  LmscnetParams p;
  p.variant = name;
  return p;
}

}  // namespace

TEST_CASE("LMSCNet predicts class scores at 1:1, 1:2, 1:4 and 1:8, LMSCNet-SS at 1:1 only", "[completion]") {
  torch::NoGradGuard no_grad;
  set_torch_threads(1);
  const ssc::GridSpec g = tiny_grid();
  const int k = ssc::kNumClasses;
  for (const std::string name : {"lmscnet", "lmscnet-xattn", "lmscnet-ss"}) {
    for (int channels : {1, 2}) {
      INFO(name << ", " << channels << " input channel(s)");
      SscModel m = SscModel::create(variant(name), g, channels, 1);
      const auto out = m.impl().net->forward(torch::zeros({2, channels * g.nz, g.ny, g.nx}));
      const std::vector<int> scales = name == "lmscnet-ss" ? std::vector<int>{1} : std::vector<int>{1, 2, 4, 8};
      REQUIRE(out.scores.size() == scales.size());
      for (size_t i = 0; i < scales.size(); ++i) {
        const int s = scales[i];
        CHECK(out.scores[i].sizes().vec() == std::vector<int64_t>{2, k, g.nz / s, g.ny / s, g.nx / s});
      }
    }
  }
  // The default grid, whose 1:8 grid is a single layer.
  SscModel m = SscModel::create(variant("lmscnet"), ssc::GridSpec{}, 1, 1);
  const auto out = m.impl().net->forward(torch::zeros({2, 8, 64, 64}));
  CHECK(out.scores[0].sizes().vec() == std::vector<int64_t>{2, k, 8, 64, 64});
  CHECK(out.scores[3].sizes().vec() == std::vector<int64_t>{2, k, 1, 8, 8});
}

TEST_CASE("a grid LMSCNet cannot pool to 1:8 is an input error", "[completion]") {
  ssc::GridSpec g = tiny_grid();
  g.nz = 4;
  CHECK_THROWS_AS(SscModel::create(variant("lmscnet"), g, 1, 1), InputError);
  LmscnetParams p = variant("lmscnet-xattn");
  p.attention_heads = 3;  // does not divide the skips' 8, 12, 16 channels
  CHECK_THROWS_AS(SscModel::create(p, tiny_grid(), 1, 1), InputError);
}

TEST_CASE("the MAC count of a segmentation head is the sum of its convolutions'", "[completion]") {
  torch::NoGradGuard no_grad;
  set_torch_threads(1);
  SegmentationHead head(1, 8, static_cast<int>(ssc::kNumClasses), std::vector<int>{1, 2, 3});
  MacCounter mac;
  head->forward(torch::zeros({2, 1, 8, 64, 64}), &mac);
  const int64_t voxels = 2 * 8 * 64 * 64;
  // conv0 (1 -> 8), 3 dilations x 2 convolutions (8 -> 8), classes (8 -> 7), all 3x3x3.
  CHECK(mac.macs == voxels * 27 * (8 * 1 + 6 * 8 * 8 + 7 * 8));
}

TEST_CASE("a few training steps on a tiny grid lower the loss", "[completion]") {
  const ssc::GridSpec g = tiny_grid();
  std::vector<ssc::SscFrame> frames;
  for (uint64_t i = 0; i < 8; ++i) frames.push_back(synthetic_frame(g, i, false));
  SscTrainingParams train;
  train.epochs = 8;
  train.batch_size = 4;
  train.threads = 1;
  for (const std::string name : {"lmscnet", "lmscnet-ss", "lmscnet-xattn"}) {
    INFO(name);
    const SscTrainingResult r = train_ssc(frames, variant(name), train, 3);
    REQUIRE(r.epochs.size() == 8u);
    CHECK(r.epochs.back().mean_loss < 0.8 * r.epochs.front().mean_loss);
    // Held-out frames of the same kind: better than the untrained network.
    std::vector<ssc::SscFrame> held_out{synthetic_frame(g, 100, false), synthetic_frame(g, 101, false)};
    const SscModel untrained = SscModel::create(variant(name), g, 1, 3);
    CHECK(evaluate_loss(r.model, held_out, r.weights) < evaluate_loss(untrained, held_out, r.weights));
    if (name == "lmscnet") {
      // One thread: the same data, parameters and seed give the same weights.
      const SscTrainingResult again = train_ssc(frames, variant(name), train, 3);
      const auto pa = r.model.impl().net->parameters(), pb = again.model.impl().net->parameters();
      REQUIRE(pa.size() == pb.size());
      for (size_t i = 0; i < pa.size(); ++i) CHECK(torch::equal(pa[i], pb[i]));
    }
  }
}

TEST_CASE("inference is deterministic with a fixed seed and one thread, and survives save and load", "[completion]") {
  set_torch_threads(1);
  const ssc::GridSpec g = tiny_grid();
  std::vector<ssc::SscFrame> frames;
  for (uint64_t i = 0; i < 3; ++i) frames.push_back(synthetic_frame(g, i, true));
  std::vector<const ssc::SscFrame*> ptrs{&frames[0], &frames[1], &frames[2]};
  const SscModel a = SscModel::create(variant("lmscnet-xattn"), g, 2, 11);
  const SscModel b = SscModel::create(variant("lmscnet-xattn"), g, 2, 11);
  const SscModel c = SscModel::create(variant("lmscnet-xattn"), g, 2, 12);
  const auto pa = a.complete(ptrs);
  REQUIRE(pa.size() == 3u);
  CHECK(pa == b.complete(ptrs));
  CHECK(pa != c.complete(ptrs));
  CHECK(pa == a.complete(ptrs));
  for (const auto& p : pa) {
    REQUIRE(p.size() == g.voxel_count());
    for (uint8_t v : p) REQUIRE(v < ssc::kNumClasses);
  }

  const std::string path = "lmscnet_test_model.pt";
  a.save(path);
  const SscModel loaded = SscModel::load(path);
  std::remove(path.c_str());
  CHECK(loaded.method() == "lmscnet-xattn");
  CHECK(loaded.grid() == g);
  CHECK(loaded.input_channels() == 2);
  CHECK(loaded.parameter_count() == a.parameter_count());
  CHECK(loaded.complete(ptrs) == pa);
}

TEST_CASE("a missing, foreign or corrupt model file is an input error naming the file", "[completion]") {
  CHECK_THROWS_WITH(SscModel::load("no/such/model.pt"), Catch::Contains("no/such/model.pt"));
  const std::string path = "lmscnet_test_garbage.pt";
  { std::ofstream(path) << "not a model"; }
  CHECK_THROWS_AS(SscModel::load(path), InputError);
  {
    // A valid libtorch archive that is not ours.
    torch::serialize::OutputArchive archive;
    archive.write("weights", torch::ones({3}));
    archive.save_to(path);
  }
  CHECK_THROWS_WITH(SscModel::load(path), Catch::Contains("ranav_meta"));
  std::remove(path.c_str());
}

TEST_CASE("a frame of another grid is an input error at inference", "[completion]") {
  const SscModel m = SscModel::create(variant("lmscnet"), tiny_grid(), 1, 1);
  ssc::GridSpec other = tiny_grid();
  other.nx = 24;
  const ssc::SscFrame f = synthetic_frame(other, 1, false);
  CHECK_THROWS_AS(m.complete({&f}), InputError);
}

TEST_CASE("a frame's scores do not depend on the batch it runs in (one frame takes the fast path too)",
          "[completion]") {
  set_torch_threads(1);
  const ssc::GridSpec g;  // the default 64 x 64 x 8 grid, where libtorch's batch-1 Conv3d path differs
  std::vector<ssc::SscFrame> frames;
  for (uint64_t i = 0; i < 3; ++i) frames.push_back(synthetic_frame(g, 20 + i, true));
  const SscModel m = SscModel::create(variant("lmscnet"), g, 2, 5);
  torch::NoGradGuard no_grad;
  const torch::Tensor batch = frames_to_input({&frames[0], &frames[1], &frames[2]}, g, 2);
  const torch::Tensor together = m.impl().net->forward(batch, nullptr, true).scores.front();
  for (int64_t i = 0; i < 3; ++i) {
    const torch::Tensor alone = m.impl().net->forward(batch.narrow(0, i, 1).contiguous(), nullptr, true).scores.front();
    INFO((alone - together.narrow(0, i, 1)).abs().max().item<float>());
    CHECK(torch::equal(alone, together.narrow(0, i, 1)));
  }
  // The finest-only pass gives the full pass's 1:1 scores.
  CHECK(torch::equal(m.impl().net->forward(batch).scores.front(), together));
  CHECK(m.complete({&frames[0], &frames[1], &frames[2]}, 1) == m.complete({&frames[0], &frames[1], &frames[2]}, 3));
}

TEST_CASE("the labels of a frame are torch's argmax of its scores: first class on ties, NaN above numbers",
          "[completion]") {
  // Scores from a few values, so that ties are common, and a few NaNs.
  const int64_t frames = 2, classes = 7, voxels = 3 * 5 * 4;
  RandomStream rng(3, "argmax-test", 0, "scores");
  torch::Tensor scores = torch::empty({frames, classes, voxels}, torch::kFloat32);
  float* s = scores.data_ptr<float>();
  for (int64_t i = 0; i < scores.numel(); ++i) {
    const double u = rng.uniform(0.0, 1.0);
    s[i] = u < 0.05 ? std::nanf("") : static_cast<float>(std::floor(u * 4.0)) - 1.0f;
  }
  const torch::Tensor expected = scores.argmax(1).to(torch::kUInt8).contiguous();
  std::vector<uint8_t> labels(static_cast<size_t>(frames * voxels));
  best_class_per_voxel(s, frames, classes, voxels, labels.data());
  const uint8_t* e = expected.data_ptr<uint8_t>();
  int ties = 0, nans = 0, mismatches = 0;
  for (int64_t f = 0; f < frames; ++f)
    for (int64_t v = 0; v < voxels; ++v) {
      const size_t i = static_cast<size_t>(f * voxels + v);
      mismatches += labels[i] != e[i];
      std::vector<float> col;
      for (int64_t c = 0; c < classes; ++c) col.push_back(s[(f * classes + c) * voxels + v]);
      nans += std::any_of(col.begin(), col.end(), [](float x) { return std::isnan(x); });
      const float top = *std::max_element(col.begin(), col.end());
      ties += std::count(col.begin(), col.end(), top) > 1;
    }
  REQUIRE(ties > 20);
  REQUIRE(nans > 20);
  CHECK(mismatches == 0);
}
