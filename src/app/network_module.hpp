// The network (LMSCNet on libtorch) as the rest of ranav reaches it: the
// runtime module ranav_network (runtime_module.hpp), loaded the first time
// learned perception reads a model or a network command runs. The module
// holds src/completion and the commands train, eval-ssc and perceive.
#pragma once
#include <memory>
#include <string>

#include "perception/scene_completer.hpp"

namespace ranav {

/// What the network module offers besides its commands.
class NetworkModule {
 public:
  virtual ~NetworkModule() = default;
  /// The LMSCNet model stored at `path` as a SceneCompleter. Throws
  /// InputError naming `path` when it cannot be read as a model.
  virtual std::shared_ptr<const SceneCompleter> load_completer(const std::string& path) const = 0;
};

/// Interface version: the module's entry returns nothing for another one.
constexpr int kNetworkModuleVersion = 1;

/// The C symbol of the module's entry, `const NetworkModule* entry(int version)`.
constexpr const char* kNetworkModuleEntry = "ranav_network_module";

/// The network module, loaded on the first call (thread-safe). Throws
/// SystemError (exit code 3) when it cannot be loaded.
const NetworkModule& network_module();

/// Makes learned perception read its models through the network module
/// (perception's SceneCompleter loader), without loading it yet.
void install_network_completer_loader();

}  // namespace ranav
