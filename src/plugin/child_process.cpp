#include "plugin/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <thread>

#include "common/signal_name.hpp"

extern char** environ;

namespace ranav {

namespace {

/// How long a child whose stdin was closed may take to exit before it is killed.
constexpr auto kExitGrace = std::chrono::milliseconds(200);

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

/// Writing to a child that died must fail with EPIPE, not kill ranav.
void ignore_sigpipe() {
  static std::once_flag once;
  std::call_once(once, [] { ::signal(SIGPIPE, SIG_IGN); });
}

int remaining_ms(ChildProcess::Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - ChildProcess::Clock::now());
  return static_cast<int>(std::max<long long>(0, std::min<long long>(left.count() + 1, 1 << 30)));
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

std::string cut_for_message(const std::string& text, size_t max) {
  return text.size() <= max ? text : text.substr(0, max) + "...";
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw ChildFault("no command given");
  ignore_sigpipe();
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0) throw ChildFault(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]), ::close(in[1]);
    throw ChildFault(std::string("pipe: ") + std::strerror(errno));
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(in[0]), ::close(in[1]), ::close(out[0]), ::close(out[1]);
    throw ChildFault(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = ::posix_spawnp(&pid_, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]), ::close(out[1]), ::close(err[1]);
  in_ = in[1], out_ = out[0], err_ = err[0];
  if (rc != 0) {
    pid_ = -1;
    close_fd(in_), close_fd(out_), close_fd(err_);
    throw ChildFault("cannot start '" + argv[0] + "': " + std::strerror(rc));
  }
  set_nonblocking(in_), set_nonblocking(out_), set_nonblocking(err_);
  if (::clock_getcpuclockid(pid_, &cpu_clock_) != 0) {
    kill();
    throw ChildFault("cannot read the CPU clock of '" + argv[0] + "'");
  }
}

ChildProcess::~ChildProcess() {
  close_fd(in_);
  const auto until = Clock::now() + kExitGrace;
  while (!reaped_ && pid_ > 0) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      break;
    }
    if (Clock::now() >= until) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  kill();
  close_fd(out_), close_fd(err_);
}

void ChildProcess::kill() {
  if (pid_ <= 0 || reaped_) return;
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
}

double ChildProcess::cpu_seconds() const {
  timespec ts{};
  if (reaped_ || ::clock_gettime(cpu_clock_, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void ChildProcess::drain_stderr() {
  char buf[4096];
  while (err_ >= 0) {
    const ssize_t n = ::read(err_, buf, sizeof buf);
    if (n == 0) close_fd(err_);  // closed: poll() must not report it again
    if (n <= 0) return;
    stderr_.append(buf, static_cast<size_t>(n));
    if (stderr_.size() > kStderrTailBytes) stderr_.erase(0, stderr_.size() - kStderrTailBytes);
  }
}

bool ChildProcess::wait_for(int fd, short events, Clock::time_point deadline) {
  pollfd fds[2] = {{fd, events, 0}, {err_, POLLIN, 0}};
  for (;;) {
    const int n = ::poll(fds, 2, remaining_ms(deadline));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    if (fds[1].revents) {
      drain_stderr();
      fds[1].fd = err_;
    }
    if (fds[0].revents) return true;
    if (Clock::now() >= deadline) return false;
  }
}

std::string ChildProcess::reap_description() {
  drain_stderr();
  int status = 0;
  pid_t got = 0;
  // Its stdout closed: it is exiting; give it the grace period to do so.
  const auto until = Clock::now() + kExitGrace;
  while ((got = ::waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  if (got != pid_) return "closed its stdout";
  reaped_ = true;
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    return "was killed by signal " + signal_name(WTERMSIG(status));
  }
  return "ended";
}

void ChildProcess::fail(const std::string& why, bool timeout) {
  std::string msg = why;
  const size_t last = stderr_.find_last_not_of("\n");
  if (last != std::string::npos) {
    const size_t start = stderr_.rfind('\n', last);
    msg += "; its stderr ended: '" + cut_for_message(stderr_.substr(start == std::string::npos ? 0 : start + 1,
                                                                     last - (start == std::string::npos ? 0 : start + 1) + 1)) +
           "'";
  }
  kill();
  ChildFault fault(msg);
  fault.timeout = timeout;
  throw fault;
}

std::string ChildProcess::exchange(const std::string& line, Clock::time_point deadline) {
  if (reaped_) throw ChildFault("the child is no longer running");
  const std::string out = line + "\n";
  size_t written = 0;
  while (written < out.size()) {
    const ssize_t n = ::write(in_, out.data() + written, out.size() - written);
    if (n > 0) {
      written += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EPIPE) fail("the child " + reap_description() + " before reading its request");
    if (n < 0 && errno != EAGAIN) fail(std::string("writing to the child: ") + std::strerror(errno));
    if (!wait_for(in_, POLLOUT, deadline)) fail("it did not read its request in time", true);
  }
  for (;;) {
    const size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string reply = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return reply;
    }
    if (buffer_.size() > kMaxReplyBytes)
      fail("its reply is longer than " + std::to_string(kMaxReplyBytes >> 20) + " MiB: '" +
           cut_for_message(buffer_) + "'");
    char buf[65536];
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n > 0) {
      buffer_.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) {
      const std::string partial = buffer_.empty() ? "" : " after writing '" + cut_for_message(buffer_) + "'";
      fail("the child " + reap_description() + partial);
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN) fail(std::string("reading from the child: ") + std::strerror(errno));
    if (!wait_for(out_, POLLIN, deadline)) fail("it did not reply in time", true);
  }
}

}  // namespace ranav
