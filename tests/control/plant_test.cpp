// The plant between the commanded and the achieved acceleration.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "control/plant.hpp"
#include "control/point_mass.hpp"

using namespace ranav;

namespace {
RandomStream stream(uint64_t seed = 1) { return RandomStream(seed, "plant_test", 0, "plant"); }
}  // namespace

TEST_CASE("the ideal plant is the point mass, bit for bit", "[control][plant]") {
  PlantParams p;  // all reaction fields zero
  Plant plant(p, stream());
  REQUIRE(plant.ideal());
  RandomStream cmd(7, "cmd", 0, "x");
  Vec2 v = Vec2::Zero(), w = Vec2::Zero();
  for (int k = 0; k < 1000; ++k) {
    const Vec2 a(cmd.uniform(-5, 5), cmd.uniform(-5, 5));
    v = plant.next_velocity(v, a, 0.01);
    w = PointMass::next_velocity(w, a, 0.01, p.a_max, p.v_max);
    REQUIRE(v == w);
    REQUIRE(plant.acceleration() == a);
  }
}

TEST_CASE("the lag's step response follows 1 - exp(-t/tau) within 1 %", "[control][plant]") {
  PlantParams p;
  p.a_max = 10.0;
  p.v_max = 100.0;
  p.actuation_tau_s = 0.15;
  Plant plant(p, stream());
  const double dt = 0.01, c = 2.0, tau = p.actuation_tau_s;
  Vec2 v = Vec2::Zero();
  for (int k = 1; k <= 150; ++k) {
    v = plant.next_velocity(v, Vec2(c, 0), dt);
    const double t = k * dt;
    const double a_exact = c * (1.0 - std::exp(-t / tau));
    const double v_exact = c * (t - tau * (1.0 - std::exp(-t / tau)));
    INFO("t = " << t);
    CHECK(plant.acceleration().x() == Approx(a_exact).epsilon(0.01));
    CHECK(v.x() == Approx(v_exact).epsilon(0.01));
    CHECK(plant.acceleration().y() == 0.0);
  }
  // One time constant: 63.2 % of the command.
  PlantParams q = p;
  Plant again(q, stream());
  Vec2 u = Vec2::Zero();
  for (int k = 0; k < 15; ++k) u = again.next_velocity(u, Vec2(c, 0), dt);
  CHECK(again.acceleration().x() / c == Approx(1.0 - std::exp(-1.0)).epsilon(1e-9));
}

TEST_CASE("the jerk limit bounds the rate of the achieved acceleration", "[control][plant]") {
  PlantParams p;
  p.jerk_max = 37.7;
  Plant plant(p, stream());
  const double dt = 0.01;
  Vec2 v(1.6, 0), a_prev = Vec2::Zero();
  // A full brake command: the achieved deceleration ramps at jerk_max.
  for (int k = 1; k <= 20; ++k) {
    v = plant.next_velocity(v, Vec2(-p.a_max, 0), dt);
    const Vec2 a = plant.acceleration();
    CHECK((a - a_prev).norm() <= p.jerk_max * dt + 1e-12);
    CHECK(a.x() == Approx(-std::min(p.a_max, p.jerk_max * k * dt)));
    a_prev = a;
  }
}

TEST_CASE("lag and jerk limit lengthen a full stop", "[control][plant]") {
  // From v0 = 1.6 m/s under a constant full-brake command A = a_max: the
  // ideal point mass stops in v0^2 / (2 A); the lagged plant, whose
  // deceleration is A (1 - exp(-t / tau)), v0 tau - A tau^2 / 2 further
  // (integrating twice and dropping exp(-T / tau), T the stopping time).
  auto stop_distance = [](PlantParams p) {
    Plant plant(p, stream());
    Vec2 v(1.6, 0);
    double x = 0.0;
    for (int k = 0; k < 1000 && v.x() > 0.0; ++k) {
      const Vec2 next = plant.next_velocity(v, Vec2(-p.a_max, 0), 0.01);
      if (next.x() <= 0.0) break;
      v = next;
      x += v.x() * 0.01;
    }
    return x;
  };
  PlantParams ideal;
  PlantParams lag = ideal;
  lag.actuation_tau_s = 0.15;
  PlantParams both = lag;
  both.jerk_max = 37.7;
  PlantParams jerk = ideal;
  jerk.jerk_max = 37.7;
  const double d0 = stop_distance(ideal), d1 = stop_distance(lag), d2 = stop_distance(both);
  CHECK(d0 == Approx(1.6 * 1.6 / 6.0).margin(0.02));
  CHECK(d1 - d0 == Approx(1.6 * 0.15 - 3.0 * 0.15 * 0.15 / 2.0).epsilon(0.05));
  // The lag's fastest change, a_max / tau = 20 m/s^3, is below the jerk
  // limit: with both, the limit never binds on a brake from cruise.
  CHECK(d2 == d1);
  // Alone, the limit ramps the deceleration up over a_max / jerk_max = 0.08 s:
  // about v0 x 0.04 s further.
  CHECK(stop_distance(jerk) - d0 == Approx(1.6 * 3.0 / 37.7 / 2.0).epsilon(0.1));
}

TEST_CASE("the disturbance has its standard deviation and correlation time, from its stream", "[control][plant]") {
  PlantParams p;
  p.a_max = 1e3;
  p.v_max = 1e6;
  p.tracking_noise = 0.5;
  p.tracking_noise_tau_s = 0.2;
  const double dt = 0.01;
  Plant plant(p, stream());
  REQUIRE_FALSE(plant.ideal());
  std::vector<double> w;
  Vec2 v = Vec2::Zero();
  for (int k = 0; k < 200000; ++k) {
    v = plant.next_velocity(v, Vec2::Zero(), dt);
    w.push_back(plant.disturbance().x());
  }
  double m = 0, s2 = 0, c1 = 0;
  for (double x : w) m += x;
  m /= static_cast<double>(w.size());
  for (size_t i = 0; i < w.size(); ++i) {
    s2 += (w[i] - m) * (w[i] - m);
    if (i > 0) c1 += (w[i] - m) * (w[i - 1] - m);
  }
  CHECK(std::sqrt(s2 / static_cast<double>(w.size())) == Approx(0.5).epsilon(0.05));
  CHECK(c1 / s2 == Approx(std::exp(-dt / 0.2)).epsilon(0.01));
  // The same stream gives the same disturbance; another gives another.
  Plant same(p, stream()), other(p, stream(2));
  Vec2 a = Vec2::Zero(), b = Vec2::Zero(), c = Vec2::Zero();
  Plant first(p, stream());
  for (int k = 0; k < 10; ++k) {
    a = first.next_velocity(a, Vec2::Zero(), dt);
    b = same.next_velocity(b, Vec2::Zero(), dt);
    c = other.next_velocity(c, Vec2::Zero(), dt);
  }
  CHECK(a == b);
  CHECK(a != c);
}
