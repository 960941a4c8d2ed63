// Crash isolation (`--isolate`): every trial runs in a child process under a
// memory cap (RLIMIT_AS) and a CPU cap (RLIMIT_CPU) and sends its record back
// as one JSON line on a pipe. A child that dies instead (a segfault, an abort,
// the memory or the CPU cap) is reported with the reason, and the batch goes on.
//
// Children are fork()ed, not exec()ed: a child inherits the loaded and
// validated scenario variants by copy-on-write, so it runs exactly the code
// and the in-memory inputs of an in-process trial (no files re-read, no
// command line rebuilt, nothing that could drift) and starts in a fork, not a
// process start plus scenario loading. fork() copies only the calling thread,
// which is unsafe while other threads hold locks; so the parent never has
// worker threads here: --jobs J means J children at a time, watched by one
// thread with poll().
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "metrics/trial_record.hpp"

namespace ranav {

struct IsolationLimits {
  int memory_mb = 4096;  // RLIMIT_AS of each child, MB of address space; 0 = no cap
  int cpu_s = 3600;      // RLIMIT_CPU of each child, s (SIGXCPU, then SIGKILL 1 s later); 0 = no cap
  // Wall-clock cap of each child, s (SIGKILL from the parent); 0 = no cap.
  // For a child that blocks without using CPU, which cpu_s never stops. The
  // parent's clock only decides when to give up on a child, never a trial's
  // outcome otherwise.
  int wall_s = 7200;
};

/// Runs trial(i) for every i in [0, count) in child processes, at most
/// `parallel` at a time, and calls done(i, record) in this process as each
/// ends (in the order they end). For a child that ends without a record,
/// done() gets crashed(i, reason), reason e.g. "signal SIGSEGV (Segmentation
/// fault)" or "memory cap of 256 MB (--child-mem-mb) reached". A record whose
/// trial ran out of memory (error kOutOfMemoryMessage) counts as the memory cap.
void run_isolated(size_t count, int parallel, const IsolationLimits& limits,
                  const std::function<TrialRecord(size_t)>& trial,
                  const std::function<TrialRecord(size_t, const std::string&)>& crashed,
                  const std::function<void(size_t, TrialRecord)>& done);

}  // namespace ranav
