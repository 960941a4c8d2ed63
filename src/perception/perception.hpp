// The perception interface: scans in, perceived objects out. ScanTracker
// (clustering + Kalman tracking) implements it; a learned perception (the
// paper's LMSCNet) can replace it behind the same interface.
#pragma once
#include <vector>

#include "perception/perceived_object.hpp"
#include "sensing/scan.hpp"

namespace ranav {

class Perception {
 public:
  virtual ~Perception() = default;
  /// Takes in one scan; scans come in increasing time.
  virtual void update(const Scan& scan) = 0;
  /// The objects as of the latest scan, sorted by id.
  virtual const std::vector<PerceivedObject>& objects() const = 0;
  /// Occlusion risk sources of the latest scan (empty when switched off).
  virtual const std::vector<OcclusionCorner>& occlusion_corners() const = 0;
};

}  // namespace ranav
