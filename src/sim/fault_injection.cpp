#include "sim/fault_injection.hpp"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include <unistd.h>

namespace ranav {

void FaultInjection::describe(ParamTable& t) {
  t.add("fault_mode", mode, "TEST FACILITY: how the chosen trial misbehaves",
        {"none", "throw", "nan", "overflow", "segfault", "abort", "alloc", "spin", "block"});
  t.add("fault_trial", trial, "TEST FACILITY: the trial index that faults (-1 = none)", -1, 1e9);
}

FaultInjection take_fault_injection(nlohmann::json& params, const std::string& where) {
  FaultInjection fault;
  if (!params.is_object()) return fault;
  nlohmann::json keys = nlohmann::json::object();
  for (auto it = params.begin(); it != params.end(); ++it)
    if (it.key().rfind("fault_", 0) == 0) keys[it.key()] = it.value();
  if (keys.empty()) return fault;
  for (auto it = keys.begin(); it != keys.end(); ++it) params.erase(it.key());
  load_params(fault, keys, "", where);
  return fault;
}

namespace {

/// A reference that stays at one point: NaN, for a non-finite trajectory the
/// trial loop must stop at, or so far away (a valid number) that only the
/// controller's command kp (p_ref - p) overflows.
class PointReference : public Trajectory {
 public:
  PointReference(double t0, double coordinate) : t0_(t0), coordinate_(coordinate) {}
  double start_time() const override { return t0_; }
  double end_time() const override { return t0_ + 1.0; }
  TrajectoryPoint sample(double) const override {
    TrajectoryPoint pt;
    pt.p = Vec2(coordinate_, coordinate_);
    return pt;
  }

 private:
  double t0_, coordinate_;
};

/// Delegates to the real planner; faults at the first planning call.
class FaultyPlanner : public Planner {
 public:
  FaultyPlanner(std::unique_ptr<Planner> inner, std::string mode) : inner_(std::move(inner)), mode_(std::move(mode)) {}
  void set_random_stream(const RandomStream& stream) override { inner_->set_random_stream(stream); }
  void reset(const RobotState& start, const Vec2& goal, const RobotLimits& limits) override {
    inner_->reset(start, goal, limits);
  }
  double rate_hz() const override { return inner_->rate_hz(); }
  const Perception* perception() const override { return inner_->perception(); }
  void integrate(const Scan& scan) override { inner_->integrate(scan); }
  double cloud_period_s() const override { return inner_->cloud_period_s(); }
  CompletionSensor cloud_sensor() const override { return inner_->cloud_sensor(); }

  PlanResult plan(const PlannerInput& in) override {
    if (mode_ == "throw") throw std::runtime_error("fault injection: the planner throws");
    if (mode_ == "nan" || mode_ == "overflow") {
      PlanResult r;
      r.status = PlanResult::Status::Ok;
      r.trajectory = std::make_shared<PointReference>(
          in.t, mode_ == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::max());
      return r;
    }
    if (mode_ == "segfault") std::raise(SIGSEGV);
    if (mode_ == "abort") std::abort();
    if (mode_ == "alloc") {
      // Touched, so that the pages are really taken; kept, so that nothing is freed.
      constexpr size_t kBlock = size_t{16} << 20;
      for (;;) {
        hoard_.emplace_back(new char[kBlock]);
        std::memset(hoard_.back().get(), 1, kBlock);
      }
    }
    if (mode_ == "block") {
      // Waits for ever without using CPU (a deadlock, a read that never returns).
      for (;;) ::pause();
    }
    if (mode_ == "spin") {
      volatile unsigned long counter = 0;
      for (;;) counter = counter + 1;
    }
    return inner_->plan(in);
  }

 private:
  std::unique_ptr<Planner> inner_;
  std::string mode_;
  std::vector<std::unique_ptr<char[]>> hoard_;
};

}  // namespace

std::unique_ptr<Planner> inject_fault(std::unique_ptr<Planner> planner, const FaultInjection& fault,
                                      int trial_index) {
  if (fault.mode == "none" || fault.trial < 0 || fault.trial != trial_index) return planner;
  return std::make_unique<FaultyPlanner>(std::move(planner), fault.mode);
}

}  // namespace ranav
