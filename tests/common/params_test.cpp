// Suggestions for unknown names: what a user who mistyped or half-remembered
// a key is offered.
#include <catch2/catch.hpp>

#include "common/params.hpp"

using namespace ranav;

TEST_CASE("a half-remembered key is offered every key that has its words", "[params]") {
  // A few of ranav's planner keys, in their declaration order.
  const std::vector<std::string> keys = {"replan_period_s", "lambda_risk", "C", "rastar_lambda", "rastar_mu",
                                         "sigma_factor"};
  CHECK(nearest_names("lambda", keys) == std::vector<std::string>{"lambda_risk", "rastar_lambda"});
  CHECK(did_you_mean_hint("lambda", keys) == " (did you mean 'lambda_risk' or 'rastar_lambda'?)");
  CHECK(did_you_mean_hint("RISK_LAMBDA", keys) == " (did you mean 'lambda_risk'?)");  // any order, any case
  CHECK(did_you_mean_hint("mu", keys) == " (did you mean 'rastar_mu'?)");
}

TEST_CASE("a typo is offered the closest keys, before keys that share its words", "[params]") {
  const std::vector<std::string> keys = {"range", "fov_deg", "resolution_deg", "rate_hz", "range_noise"};
  // One edit away from "range"; "range_noise" has its only word.
  CHECK(did_you_mean_hint("rang", keys) == " (did you mean 'range'?)");
  CHECK(did_you_mean_hint("rate", keys) == " (did you mean 'range' or 'rate_hz'?)");
  CHECK(did_you_mean_hint("fov", keys) == " (did you mean 'fov_deg'?)");
  // Ties at the closest distance are all named, farther typos are not.
  CHECK(nearest_names("v_maxx", {"v_max", "a_max", "altitude"}) == std::vector<std::string>{"v_max"});
  CHECK(nearest_names("b_max", {"v_max", "a_max", "altitude"}) == std::vector<std::string>{"v_max", "a_max"});
}

TEST_CASE("nothing near, nothing offered, at most eight names", "[params]") {
  CHECK(did_you_mean_hint("zebra", {"range", "fov_deg"}) == "");
  CHECK(did_you_mean_hint("", {"range"}) == "");
  CHECK(did_you_mean_hint(std::string(100, 'a'), {std::string(100, 'a') + "b"}) == "");  // bounded cost
  CHECK(nearest_names("max", {"v_max", "a_max", "max_steps", "max_range", "max_iter", "max_a", "max_b", "max_c",
                              "max_d", "max_e"})
            .size() == 8);
  CHECK(did_you_mean_hint("x", {"a", "b", "x_y"}) == " (did you mean 'x_y'?)");
}

TEST_CASE("ParamTable names the keys an unknown key may have meant", "[params]") {
  struct Spec {
    double lambda_risk = 1, rastar_lambda = 2;
    void describe(ParamTable& t) {
      t.add("lambda_risk", lambda_risk, "risk weight of the optimiser");
      t.add("rastar_lambda", rastar_lambda, "risk weight of R-A*");
    }
  } spec;
  ParamTable t;
  spec.describe(t);
  std::vector<std::string> errors;
  t.apply({{"lambda", 1}}, "/planner/ranav", errors);
  CHECK(errors == std::vector<std::string>{
                      "/planner/ranav/lambda: unknown key (did you mean 'lambda_risk' or 'rastar_lambda'?)"});
}
