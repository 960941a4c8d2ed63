#include <catch2/catch.hpp>
#include <cmath>

#include "completion/class_weights.hpp"

using namespace ranav;
using namespace ranav::completion;

TEST_CASE("class weights are 1/ln(count + 0.001): rare classes weigh more, absent ones nothing", "[completion]") {
  std::vector<uint8_t> label(1000, ssc::Empty);
  for (int i = 0; i < 100; ++i) label[i] = ssc::Ground;
  for (int i = 100; i < 110; ++i) label[i] = ssc::Building;
  label[110] = ssc::Person;
  for (int i = 111; i < 200; ++i) label[i] = ssc::kIgnore;
  ClassCounts counts{};
  count_classes(label, counts);
  CHECK(counts[ssc::Empty] == 800);
  CHECK(counts[ssc::Ground] == 100);
  CHECK(counts[ssc::Building] == 10);
  CHECK(counts[ssc::Person] == 1);
  CHECK(counts[ssc::Tree] == 0);

  const std::vector<float> w = class_weights(counts, 0.001);
  REQUIRE(w.size() == static_cast<size_t>(ssc::kNumClasses));
  CHECK(w[ssc::Empty] == Approx(1.0 / std::log(800.001)));
  CHECK(w[ssc::Ground] == Approx(1.0 / std::log(100.001)));
  CHECK(w[ssc::Building] == Approx(1.0 / std::log(10.001)));
  CHECK(w[ssc::Person] == Approx(1.0 / std::log(2.001)));  // a single voxel counts as two
  CHECK(w[ssc::Tree] == 0.0f);
  CHECK(w[ssc::Empty] < w[ssc::Ground]);
  CHECK(w[ssc::Ground] < w[ssc::Building]);
}

TEST_CASE("class counting rejects values that are neither a class nor ignore", "[completion]") {
  ClassCounts counts{};
  CHECK_THROWS_AS(count_classes({1, 2, 9}, counts), std::invalid_argument);
}
