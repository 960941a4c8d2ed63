#include "app/forked_stage.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "app/cli.hpp"
#include "common/error.hpp"
#include "common/signal_name.hpp"

namespace ranav {

namespace {

/// The "Threads:" line of /proc/self/status; 0 when it cannot be read.
int thread_count() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Threads:") {
      int n = 0;
      status >> n;
      return n;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

[[noreturn]] void child_main(const std::function<void()>& stage) {
  int code = 0;
  try {
    stage();
  } catch (...) {
    code = report_current_exception();
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  // No static destructors: they belong to the parent's objects and, after
  // the stage, to libraries (libtorch) whose teardown is only a cost here.
  _exit(code);
}

ProcessUse use_of(const rusage& u) {
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {seconds(u.ru_utime) + seconds(u.ru_stime), static_cast<double>(u.ru_maxrss) / 1024.0};  // KiB on Linux
}

}  // namespace

ForkedStage run_forked_stage(const std::function<void()>& stage) {
  // Without /proc (count 0) the caller's word is taken for it.
  if (const int n = thread_count(); n > 1)
    throw std::logic_error("run_forked_stage: this process has " + std::to_string(n) +
                           " threads; fork() would copy only one of them");
  // What is buffered would be written twice, by the parent and by the child.
  std::cout.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw SystemError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) child_main(stage);

  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw SystemError(std::string("wait4: ") + std::strerror(errno));
  }
  ForkedStage out;
  const ProcessUse child = use_of(usage);
  out.peak_rss_mb = child.peak_rss_mb;
  out.cpu_s = child.cpu_s;
  if (WIFEXITED(status)) {
    out.exit_code = WEXITSTATUS(status);
  } else {
    out.killed_by = signal_description(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    out.exit_code = 3;
  }
  return out;
}

ProcessUse this_process_use() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return use_of(u);
}

double resident_mb_now() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace ranav
