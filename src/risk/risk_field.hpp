// The unified risk field of Section V-A, eq. 7-8: the plain sum of every
// source's risk and gradient. No normalisation or clamping of the sum: a static
// source contributes at most its weight k (peak form), a dynamic source at most
// k / r_min^2 exp(k1 |v|) thanks to its own clamp, so the sum is finite and
// smooth away from the dynamic sources' clamp circles. Evaluated exactly (no
// epsilon cutoff); RiskGridMap is its truncated raster.
#pragma once
#include <vector>

#include "common/geometry.hpp"
#include "risk/risk_params.hpp"
#include "risk/risk_source.hpp"
#include "risk/source_risk.hpp"

namespace ranav {

/// The sum of the risk of a list of sources, in list order.
class RiskField {
 public:
  explicit RiskField(RiskParams params = RiskParams());

  /// Appends a source; returns its index.
  size_t add(const RiskSource& s);
  /// Replaces the sources.
  void set_sources(const std::vector<RiskSource>& sources);
  const std::vector<RiskSource>& sources() const { return sources_; }
  const RiskParams& params() const { return params_; }

  /// R(p), eq. 7.
  double value(const Vec2& p) const;
  /// grad R(p), eq. 8.
  Vec2 gradient(const Vec2& p) const;
  /// R(p) and grad R(p) in one pass.
  double value_and_gradient(const Vec2& p, Vec2* grad) const;

 private:
  RiskParams params_;
  std::vector<RiskSource> sources_;
  std::vector<SourceRisk> models_;
};

}  // namespace ranav
