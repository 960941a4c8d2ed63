// The runtime modules (src/app/runtime_module.hpp): commands that need no
// network and no figures start without libtorch, OpenCV or OSMesa; the
// modules are found beside build/ranav; a ranav without them says which file
// is missing and exits 3 instead of crashing.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "tests/app/ranav_cli.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {

// The shared objects the dynamic loader opened while `ranav <args>` ran.
std::string loaded_objects(const std::string& args) {
  return test::run_command("LD_DEBUG=files " + std::string(RANAV_BINARY) + " " + args).output;
}

bool mentions(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

}  // namespace

TEST_CASE("ranav --help, validate and a trial without learned perception load neither libtorch nor OpenCV",
          "[app][runtime_module]") {
  const fs::path out = test::scratch_dir("runtime_module_run");
  for (const std::string args :
       {std::string("--help"), std::string("validate scenarios/sample_empty.json"),
        "run scenarios/sample_empty.json --planner ranav --trials 1 --out " + out.string()}) {
    const std::string log = loaded_objects(args);
    INFO(args << "\n" << log.substr(0, 4000));
    REQUIRE(mentions(log, "libc.so"));  // LD_DEBUG did report the loads
    CHECK_FALSE(mentions(log, "libtorch"));
    CHECK_FALSE(mentions(log, "libopencv"));
    CHECK_FALSE(mentions(log, "libOSMesa"));
  }
  // `render --help` and `train --help` are the modules' own: they load them.
  CHECK(mentions(loaded_objects("render --help"), "libranav_render_command.so"));
  CHECK(mentions(loaded_objects("train --help"), "libtorch"));
}

TEST_CASE("the figures of other commands load no video or image codec library", "[app][runtime_module]") {
  // OpenCV's imgcodecs and videoio bring GDAL, GStreamer and FFmpeg, about
  // 50 MB resident: only `render` (videos) needs them.
  const fs::path out = test::scratch_dir("runtime_module_figures");
  const std::string log = loaded_objects("pathbench --maps 2 --jobs 1 --out " + out.string());
  INFO(log.substr(0, 4000));
  REQUIRE(fs::exists(out / "risk_static_5x5.png"));
  CHECK(mentions(log, "libranav_figures.so"));
  CHECK(mentions(log, "libOSMesa"));
  CHECK_FALSE(mentions(log, "libopencv_imgcodecs"));
  CHECK_FALSE(mentions(log, "libopencv_videoio"));
  CHECK_FALSE(mentions(log, "libgdal"));
}

TEST_CASE("the module commands run from the build tree whatever the working directory", "[app][runtime_module]") {
  const fs::path cwd = test::scratch_dir("runtime_module_cwd");
  for (const char* command : {"render", "train", "eval-ssc", "perceive"}) {
    const test::CliResult r = test::run_ranav(std::string(command) + " --help", cwd.string());
    INFO(command << "\n" << r.output);
    CHECK(r.code == 0);
    CHECK(mentions(r.output, std::string("ranav ") + command));
  }
}

TEST_CASE("a ranav without its modules names the missing file and exits 3", "[app][runtime_module]") {
  const fs::path dir = test::scratch_dir("runtime_module_missing");
  fs::copy_file(RANAV_BINARY, dir / "ranav");
  const std::string lone = (dir / "ranav").string();
  const auto run = [&](const std::string& args) { return test::run_command(lone + " " + args); };
  // What needs no module still works.
  CHECK(run("validate scenarios/sample_empty.json").code == 0);
  const test::CliResult train = run("train --help");
  INFO(train.output);
  CHECK(train.code == 3);
  CHECK(mentions(train.output, (dir / "libranav_network.so").string()));
  CHECK(mentions(train.output, "missing"));
  const test::CliResult render = run("render results/paper/closed_loop --charts --out " + (dir / "charts").string());
  INFO(render.output);
  CHECK(render.code == 3);
  CHECK(mentions(render.output, "libranav_render_command.so"));
}
