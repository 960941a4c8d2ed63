// Parts of ranav that are loaded when a command first needs them (dlopen),
// not when the program starts: libtorch (the network) and OpenCV with OSMesa
// (the figures) cost about 0.6 s and 200 MB at start-up, and most commands
// never use them. Each part is a shared module `lib<name>.so` built beside
// the `ranav` executable; its own code calls into the rest of ranav through
// the executable's exported symbols, so ranav's state (the loaded models, the
// command line) exists once.
#pragma once
#include <string>
#include <vector>

#include "common/error.hpp"

namespace ranav {

/// Where the module's file lib<name>.so is looked for, in this order: the
/// folder of the running executable (a build tree: build/ranav beside
/// build/lib<name>.so), then lib/ranav/ of an installed tree (relative to
/// its bin/), so that it is found whatever the working directory.
std::vector<std::string> runtime_module_candidates(const std::string& name);

/// Opens the module `name` once per process (thread-safe; later calls return
/// the same address) and returns its exported C symbol `entry`. Throws
/// SystemError (exit code 3) naming the files and the loader's message when
/// the module is missing, does not load, or lacks the symbol.
void* runtime_module_entry(const std::string& name, const char* entry);

/// The interface a module's entry `const Interface* entry(int version)`
/// returns; the entry returns nothing when the module was built with another
/// `version` of the interface, and this throws SystemError then.
template <class Interface>
const Interface& runtime_module_interface(const std::string& name, const char* entry, int version) {
  using Entry = const Interface* (*)(int);
  const Interface* i = reinterpret_cast<Entry>(runtime_module_entry(name, entry))(version);
  if (!i) throw SystemError("ranav's " + name + " module is of another ranav version; rebuild it with ranav");
  return *i;
}

}  // namespace ranav
