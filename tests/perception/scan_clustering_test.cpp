#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>

#include "perception/label_noise.hpp"
#include "perception/scan_clustering.hpp"
#include "tests/support/synthetic_scan.hpp"

using namespace ranav;
using namespace ranav::test;

namespace {
SensorSpec sensor() {
  SensorSpec s;
  s.range = 10.0;
  s.resolution_deg = 0.5;
  return s;
}
}  // namespace

TEST_CASE("a person's centre is found behind the near side the scan sees", "[perception][clustering]") {
  const std::vector<SynthObject> world{person(0, Vec2(4.0, 3.0))};
  const Scan scan = make_scan(world, Vec2::Zero(), 0.0, sensor());
  const auto clusters = cluster_scan(scan, ClusteringParams());
  REQUIRE(clusters.size() == 1);
  CHECK(clusters[0].cls == SemanticClass::Person);
  CHECK(clusters[0].truth_id == 0);
  CHECK((clusters[0].center - Vec2(4.0, 3.0)).norm() < 0.03);
  CHECK(clusters[0].radius == Approx(0.3).margin(0.04));
  // The plain centroid of the points would be short by most of a radius.
  Vec2 centroid = Vec2::Zero();
  for (int i : clusters[0].rays) centroid += scan.rays[i].point;
  centroid /= static_cast<double>(clusters[0].rays.size());
  CHECK((centroid - Vec2(4.0, 3.0)).norm() > 0.15);
}

TEST_CASE("the circle fit stays close under range noise", "[perception][clustering]") {
  SensorSpec s = sensor();
  s.range_noise = 0.02;
  RandomStream rng(7, "clustering", 0, "noise");
  const std::vector<SynthObject> world{person(0, Vec2(0.0, 5.0))};
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    const auto clusters = cluster_scan(make_scan(world, Vec2::Zero(), 0.0, s, &rng), ClusteringParams());
    REQUIRE(clusters.size() == 1);
    worst = std::max(worst, (clusters[0].center - Vec2(0.0, 5.0)).norm());
  }
  CHECK(worst < 0.12);
}

TEST_CASE("a building gets the oriented box of its visible faces", "[perception][clustering]") {
  const double yaw = deg2rad(30.0);
  const std::vector<SynthObject> world{building(0, Vec2(6.0, 0.0), Vec2(1.5, 1.0), yaw)};
  const auto clusters = cluster_scan(make_scan(world, Vec2::Zero(), 0.0, sensor()), ClusteringParams());
  REQUIRE(clusters.size() == 1);
  const ScanCluster& c = clusters[0];
  CHECK(c.cls == SemanticClass::Building);
  CHECK_FALSE(c.circle);
  // Two faces are visible (an L): the box of the L is the whole footprint.
  const double dyaw = std::remainder(c.yaw - yaw, 0.5 * kPi);
  CHECK(std::abs(dyaw) < deg2rad(2.0));
  const double a = std::max(c.half_extent.x(), c.half_extent.y());
  const double b = std::min(c.half_extent.x(), c.half_extent.y());
  CHECK(a == Approx(1.5).margin(0.08));
  CHECK(b == Approx(1.0).margin(0.08));
  CHECK((c.center - Vec2(6.0, 0.0)).norm() < 0.1);
}

