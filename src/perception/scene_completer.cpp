#include "perception/scene_completer.hpp"

#include <map>
#include <mutex>

#include "common/error.hpp"

namespace ranav {
namespace {

struct Registry {
  std::mutex mutex;
  SceneCompleterLoader loader;
  std::map<std::string, std::shared_ptr<const SceneCompleter>> loaded;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void set_scene_completer_loader(SceneCompleterLoader loader) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.loader = std::move(loader);
  r.loaded.clear();
}

std::shared_ptr<const SceneCompleter> load_scene_completer(const std::string& path) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (const auto it = r.loaded.find(path); it != r.loaded.end()) return it->second;
  if (!r.loader)
    throw InputError(path + ": learned perception needs a scene completion model, and this program has no "
                            "model loader (use the ranav binary)");
  std::shared_ptr<const SceneCompleter> c = r.loader(path);
  r.loaded.emplace(path, c);
  return c;
}

}  // namespace ranav
