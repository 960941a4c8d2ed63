// LMSCNet behind perception's SceneCompleter interface, for the closed loop
// (`perception_mode=lmscnet`).
#pragma once

namespace ranav::completion {

/// Installs the loader that reads an SscModel file as a SceneCompleter
/// (perception/scene_completer.hpp) and sets libtorch to one intra-op thread:
/// trials run in parallel on their own threads, and one thread makes each
/// frame's completion independent of the machine's load.
void install_lmscnet_completer();

}  // namespace ranav::completion
