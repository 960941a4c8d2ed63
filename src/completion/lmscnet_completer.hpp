// LMSCNet behind perception's SceneCompleter interface, for the closed loop
// (`perception_mode=lmscnet`).
#pragma once
#include <memory>
#include <string>

#include "perception/scene_completer.hpp"

namespace ranav::completion {

/// The model stored at `path` (SscModel::load) as a SceneCompleter that
/// reports the sensing of its training data. Throws InputError naming `path`.
std::shared_ptr<const SceneCompleter> load_lmscnet_completer(const std::string& path);

/// Installs load_lmscnet_completer as perception's SceneCompleter loader
/// in-process (the tests'; ranav loads it through its network module) and sets libtorch to one intra-op thread:
/// trials run in parallel on their own threads, and one thread makes each
/// frame's completion independent of the machine's load.
void install_lmscnet_completer();

}  // namespace ranav::completion