namespace {

// The box search by its definition: every yaw's bounds folded point by point
// with Eigen's cwiseMin / cwiseMax, its full score (closeness or area); the
// first yaw that beats the best by more than 1e-12 wins. Buildings only (no
// vehicle depth prior).
struct ReferenceBox {
  double yaw = 0.0;
  Vec2 center, half;
};

ReferenceBox reference_box(const Scan& scan, const ScanCluster& c, const ClusteringParams& p) {
  const double step = deg2rad(p.box_yaw_step_deg);
  const int n_steps = std::max(1, static_cast<int>(std::floor(0.5 * kPi / step)));
  double best = -std::numeric_limits<double>::infinity();
  ReferenceBox out;
  for (int k = 0; k < n_steps; ++k) {
    const double yaw = k * step;
    const Vec2 ax = unit(yaw), ay = unit(yaw + 0.5 * kPi);
    std::vector<Vec2> pr;
    for (int i : c.rays) pr.push_back(Vec2(scan.rays[i].point.dot(ax), scan.rays[i].point.dot(ay)));
    Vec2 lo = pr.front(), hi = pr.front();
    for (const Vec2& q : pr) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    double score = 0.0;
    if (p.box_criterion == "closeness")
      for (const Vec2& q : pr)
        score += 1.0 / std::max(std::min(std::min(hi.x() - q.x(), q.x() - lo.x()), std::min(hi.y() - q.y(), q.y() - lo.y())),
                                p.box_closeness_floor_m);
    else
      score = -(hi.x() - lo.x()) * (hi.y() - lo.y());
    if (score > best + 1e-12) {
      best = score;
      const Vec2 mid = 0.5 * (lo + hi);
      out = {yaw, ax * mid.x() + ay * mid.y(), 0.5 * (hi - lo)};
    }
  }
  return out;
}

double best_closeness_yaw(const Scan& scan, const ScanCluster& c, const ClusteringParams& p) {
  return reference_box(scan, c, p).yaw;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A scan whose hits are exactly `points`, seen from `origin`, all of one building.
Scan scan_of_points(const std::vector<Vec2>& points, const Vec2& origin) {
  Scan scan;
  scan.origin = origin;
  scan.range_max = 50.0;
  for (const Vec2& q : points) {
    ScanRay r;
    r.hit = true;
    r.point = q;
    r.range = (q - origin).norm();
    r.angle = std::atan2(q.y() - origin.y(), q.x() - origin.x());
    r.object_id = 0;
    r.cls = SemanticClass::Building;
    scan.rays.push_back(r);
  }
  return scan;
}

// Exact zeros get a random sign: the bounds must keep the one the ordered fold keeps.
double signed_zero(double v, RandomStream& rng) { return v == 0.0 && rng.index(2) ? -0.0 : v; }
}  // namespace

TEST_CASE("a box's yaw is the one of the highest full closeness score", "[perception][clustering]") {
  // Buildings and vehicles at random poses and sizes, with range noise: long
  // and short clusters, one face or two.
  SensorSpec s = sensor();
  s.range_noise = 0.01;
  RandomStream rng(11, "clustering", 0, "boxes");
  const ClusteringParams p;
  int boxes = 0, mismatches = 0;
  for (int k = 0; k < 60; ++k) {
    const Vec2 c(rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0));
    if (c.norm() < 3.0) continue;
    SynthObject o = building(0, c, Vec2(rng.uniform(0.3, 2.5), rng.uniform(0.2, 1.5)), rng.uniform(-kPi, kPi));
    if (k % 2) o.cls = SemanticClass::Vehicle;
    const Scan scan = make_scan({o}, Vec2::Zero(), 0.0, s, &rng);
    for (const ScanCluster& cl : cluster_scan(scan, p)) {
      if (cl.circle) continue;
      ++boxes;
      mismatches += cl.yaw != best_closeness_yaw(scan, cl, p);
    }
  }
  INFO(boxes << " boxes");
  REQUIRE(boxes > 40);
  CHECK(mismatches == 0);
}

TEST_CASE("objects apart, a person against a wall and one across the scan seam", "[perception][clustering]") {
  SECTION("two people 1 m apart are two objects") {
    const std::vector<SynthObject> world{person(0, Vec2(-0.5, 4.0)), person(1, Vec2(0.5, 4.0))};
    CHECK(cluster_scan(make_scan(world, Vec2::Zero(), 0.0, sensor()), ClusteringParams()).size() == 2);
  }
  SECTION("a person touching a building is split off by its label") {
    const std::vector<SynthObject> world{building(0, Vec2(0.0, 6.0), Vec2(3.0, 0.5)),
                                         person(1, Vec2(1.0, 5.25), Vec2::Zero(), 0.25)};
    const auto clusters = cluster_scan(make_scan(world, Vec2::Zero(), 0.0, sensor()), ClusteringParams());
    int people = 0, buildings = 0;
    for (const auto& c : clusters) {
      people += c.cls == SemanticClass::Person;
      buildings += c.cls == SemanticClass::Building;
    }
    CHECK(people == 1);
    CHECK(buildings >= 1);
  }
  SECTION("a person straddling the first and last ray of a full scan is one object") {
    const std::vector<SynthObject> world{person(0, Vec2(-4.0, 0.0))};
    const auto clusters = cluster_scan(make_scan(world, Vec2::Zero(), 0.0, sensor()), ClusteringParams());
    REQUIRE(clusters.size() == 1);
    CHECK((clusters[0].center - Vec2(-4.0, 0.0)).norm() < 0.05);
  }
}

