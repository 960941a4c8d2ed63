// `ranav run --trace DIR`: a trace file per trial with a frame per scan,
// records identical to a run without it, and a clear exit 2 for a folder
// that cannot take the traces.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {
const std::string kRun =
    "run scenarios/sample_walkers.json --planner ranav --trials 2 --set trials.timeout_s=6 --out ";
}  // namespace

TEST_CASE("ranav run --trace writes a frame per scan and leaves the records as they are") {
  const fs::path plain = test::scratch_dir("trace_plain"), traced = test::scratch_dir("trace_traced");
  const fs::path traces = traced / "traces";
  const test::CliResult a = test::run_ranav(kRun + plain.string());
  const test::CliResult b = test::run_ranav(kRun + traced.string() + " --trace " + traces.string());
  INFO(a.output << b.output);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(test::records_without_timings(plain / "trials.jsonl") ==
        test::records_without_timings(traced / "trials.jsonl"));
  for (const auto& rec : read_trials_jsonl((traced / "trials.jsonl").string(), false)) {
    const fs::path file = traces / ("sample_walkers_ranav_" + std::to_string(rec.trial) + ".trace.jsonl");
    REQUIRE(fs::exists(file));
    std::istringstream in(test::read_text(file));
    long frames = 0;
    bool perceived_walker = false;
    for (std::string line; std::getline(in, line); ++frames) {
      const auto f = nlohmann::json::parse(line);
      CHECK(f.at("objects").size() == 5);
      for (const auto& o : f.at("perceived")) perceived_walker = perceived_walker || o.at("class") == "person";
    }
    // 10 Hz scans from t = 0 until the trial ended.
    CHECK(std::abs(static_cast<double>(frames) - rec.flight_s * 10.0) <= 1.0);
    CHECK(perceived_walker);
  }
  for (const auto& e : fs::directory_iterator(traces))
    CHECK(e.path().string().find(".tmp") == std::string::npos);  // written atomically
}

TEST_CASE("ranav run --trace with a folder that is a file exits 2 and says why") {
  const fs::path dir = test::scratch_dir("trace_bad");
  const fs::path file = dir / "not_a_folder";
  std::ofstream(file) << "x";
  const test::CliResult r = test::run_ranav(kRun + (dir / "out").string() + " --trace " + file.string());
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find("not_a_folder: exists and is not a directory") != std::string::npos);
  const test::CliResult under = test::run_ranav(kRun + (dir / "out").string() + " --trace " + (file / "sub").string());
  INFO(under.output);
  CHECK(under.code == 2);
  CHECK(under.output.find("cannot create directory") != std::string::npos);
  if (::geteuid() != 0) {  // root writes anywhere
    const fs::path locked = dir / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    const test::CliResult ro = test::run_ranav(kRun + (dir / "out").string() + " --trace " + locked.string());
    fs::permissions(locked, fs::perms::owner_all);
    INFO(ro.output);
    CHECK(ro.code == 2);
    CHECK(ro.output.find("directory is not writable") != std::string::npos);
  }
}
