#include "completion/lmscnet_completer.hpp"

#include "completion/ssc_model.hpp"
#include "perception/scene_completer.hpp"

namespace ranav::completion {
namespace {

class LmscnetCompleter : public SceneCompleter {
 public:
  explicit LmscnetCompleter(SscModel model) : model_(std::move(model)) {}
  const ssc::GridSpec& grid() const override { return model_.grid(); }
  bool needs_free_space() const override { return model_.input_channels() == 2; }
  std::vector<uint8_t> complete(const ssc::SscFrame& frame) const override {
    return model_.complete({&frame}).front();
  }

 private:
  SscModel model_;
};

}  // namespace

void install_lmscnet_completer() {
  set_torch_threads(1);
  set_scene_completer_loader([](const std::string& path) -> std::shared_ptr<const SceneCompleter> {
    return std::make_shared<LmscnetCompleter>(SscModel::load(path));
  });
}

}  // namespace ranav::completion