TEST_CASE("label noise flips hits but the majority keeps the class", "[perception][clustering]") {
  const std::vector<SynthObject> world{person(0, Vec2(0.0, 3.0))};
  LabelNoiseParams noise;
  noise.p_person = 0.2;
  RandomStream rng(3, "labels", 0, "noise");
  int flipped = 0, hits = 0, kept = 0;
  for (int k = 0; k < 20; ++k) {
    Scan scan = make_scan(world, Vec2::Zero(), 0.0, sensor());
    apply_label_noise(scan, noise, rng);
    for (const auto& r : scan.rays) {
      hits += r.hit;
      flipped += r.hit && r.cls != SemanticClass::Person;
    }
    const auto clusters = cluster_scan(scan, ClusteringParams());
    for (const auto& c : clusters) kept += c.cls == SemanticClass::Person && c.rays.size() > 10;
  }
  CHECK(static_cast<double>(flipped) / hits == Approx(0.2).margin(0.05));
  CHECK(kept == 20);
  SECTION("a class of probability 0 keeps its labels, and the same stream gives the same labels") {
    Scan a = make_scan(world, Vec2::Zero(), 0.0, sensor());
    Scan b = a;
    LabelNoiseParams none;
    none.p_person = 0.0;
    apply_label_noise(a, none, rng);
    for (size_t i = 0; i < a.rays.size(); ++i) CHECK(a.rays[i].cls == b.rays[i].cls);
    RandomStream r1(5, "s", 1, "labels"), r2(5, "s", 1, "labels");
    apply_label_noise(a, noise, r1);
    apply_label_noise(b, noise, r2);
    for (size_t i = 0; i < a.rays.size(); ++i) CHECK(a.rays[i].cls == b.rays[i].cls);
  }
}

TEST_CASE("the box search's bounds and yaw are bit for bit those of its definition", "[perception][clustering]") {
  // L-shapes on a 0.25 m grid (exact zeros of either sign, ties between
  // points), the same rotated, and walls on x = 0 whose width is a zero of
  // one sign or the other; odd and even point counts; both criteria.
  RandomStream rng(12, "clustering", 0, "box bits");
  int boxes = 0, differ = 0;
  for (int k = 0; k < 600; ++k) {
    std::vector<Vec2> pts;
    const int n1 = static_cast<int>(rng.index(25)), n2 = 2 + static_cast<int>(rng.index(25));
    if (k % 3 == 2) {
      for (int i = 0; i < n2; ++i) pts.push_back(Vec2(signed_zero(0.0, rng), 1.0 + 0.05 * i));
    } else {
      const Vec2 corner(0.25 * (static_cast<int>(rng.index(17)) - 8), 0.25 * (static_cast<int>(rng.index(17)) - 8));
      for (int i = n1; i > 0; --i) pts.push_back(corner + Vec2(0.05 * i, 0.0));
      for (int i = 0; i < n2; ++i) pts.push_back(corner + Vec2(0.0, 0.05 * i));
      const double yaw = k % 3 == 1 ? rng.uniform(-kPi, kPi) : 0.0;
      for (Vec2& q : pts) {
        q = unit(yaw) * q.x() + unit(yaw + 0.5 * kPi) * q.y();
        q = Vec2(signed_zero(q.x(), rng), signed_zero(q.y(), rng));
      }
    }
    ClusteringParams p;
    if (k % 2) p.box_criterion = "area";
    const Scan scan = scan_of_points(pts, Vec2(-9.0, -9.5));
    for (const ScanCluster& cl : cluster_scan(scan, p)) {
      REQUIRE_FALSE(cl.circle);
      ++boxes;
      const ReferenceBox ref = reference_box(scan, cl, p);
      const bool same = same_bits(cl.yaw, ref.yaw) && same_bits(cl.center.x(), ref.center.x()) &&
                        same_bits(cl.center.y(), ref.center.y()) && same_bits(cl.half_extent.x(), ref.half.x()) &&
                        same_bits(cl.half_extent.y(), ref.half.y());
      if (!same) {
        UNSCOPED_INFO("shape " << k << ": half " << cl.half_extent.transpose() << " vs " << ref.half.transpose());
        ++differ;
      }
    }
  }
  INFO(boxes << " boxes");
  REQUIRE(boxes >= 600);
  CHECK(differ == 0);
}
