#include "common/thread_cpu_clock.hpp"

#include <pthread.h>
#include <sys/rseq.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <ctime>

namespace ranav {
namespace {

double read_clock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The kernel clears a thread's rseq critical-section pointer when it returns
// to the thread after preempting it, delivering a signal or migrating it,
// if the thread is outside the section. This descriptor's section is empty,
// so the pointer to it stays set exactly until the thread is switched out.
// The kernel checks the signature before the abort address even so.
alignas(4) const std::uint32_t kSignature[2] = {RSEQ_SIG, 0};
const struct rseq_cs kMarker = {
    0, 0, reinterpret_cast<std::uintptr_t>(&kSignature[1]) + 64, 0, reinterpret_cast<std::uintptr_t>(&kSignature[1])};

struct rseq* rseq_area() {
  if (__rseq_size == 0) return nullptr;  // glibc did not register rseq (old kernel, or the tunable)
  return reinterpret_cast<struct rseq*>(static_cast<char*>(__builtin_thread_pointer()) + __rseq_offset);
}

std::uint64_t marker_word() { return reinterpret_cast<std::uintptr_t>(&kMarker); }

constexpr double kMaxAnchorAge_s = 0.010;
// More than time a hypervisor is likely to take in 10 ms; an estimate that
// ran further ahead of the kernel means the marker was not cleared.
constexpr double kMaxLead_s = 0.001;

/// The calling thread's last kernel reading and the wall time just after it.
struct Anchor {
  bool valid = false;
  bool kernel_only = false;  // the marker proved unreliable on this thread
  double cpu_s = 0.0;
  double wall_s = 0.0;
  double last_s = 0.0;  // the last reading returned, so that none decreases
};

thread_local Anchor t_anchor;

// A child made by fork() inherits the rseq area and the anchor of the
// thread that forked, but its thread's CPU time starts again.
void forget_anchor_in_child() { t_anchor = Anchor{}; }
[[maybe_unused]] const int kAtFork = pthread_atfork(nullptr, nullptr, forget_anchor_in_child);

bool not_switched_out(const struct rseq* area) {
  std::atomic_signal_fence(std::memory_order_seq_cst);
  return __atomic_load_n(&area->rseq_cs, __ATOMIC_RELAXED) == marker_word();
}

double ask_kernel(struct rseq* area, Anchor& a) {
  // The marker first: a switch after it, even before the two readings,
  // clears it, and the next call asks the kernel again.
  __atomic_store_n(&area->rseq_cs, marker_word(), __ATOMIC_RELAXED);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  const double cpu = kernel_thread_cpu_seconds();
  if (a.valid && a.last_s - cpu > kMaxLead_s) a.kernel_only = true;
  a.cpu_s = cpu;
  a.wall_s = read_clock(CLOCK_MONOTONIC_RAW);
  a.valid = true;
  a.last_s = std::max(a.last_s, cpu);
  return a.last_s;
}

}  // namespace

double kernel_thread_cpu_seconds() { return read_clock(CLOCK_THREAD_CPUTIME_ID); }

double thread_cpu_seconds() {
  struct rseq* area = rseq_area();
  Anchor& a = t_anchor;
  if (!area || a.kernel_only) {
    a.last_s = std::max(a.last_s, kernel_thread_cpu_seconds());
    return a.last_s;
  }
  if (a.valid && not_switched_out(area)) {
    const double wall = read_clock(CLOCK_MONOTONIC_RAW);
    if (wall - a.wall_s < kMaxAnchorAge_s) {
      a.last_s = std::max(a.last_s, a.cpu_s + (wall - a.wall_s));
      return a.last_s;
    }
  }
  return ask_kernel(area, a);
}

}  // namespace ranav
