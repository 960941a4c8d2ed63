// CPU time of the calling thread, for planning-time measurements that
// parallel trials do not inflate. Measurement only: never an input to a decision.
#pragma once

namespace ranav {

/// Seconds of CPU time used by the calling thread: CLOCK_THREAD_CPUTIME_ID,
/// read without a system call while the thread has not been switched out.
///
/// A closed-loop trial reads this clock around every planning call, about
/// 1.7 million times in `ranav reproduce`, and the kernel's clock is a system
/// call (about 1.2 us on a virtual machine, 7 % of that command's CPU). So the
/// kernel is asked only after the thread was switched out (preempted, asleep,
/// migrated, or a signal ran), which restartable sequences (rseq) report
/// without a system call, and at least every 10 ms; in between, a thread that
/// stayed on its CPU used exactly the wall time that passed. The one thing
/// counted that the kernel leaves out: time a hypervisor takes from the
/// virtual CPU without the guest switching threads ("steal"), for at most the
/// 10 ms until the next reading (where it took more than 1 ms, or the marker
/// was not cleared as the kernel's interface says, the thread asks the
/// kernel every time from then on). Without rseq (a kernel or glibc without
/// it) every call is a system call. Readings never decrease within a thread.
double thread_cpu_seconds();

/// The kernel's clock itself (always a system call): for checks of the above.
double kernel_thread_cpu_seconds();

}  // namespace ranav
