#include "app/runtime_module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <map>
#include <mutex>

#include "common/error.hpp"
#include "ranav/build_info.hpp"

namespace ranav {
namespace {

std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw SystemError("cannot find the running executable (/proc/self/exe)");
  const std::string exe(buf, static_cast<size_t>(n));
  const size_t slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

}  // namespace

std::vector<std::string> runtime_module_candidates(const std::string& name) {
  const std::string dir = executable_dir(), file = "lib" + name + ".so";
  return {dir + "/" + file, (std::filesystem::path(dir) / kRanavModuleDirFromBin / file).lexically_normal().string()};
}

void* runtime_module_entry(const std::string& name, const char* entry) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<void*, std::string>> opened;  // name -> handle, file
  std::lock_guard<std::mutex> lock(mutex);
  auto& [handle, path] = opened[name];
  if (!handle) {
    const std::vector<std::string> candidates = runtime_module_candidates(name);
    std::string tried;
    for (const std::string& c : candidates) {
      tried += (tried.empty() ? "" : ", ") + c;
      if (!std::filesystem::exists(c)) continue;
      // RTLD_NOW: a symbol the module needs and the executable lacks is an
      // error here, with its name, rather than a crash at its first call.
      handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = dlerror();
        throw SystemError(c + ": cannot load ranav's " + name + " module (" + (why ? why : "unknown") +
                          "); rebuild it with ranav (cmake --build build)");
      }
      path = c;
      break;
    }
    if (!handle)
      throw SystemError("ranav's " + name + " module is missing (looked for " + tried +
                        "); it is built with ranav (cmake --build build) and installed with it");
  }
  void* symbol = dlsym(handle, entry);
  if (!symbol) throw SystemError(path + ": no symbol " + entry + " (a module of another build?)");
  return symbol;
}

}  // namespace ranav
