// A part of a command run in a child process made by fork(), for what should
// not stay in the command's own process once that part is done. `reproduce`
// runs its learned-perception trials this way: libtorch, with the 280
// libraries Debian's build of it links, its operator tables and oneDNN's
// buffers, holds about 190 MB resident from the first network call to the end
// of the process, and no other stage needs it.
//
// As with --isolate's children (isolated_trials.hpp) the child inherits what
// this process has loaded by copy-on-write and runs the in-process code: no
// command line is rebuilt, nothing is re-read. fork() copies only the calling
// thread, so it is refused while this process has other threads.
#pragma once
#include <functional>
#include <string>

namespace ranav {

/// How a forked stage ended and what it used.
struct ForkedStage {
  int exit_code = 0;      // 0: the stage returned; 2 or 3: it threw (its message printed); 3: killed
  std::string killed_by;  // "SIGSEGV (Segmentation fault)" when a signal ended it, else empty
  double peak_rss_mb = 0.0;  // the child's peak resident memory
  double cpu_s = 0.0;        // the child's CPU time, user + system, all its threads
};

/// Runs `stage` in a child process and waits for it. An exception from
/// `stage` is printed by the child as the command line prints one
/// (report_current_exception) and becomes the exit code. Throws
/// std::logic_error when this process has more than one thread and
/// SystemError when fork() fails.
ForkedStage run_forked_stage(const std::function<void()>& stage);

/// This process's resident memory now, MB (/proc/self/statm).
double resident_mb_now();

/// What a process has used: CPU time (user + system, all its threads) and
/// its peak resident memory.
struct ProcessUse {
  double cpu_s = 0.0;
  double peak_rss_mb = 0.0;
};

/// This process's use so far (getrusage, RUSAGE_SELF).
ProcessUse this_process_use();

}  // namespace ranav
