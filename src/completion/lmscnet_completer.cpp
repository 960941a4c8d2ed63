#include "completion/lmscnet_completer.hpp"

#include "common/params.hpp"
#include "completion/ssc_model.hpp"

namespace ranav::completion {
namespace {

// The dataset generator's "lidar3d" and "tree" blocks as the training
// recorded them (training.data_generator.params); a model without them (made
// in a test, or before datasets recorded their parameters) gets the defaults.
// A block that is there but does not read is a bad model file.
CompletionSensor training_sensor(const SscModel& model, const std::string& path) {
  CompletionSensor s;
  const nlohmann::json& info = model.training_info();
  const nlohmann::json* params = nullptr;
  if (info.is_object() && info.contains("data_generator") && info["data_generator"].is_object() &&
      info["data_generator"].contains("params") && info["data_generator"]["params"].is_object())
    params = &info["data_generator"]["params"];
  if (!params) return s;
  const std::string where = path + ": training.data_generator.params";
  if (params->contains("lidar3d")) load_params(s.lidar, (*params)["lidar3d"], "/lidar3d", where);
  if (params->contains("tree")) load_params(s.tree, (*params)["tree"], "/tree", where);
  return s;
}

class LmscnetCompleter : public SceneCompleter {
 public:
  LmscnetCompleter(SscModel model, const std::string& path)
      : model_(std::move(model)), sensor_(training_sensor(model_, path)) {}
  const ssc::GridSpec& grid() const override { return model_.grid(); }
  bool needs_free_space() const override { return model_.input_channels() == 2; }
  std::vector<uint8_t> complete(const ssc::SscFrame& frame) const override {
    return model_.complete({&frame}).front();
  }
  CompletionSensor sensor() const override { return sensor_; }

 private:
  SscModel model_;
  CompletionSensor sensor_;
};

}  // namespace

std::shared_ptr<const SceneCompleter> load_lmscnet_completer(const std::string& path) {
  return std::make_shared<LmscnetCompleter>(SscModel::load(path), path);
}

void install_lmscnet_completer() {
  set_torch_threads(1);
  set_scene_completer_loader(load_lmscnet_completer);
}

}  // namespace ranav::completion
