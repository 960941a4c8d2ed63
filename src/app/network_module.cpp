#include "app/network_module.hpp"

#include "app/runtime_module.hpp"

namespace ranav {

const NetworkModule& network_module() {
  static const NetworkModule& module = runtime_module_interface<NetworkModule>("ranav_network", kNetworkModuleEntry, kNetworkModuleVersion);
  return module;
}

void install_network_completer_loader() {
  set_scene_completer_loader([](const std::string& path) { return network_module().load_completer(path); });
}

}  // namespace ranav
