// run_forked_stage: a stage runs in a child process whose memory is its own,
// whose files are there when it returns, and whose failures come back as the
// command line's exit codes with the command line's messages.
#include "app/forked_stage.hpp"

#include <catch2/catch.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "common/error.hpp"

namespace fs = std::filesystem;
using namespace ranav;

namespace {

/// What a stage keeps: filled in the child, it stays empty here.
std::vector<char> held_by_stage;

/// Runs `stage` forked with this process's stderr sent to a file; returns
/// what the child wrote there.
ForkedStage run_capturing_stderr(const std::function<void()>& stage, std::string& err) {
  const fs::path log = fs::temp_directory_path() / ("ranav_forked_stage_" + std::to_string(::getpid()) + ".txt");
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  REQUIRE(fd >= 0);
  const int saved = ::dup(2);
  ::dup2(fd, 2);
  ::close(fd);
  const ForkedStage out = run_forked_stage(stage);
  ::dup2(saved, 2);
  ::close(saved);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  err = ss.str();
  fs::remove(log);
  return out;
}

}  // namespace

TEST_CASE("a forked stage's files are there when it returns and its memory stays in the child") {
  const fs::path file = fs::temp_directory_path() / ("ranav_forked_stage_out_" + std::to_string(::getpid()));
  constexpr size_t kBytes = size_t{96} << 20;
  const double before = resident_mb_now();
  const ForkedStage child = run_forked_stage([&] {
    held_by_stage.assign(kBytes, 1);  // every page touched
    std::ofstream(file) << "written " << static_cast<int>(held_by_stage[kBytes / 2]) << "\n";
  });
  CHECK(held_by_stage.empty());
  CHECK(child.exit_code == 0);
  CHECK(child.killed_by.empty());
  CHECK(child.peak_rss_mb >= 96.0);
  CHECK(child.cpu_s > 0.0);
  CHECK(resident_mb_now() < before + 48.0);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  CHECK(line == "written 1");
  fs::remove(file);
}

TEST_CASE("a forked stage that throws exits with the command line's code and message") {
  std::string err;
  CHECK(run_capturing_stderr([] { throw InputError("scene.json: /robot/radius: must be positive"); }, err)
            .exit_code == 2);
  CHECK(err == "ranav: scene.json: /robot/radius: must be positive\n");
  CHECK(run_capturing_stderr([] { throw SystemError("out/trials.jsonl: No space left on device"); }, err)
            .exit_code == 3);
  CHECK(err == "ranav: out/trials.jsonl: No space left on device\n");
  CHECK(run_capturing_stderr([] { throw std::runtime_error("unexpected"); }, err).exit_code == 3);
  CHECK(err == "ranav: internal error: unexpected\n");
}

TEST_CASE("a forked stage ended by a signal is reported with the signal") {
  const ForkedStage child = run_forked_stage([] { std::raise(SIGKILL); });
  CHECK(child.exit_code == 3);
  CHECK(child.killed_by == "SIGKILL (Killed)");
}

TEST_CASE("a stage is not forked while this process has another thread") {
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  std::thread other([&] {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return release; });
  });
  bool ran = false;
  CHECK_THROWS_AS(run_forked_stage([&] { ran = true; }), std::logic_error);
  {
    std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_one();
  other.join();
  CHECK_FALSE(ran);
}
