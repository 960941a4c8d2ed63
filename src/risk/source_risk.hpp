// The risk model of one source, chosen by its type: Type I and III use the
// static Gaussian (eq. 1-3), Type II the dynamic model (eq. 4-6).
#pragma once
#include "common/geometry.hpp"
#include "risk/dynamic_risk.hpp"
#include "risk/risk_params.hpp"
#include "risk/risk_source.hpp"
#include "risk/static_risk.hpp"

namespace ranav {

/// An axis-aligned world box; `empty` when the source is below epsilon everywhere.
struct SupportBox {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
  bool empty = true;
};

/// One source's risk term of eq. 7 and its gradient term of eq. 8.
class SourceRisk {
 public:
  SourceRisk() = default;
  /// Builds the model of `s` with the weights and shape factors of `params`.
  SourceRisk(const RiskSource& s, const RiskParams& params);

  /// This source's risk at p.
  double value(const Vec2& p) const;
  /// This source's risk at p and its gradient in `grad`.
  double value_and_gradient(const Vec2& p, Vec2* grad) const;
  /// The box outside which this source's risk is < eps.
  SupportBox support(double eps) const;
  bool dynamic() const { return dynamic_; }

 private:
  bool dynamic_ = false;
  StaticRisk static_;
  DynamicRisk dynamic_model_;
};

}  // namespace ranav
