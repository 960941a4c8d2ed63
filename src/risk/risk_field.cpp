#include "risk/risk_field.hpp"

namespace ranav {

RiskField::RiskField(RiskParams params) : params_(std::move(params)) { params_.validate(); }

size_t RiskField::add(const RiskSource& s) {
  sources_.push_back(s);
  models_.emplace_back(s, params_);
  return sources_.size() - 1;
}

void RiskField::set_sources(const std::vector<RiskSource>& sources) {
  sources_.clear();
  models_.clear();
  for (const auto& s : sources) add(s);
}

double RiskField::value(const Vec2& p) const {
  // Eq. 7.
  double r = 0.0;
  for (const auto& m : models_) r += m.value(p);
  return r;
}

Vec2 RiskField::gradient(const Vec2& p) const {
  Vec2 g;
  value_and_gradient(p, &g);
  return g;
}

double RiskField::value_and_gradient(const Vec2& p, Vec2* grad) const {
  double r = 0.0;
  Vec2 g = Vec2::Zero();
  for (const auto& m : models_) {
    Vec2 gi;
    r += m.value_and_gradient(p, &gi);  // eq. 7
    g += gi;                            // eq. 8
  }
  *grad = g;
  return r;
}

}  // namespace ranav
