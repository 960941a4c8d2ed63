#include "common/thread_cpu_clock.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

using namespace ranav;

namespace {

// Work the optimiser cannot drop, about `n` microseconds' worth.
double burn(int n) {
  volatile double x = 1.0;
  for (int i = 0; i < 300 * n; ++i) x = x * 1.0000001 + 1e-9;
  return x;
}

}  // namespace

TEST_CASE("thread_cpu_seconds leaves out the time the thread sleeps", "[common]") {
  // Shorter than the 10 ms after which the kernel is asked anyway, so only
  // seeing the switch keeps the sleep out. Compared with the kernel's clock
  // around the same interval, not with zero: a kernel without
  // CONFIG_IRQ_TIME_ACCOUNTING (this machine's) charges the interrupt work it
  // does while the thread is current to the thread (1.1 ms once, under the
  // sanitizers on a busy host), where a sleep counted as CPU time adds 4 ms.
  burn(2000);
  for (int i = 0; i < 20; ++i) {
    const double k0 = kernel_thread_cpu_seconds();
    const double t0 = thread_cpu_seconds();
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
    const double slept = thread_cpu_seconds() - t0;
    const double kernel_slept = kernel_thread_cpu_seconds() - k0;
    INFO("ours " << slept << " s, the kernel's " << kernel_slept << " s");
    REQUIRE(slept >= 0.0);
    REQUIRE(slept < kernel_slept + 0.001);
  }
}

TEST_CASE("thread_cpu_seconds agrees with the kernel's clock while threads compete for the CPUs", "[common]") {
  const int threads = 2 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<int> bad(threads, 0);
  std::vector<double> total_diff(threads, 0.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      double ours0 = thread_cpu_seconds();
      double kernel0 = kernel_thread_cpu_seconds();
      const double start_ours = ours0, start_kernel = kernel0;
      for (int chunk = 0; chunk < 2000; ++chunk) {
        burn(50);
        const double ours1 = thread_cpu_seconds();
        const double kernel1 = kernel_thread_cpu_seconds();
        const double d_ours = ours1 - ours0, d_kernel = kernel1 - kernel0;
        // A switch counted as CPU time would be off by a time slice (ms); a
        // loaded host's interrupts and steal move single chunks by tens of us.
        if (d_ours < 0.0 || std::abs(d_ours - d_kernel) > 300e-6 + 0.02 * d_kernel) ++bad[t];
        ours0 = ours1;
        kernel0 = kernel1;
      }
      total_diff[t] = (ours0 - start_ours) - (kernel0 - start_kernel);
    });
  }
  for (auto& th : pool) th.join();
  for (int t = 0; t < threads; ++t) {
    INFO("thread " << t << ": " << bad[t] << " of 2000 chunks off, total " << total_diff[t] * 1e3 << " ms off");
    CHECK(bad[t] <= 20);
    CHECK(std::abs(total_diff[t]) < 0.002);
  }
}

TEST_CASE("thread_cpu_seconds in a forked child counts the child's thread only", "[common]") {
  thread_cpu_seconds();
  burn(30000);  // the parent's thread has used well over the 1 ms allowed below
  REQUIRE(thread_cpu_seconds() > 0.01);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const double ours = thread_cpu_seconds();
    const double kernel = kernel_thread_cpu_seconds();
    _exit(std::abs(ours - kernel) < 0.001 ? 0 : 1);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}
