#include "app/provenance.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>

#include "common/rng.hpp"
#include "ranav/build_info.hpp"

namespace ranav {

namespace {
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}
}  // namespace

std::string config_hash(const nlohmann::json& config) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(fnv1a64(config.dump())));
  return buf;
}

nlohmann::json make_provenance(const nlohmann::json& resolved_config, uint64_t master_seed,
                               const std::string& command_line) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  nlohmann::json p;
  p["program"] = "ranav";
  p["version"] = kRanavVersion;
  p["git_revision"] = kRanavGitRevision;
  p["compiler"] = std::string("g++ ") + __VERSION__;
  p["flags"] = kRanavCompileFlags;
  p["host"] = host;
  p["cpu"] = cpu_model();
  p["date_utc"] = utc_now();
  p["command"] = command_line;
  p["master_seed"] = master_seed;
  p["config_hash"] = config_hash(resolved_config);
  p["config"] = resolved_config;
  return p;
}

}  // namespace ranav
