// A fixed delay on the step grid: what enters at step k comes out at step
// k + delay. The trial loop delays scans (sensor latency) and trajectories
// (planning latency) with it; a delay of zero steps hands a value out in the
// step it entered, as if there were none.
#pragma once
#include <cmath>
#include <deque>
#include <optional>
#include <utility>

namespace ranav {

/// The number of whole steps of `dt` in `seconds` (rounded up, with a
/// tolerance of 1e-6 steps for the rounding of seconds / dt).
inline long delay_steps(double seconds, double dt) {
  return seconds > 0.0 ? static_cast<long>(std::ceil(seconds / dt - 1e-6)) : 0;
}

template <class T>
class DelayLine {
 public:
  explicit DelayLine(long delay_steps) : delay_(delay_steps) {}

  void push(long step, T value) { queue_.emplace_back(step + delay_, std::move(value)); }

  /// The newest value due at `step`, if any; older due values are dropped
  /// (with a fixed delay that happens only when two entered in one step).
  std::optional<T> take_due(long step) {
    std::optional<T> out;
    while (!queue_.empty() && queue_.front().first <= step) {
      out = std::move(queue_.front().second);
      queue_.pop_front();
    }
    return out;
  }

  bool empty() const { return queue_.empty(); }
  long delay() const { return delay_; }

 private:
  long delay_;
  std::deque<std::pair<long, T>> queue_;
};

}  // namespace ranav
