// Optional label noise: each hit's semantic label is replaced, with a
// per-class probability, by another class, so that robustness to
// misclassification can be measured. Hits are confused independently (a
// pessimistic model for the majority vote, which then absorbs isolated
// flips). Used by perception_mode=noisy (scan_tracker.hpp).
#pragma once
#include <string>

#include "common/params.hpp"
#include "common/rng.hpp"
#include "sensing/scan.hpp"

namespace ranav {

struct LabelNoiseParams {
  double p_building = 0.1;  // probability that a building hit is mislabelled
  double p_wall = 0.1;
  double p_tree = 0.1;
  double p_vehicle = 0.1;
  double p_person = 0.1;
  double p_unknown = 0.0;
  std::string confuse_to = "uniform";  // uniform: any other class; unknown: always `unknown`
  void describe(ParamTable& t);
  /// The confusion probability of class c.
  double probability(SemanticClass c) const;
};

/// Relabels the hits of `scan` in place, drawing from `rng` (one draw per hit,
/// one more per confused hit).
void apply_label_noise(Scan& scan, const LabelNoiseParams& p, RandomStream& rng);

}  // namespace ranav
