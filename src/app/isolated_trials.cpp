#include "app/isolated_trials.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "common/signal_name.hpp"
#include "sim/trial.hpp"

namespace ranav {

namespace {

/// Exit statuses of a child that ended without a record on purpose. Any other
/// status or a signal is reported as it is.
constexpr int kExitMemoryCap = 87;    // operator new failed, or the trial ran out of memory
constexpr int kExitWriteFailed = 88;  // the record could not be written to the pipe
constexpr int kExitException = 89;    // something other than a trial fault escaped

/// Bytes read from a child's pipe at a time.
constexpr size_t kReadChunk = 1 << 16;

[[noreturn]] void exit_memory_cap() { _exit(kExitMemoryCap); }

/// Lowers a limit of this (child) process; a failure keeps the inherited limit.
void lower_limit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit r{soft, hard};
  ::setrlimit(resource, &r);
}

bool write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

/// The child: caps, the trial, its record on `fd`; never returns.
[[noreturn]] void child_main(int fd, size_t index, const IsolationLimits& limits,
                             const std::function<TrialRecord(size_t)>& trial) {
  lower_limit(RLIMIT_CORE, 0, 0);  // a crash is recorded, not dumped
  if (limits.memory_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(limits.memory_mb) << 20;
    lower_limit(RLIMIT_AS, bytes, bytes);
  }
  if (limits.cpu_s > 0)
    lower_limit(RLIMIT_CPU, static_cast<rlim_t>(limits.cpu_s), static_cast<rlim_t>(limits.cpu_s) + 1);
  // Out of memory at the cap: leave at once rather than unwind with no memory left.
  std::set_new_handler(exit_memory_cap);
  int status = kExitException;
  try {
    const TrialRecord rec = trial(index);
    if (rec.outcome == Outcome::Error && rec.message == kOutOfMemoryMessage) _exit(kExitMemoryCap);
    status = write_all(fd, to_json(rec).dump() + "\n") ? 0 : kExitWriteFailed;
  } catch (const std::bad_alloc&) {
    status = kExitMemoryCap;
  } catch (...) {
    status = kExitException;
  }
  _exit(status);
}

/// Why a child ended without a record, from its wait status.
std::string crash_reason(int status, const IsolationLimits& limits) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGXCPU)
      return "CPU cap of " + std::to_string(limits.cpu_s) + " s (--child-cpu-s) reached (SIGXCPU)";
    return "signal " + signal_description(sig);
  }
  if (WIFEXITED(status)) {
    switch (WEXITSTATUS(status)) {
      case kExitMemoryCap:
        return "memory cap of " + std::to_string(limits.memory_mb) + " MB (--child-mem-mb) reached";
      case kExitWriteFailed: return "the child could not write its record";
      case kExitException: return "the child ended with an exception outside the trial";
      case 0: return "the child ended without a complete record";
      default: return "the child exited with status " + std::to_string(WEXITSTATUS(status)) + " without a record";
    }
  }
  return "the child ended with wait status " + std::to_string(status);
}

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  int fd = -1;
  size_t index = 0;
  std::string out;
  Clock::time_point deadline = Clock::time_point::max();
  bool wall_killed = false;  // killed by the parent at its wall-clock cap
};

/// Kills and reaps the children still running when the parent leaves early
/// (an exception from done()), so that none outlives the batch.
struct Brood {
  std::vector<Child> running;
  ~Brood() {
    for (Child& c : running) {
      ::kill(c.pid, SIGKILL);
      ::close(c.fd);
      int status = 0;
      while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
};

Child spawn(size_t index, const IsolationLimits& limits, const std::function<TrialRecord(size_t)>& trial) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("--isolate: pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("--isolate: fork: ") + std::strerror(err));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], index, limits, trial);
  }
  ::close(fds[1]);
  Child c;
  c.pid = pid;
  c.fd = fds[0];
  c.index = index;
  if (limits.wall_s > 0) c.deadline = Clock::now() + std::chrono::seconds(limits.wall_s);
  return c;
}

/// Reaps a child whose pipe reached its end and turns what it sent into a record.
TrialRecord collect(Child& c, const IsolationLimits& limits,
                    const std::function<TrialRecord(size_t, const std::string&)>& crashed) {
  ::close(c.fd);
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("--isolate: waitpid: ") + std::strerror(errno));
  }
  if (c.wall_killed)
    return crashed(c.index, "wall-clock cap of " + std::to_string(limits.wall_s) + " s (--child-wall-s) reached");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !c.out.empty() && c.out.back() == '\n') {
    const nlohmann::json j = nlohmann::json::parse(c.out, nullptr, false);
    if (!j.is_discarded()) {
      try {
        return trial_record_from_json(j);
      } catch (const std::exception&) {
        return crashed(c.index, "the child wrote a damaged record");
      }
    }
    return crashed(c.index, "the child wrote a damaged record");
  }
  return crashed(c.index, crash_reason(status, limits));
}

}  // namespace

void run_isolated(size_t count, int parallel, const IsolationLimits& limits,
                  const std::function<TrialRecord(size_t)>& trial,
                  const std::function<TrialRecord(size_t, const std::string&)>& crashed,
                  const std::function<void(size_t, TrialRecord)>& done) {
  const size_t width = static_cast<size_t>(std::max(1, parallel));
  Brood brood;
  auto& running = brood.running;
  size_t next = 0;
  std::vector<char> buffer(kReadChunk);
  while (next < count || !running.empty()) {
    while (running.size() < width && next < count) running.push_back(spawn(next++, limits, trial));
    std::vector<pollfd> fds(running.size());
    for (size_t k = 0; k < running.size(); ++k) fds[k] = {running[k].fd, POLLIN, 0};
    // Wake up for the nearest wall-clock cap; a killed child's pipe then ends.
    int timeout_ms = -1;
    const Clock::time_point now = Clock::now();
    for (const Child& c : running) {
      if (c.wall_killed || c.deadline == Clock::time_point::max()) continue;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(c.deadline - now).count();
      const int ms = static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
      timeout_ms = timeout_ms < 0 ? ms : std::min(timeout_ms, ms);
    }
    const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
    const Clock::time_point woke = Clock::now();
    for (Child& c : running)
      if (!c.wall_killed && woke >= c.deadline) {
        ::kill(c.pid, SIGKILL);
        c.wall_killed = true;
      }
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("--isolate: poll: ") + std::strerror(errno));
    }
    for (size_t k = running.size(); k-- > 0;) {
      if (fds[k].revents == 0) continue;
      const ssize_t n = ::read(running[k].fd, buffer.data(), buffer.size());
      if (n > 0) {
        running[k].out.append(buffer.data(), static_cast<size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      // End of the pipe (or a broken one): the child has finished writing.
      Child c = std::move(running[k]);
      running.erase(running.begin() + static_cast<long>(k));
      TrialRecord rec = collect(c, limits, crashed);
      done(c.index, std::move(rec));
    }
  }
}

}  // namespace ranav
