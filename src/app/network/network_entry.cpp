// The entry points of the runtime module ranav_network (network_module.hpp).
#include "app/cli.hpp"
#include "app/network_module.hpp"
#include "completion/lmscnet_completer.hpp"
#include "completion/ssc_model.hpp"

namespace ranav {
namespace {

class LmscnetNetwork : public NetworkModule {
 public:
  std::shared_ptr<const SceneCompleter> load_completer(const std::string& path) const override {
    return completion::load_lmscnet_completer(path);
  }
};

}  // namespace
}  // namespace ranav

extern "C" {

const ranav::NetworkModule* ranav_network_module(int version) {
  if (version != ranav::kNetworkModuleVersion) return nullptr;
  // One intra-op thread, as install_lmscnet_completer sets it.
  ranav::completion::set_torch_threads(1);
  static const ranav::LmscnetNetwork network;
  return &network;
}

int ranav_module_main(int argc, char** argv) {
  ranav::completion::set_torch_threads(1);
  return ranav::run_commands(argc, argv, {ranav::register_train, ranav::register_eval_ssc, ranav::register_perceive});
}

}
