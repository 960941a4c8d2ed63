#include "completion/ssc_model.hpp"

#include <algorithm>
#include <fstream>
#include <malloc.h>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/shipped_file.hpp"
#include "completion/ssc_model_impl.hpp"

namespace ranav::completion {
namespace {

constexpr const char* kFormat = "ranav-ssc-model";
constexpr int kVersion = 1;
constexpr const char* kMetaKey = "ranav_meta";

// libtorch's messages end in a C++ backtrace: keep the first line.
std::string first_line(const char* what) {
  std::string s(what);
  const size_t nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

nlohmann::json describe_json(const SscModel& m) {
  nlohmann::json meta;
  meta["format"] = kFormat;
  meta["version"] = kVersion;
  meta["method"] = m.method();
  LmscnetParams p = m.params();
  meta["network"] = params_to_json(p);
  ssc::GridSpec g = m.grid();
  meta["grid"] = params_to_json(g);
  meta["input_channels"] = m.input_channels();
  meta["training"] = m.training_info();
  return meta;
}

void keep_tensor_buffers() {
  // libtorch frees a convolution's workspace (tens of MB at 64x64x8) after
  // every call; glibc returns blocks that large to the kernel, so each call
  // page-faulted its buffers in anew: a quarter of the samples were page
  // faults (perf) and a third of the run system time. Blocks up to 256 MiB
  // now stay in the heap.
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
  });
}

}  // namespace

void set_torch_threads(int threads) {
  torch::set_num_threads(std::max(1, threads));
}

SscModel SscModel::create(const LmscnetParams& params, const ssc::GridSpec& grid, int input_channels, uint64_t seed) {
  keep_tensor_buffers();
  SscModel m;
  m.impl_ = std::make_shared<Impl>();
  torch::manual_seed(seed);
  try {
    m.impl_->net = Lmscnet(params, grid, input_channels);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  m.impl_->net->eval();
  return m;
}

void SscModel::save(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  archive.write(kMetaKey, c10::IValue(describe_json(*this).dump()));
  impl_->net->save(archive);
  std::ostringstream bytes;
  archive.save_to(bytes);
  write_file_atomic(path, bytes.str());
}

SscModel SscModel::load(const std::string& path) {
  keep_tensor_buffers();
  // The default, results/models/lmscnet.pt, is found from outside the repository too.
  const std::string file = find_shipped_file(path);
  if (file.empty() || !std::ifstream(file, std::ios::binary)) {
    std::string places;
    for (const auto& c : shipped_file_candidates(path)) places += (places.empty() ? "" : ", ") + c;
    throw InputError(path + ": cannot open the model file (looked in " + places +
                     "); `ranav train` writes one, --model FILE or planner.NAME.lmscnet_model=FILE names it");
  }
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file);
  } catch (const c10::Error& e) {
    throw InputError(path + ": not a ranav SSC model (libtorch: " + first_line(e.what_without_backtrace()) + ")");
  }
  c10::IValue meta_value;
  if (!archive.try_read(kMetaKey, meta_value) || !meta_value.isString())
    throw InputError(path + ": a libtorch archive without ranav's model description (" + kMetaKey + ")");
  nlohmann::json meta = nlohmann::json::parse(meta_value.toStringRef(), nullptr, false);
  if (meta.is_discarded() || !meta.is_object() || meta.value("format", "") != kFormat)
    throw InputError(path + ": " + kMetaKey + " is not a " + kFormat + " description");
  if (meta.value("version", 0) != kVersion)
    throw InputError(path + ": model format version " + meta.value("version", nlohmann::json()).dump() +
                     ", this build reads version " + std::to_string(kVersion));
  for (const char* key : {"network", "grid", "input_channels"})
    if (!meta.contains(key)) throw InputError(path + ": model description lacks '" + key + "'");
  LmscnetParams params;
  load_params(params, meta["network"], "/network", path);
  ssc::GridSpec grid;
  load_params(grid, meta["grid"], "/grid", path);
  if (!meta["input_channels"].is_number_integer()) throw InputError(path + ": /input_channels is not an integer");
  SscModel m;
  m.impl_ = std::make_shared<Impl>();
  try {
    m.impl_->net = Lmscnet(params, grid, meta["input_channels"].get<int>());
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": " + e.what());
  }
  try {
    m.impl_->net->load(archive);
  } catch (const c10::Error& e) {
    throw InputError(path + ": the weights do not fit the described network (libtorch: " +
                     first_line(e.what_without_backtrace()) + ")");
  }
  m.impl_->net->eval();
  if (meta.contains("training")) m.impl_->training = meta["training"];
  return m;
}

const std::string& SscModel::method() const { return impl_->net->params().variant; }
const LmscnetParams& SscModel::params() const { return impl_->net->params(); }
const ssc::GridSpec& SscModel::grid() const { return impl_->net->grid(); }
int SscModel::input_channels() const { return impl_->net->input_channels(); }
const nlohmann::json& SscModel::training_info() const { return impl_->training; }
void SscModel::set_training_info(nlohmann::json info) { impl_->training = std::move(info); }
int64_t SscModel::parameter_count() const { return completion::parameter_count(*impl_->net); }

int64_t SscModel::macs_per_frame() const {
  torch::NoGradGuard no_grad;
  const ssc::GridSpec& g = grid();
  MacCounter mac;
  impl_->net->forward(torch::zeros({2, input_channels() * g.nz, g.ny, g.nx}), &mac);
  return mac.macs / 2;
}

std::vector<std::vector<uint8_t>> SscModel::complete(const std::vector<const ssc::SscFrame*>& frames, int batch) const {
  c10::InferenceMode inference;
  const int b = std::max(1, batch);
  std::vector<std::vector<uint8_t>> out;
  out.reserve(frames.size());
  for (size_t start = 0; start < frames.size(); start += static_cast<size_t>(b)) {
    std::vector<const ssc::SscFrame*> chunk(frames.begin() + static_cast<std::ptrdiff_t>(start),
                                            frames.begin() + static_cast<std::ptrdiff_t>(std::min(frames.size(), start + b)));
    const size_t real = chunk.size();
    torch::Tensor input;
    try {
      input = frames_to_input(chunk, grid(), input_channels());
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("SSC model (") + method() + "): " + e.what());
    }
    const torch::Tensor scores = impl_->net->forward(input, nullptr, true).scores.front().contiguous();
    const size_t v = grid().voxel_count();
    std::vector<uint8_t> labels(real * v);
    best_class_per_voxel(scores.data_ptr<float>(), static_cast<int64_t>(real), scores.size(1), static_cast<int64_t>(v),
                         labels.data());
    for (size_t i = 0; i < real; ++i) out.emplace_back(labels.begin() + i * v, labels.begin() + (i + 1) * v);
  }
  return out;
}

}  // namespace ranav::completion
