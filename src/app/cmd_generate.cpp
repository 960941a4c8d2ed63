// `ranav generate FAMILY --count N --seed S --out DIR [--set FAMILY.key=value]...`:
// scenes of the suite's families (docs/suite.md), each checked before it is
// written, with its difficulty measures and the blind-flight success of
// `straight` over its trials. Byte-identical for the same seed, parameters
// and binary, whatever --jobs is.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "app/cli.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/params.hpp"
#include "metrics/results_io.hpp"
#include "sim/trial.hpp"
#include "suite/scene_generator.hpp"

namespace ranav {

namespace {

namespace fs = std::filesystem;

/// The master seed of the blind-flight measure: `ranav bench`'s default, so
/// that blind_success is what `straight` gets in a bench of the suite.
constexpr uint64_t kBlindSeed = 1;

struct Job {
  std::string family;
  int index = 0;
};

int count_blind_successes(const Scenario& s) {
  TrialOptions opt;
  opt.master_seed = kBlindSeed;
  int ok = 0;
  for (int t = 0; t < s.trials.count; ++t) ok += run_trial(s, "straight", t, opt).outcome == Outcome::Success;
  return ok;
}

/// Generates, measures and writes one scene; returns its line of the summary.
std::string make_scene(const SceneGenerator& gen, const Job& job, uint64_t seed, const std::string& out) {
  GeneratedScene scene = gen.generate(job.family, seed, job.index);
  add_blind_measure(scene, count_blind_successes(scene.scenario), scene.scenario.trials.count, kBlindSeed);
  const std::string text = scene_text(scene.document);
  parse_generated(text, scene.name);  // the file as written validates
  write_file_atomic((fs::path(out) / (scene.name + ".json")).string(), text);
  const auto& m = scene.document["generator"]["measures"];
  return scene.name + "  attempt " + std::to_string(scene.attempt) + "  blind " +
         std::to_string(static_cast<int>(std::lround(100.0 * m["blind_success"].get<double>()))) + " %  band " +
         m["band"].get<std::string>() + "  margin band " + m["margin_band"].get<std::string>();
}

void list_params(const SceneGenerator& gen, const std::vector<std::string>& families) {
  for (const auto& name : families) {
    std::cout << name << ":\n";
    Family* f = gen.family(name);
    if (!f) {
      std::cout << "  (the other families' parameters)\n";
      continue;
    }
    ParamTable t;
    f->describe(t);
    for (const ParamInfo& e : t.entries())
      std::cout << "  " << name << "." << e.key << " = " << e.default_value.dump() << "    " << e.doc << "\n";
  }
}

}  // namespace

void register_generate(CLI::App& app, int& exit_code) {
  struct Args {
    std::string family;
    int count = 20;
    uint64_t seed = 1;
    std::string out;
    std::vector<std::string> sets;
    int jobs = 1;
    bool list = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate checked scenes of a suite family (docs/suite.md)");
  cmd->add_option("family", args->family, "Family name, or `all` for every family")->required();
  cmd->add_option("--count", args->count, "Scenes per family (scene i is the same whatever the count)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Generator seed")->capture_default_str();
  cmd->add_option("--out", args->out, "Folder the scenes are written to (FAMILY_INDEX.json)");
  cmd->add_option("--set", args->sets, "A family parameter: FAMILY.key=value (repeatable; see --list-params)");
  cmd->add_option("--jobs,-j", args->jobs, "Scenes generated at once (the files are identical for any value)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--list-params", args->list, "List every family's parameters and defaults, then exit");
  cmd->callback([args, &exit_code] {
    SceneGenerator gen;
    for (const auto& s : args->sets) gen.set(s);
    std::vector<std::string> families{args->family};
    if (args->family == "all") families = family_names();
    const auto& names = family_names();
    if (std::find(names.begin(), names.end(), args->family) == names.end() && args->family != "all")
      throw InputError("generate: unknown family '" + args->family + "'" + did_you_mean_hint(args->family, names));
    if (args->list) {
      list_params(gen, families);
      exit_code = 0;
      return;
    }
    if (args->out.empty()) throw InputError("generate: --out DIR is required");
    std::vector<Job> jobs;
    for (const auto& f : families)
      for (int i = 0; i < args->count; ++i) jobs.push_back({f, i});
    ensure_directory(args->out);
    std::vector<std::string> lines(jobs.size());
    std::vector<std::string> errors(jobs.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t i = next++; i < jobs.size(); i = next++) {
        try {
          lines[i] = make_scene(gen, jobs[i], args->seed, args->out);
        } catch (const InputError& e) {
          errors[i] = e.what();
        }
      }
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < std::min<int>(args->jobs, static_cast<int>(jobs.size())); ++k) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
    int written = 0, failed = 0;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (!errors[i].empty()) {
        std::cerr << "ranav generate: " << errors[i] << "\n";
        ++failed;
      } else {
        std::cout << lines[i] << "\n";
        ++written;
      }
    }
    std::cout << written << " scenes written to " << args->out << "/\n";
    exit_code = failed ? 2 : 0;
  });
}

}  // namespace ranav
