// SSC metrics against a hand-computed confusion matrix.
#include <catch2/catch.hpp>
#include <cmath>

#include "metrics/ssc_metrics.hpp"

using namespace ranav;

TEST_CASE("SSC metrics follow the SemanticKITTI definitions on a hand-computed example", "[metrics][ssc]") {
  // label: 0 0 1 2 2 255 6 0;  prediction: 0 2 1 2 0 3 6 6.
  const std::vector<uint8_t> label = {0, 0, 1, 2, 2, 255, 6, 0};
  const std::vector<uint8_t> pred = {0, 2, 1, 2, 0, 3, 6, 6};
  SscConfusion c;
  c.add(pred, label);
  CHECK(c.total() == 7u);  // the ignored voxel is not counted
  CHECK(c.count(0, 2) == 1u);
  CHECK(c.count(2, 0) == 1u);
  // Completion: TP = voxels 2, 3, 6; FP = 1, 7; FN = 4.
  CHECK(c.completion_iou() == Approx(3.0 / 6.0));
  CHECK(c.completion_precision() == Approx(3.0 / 5.0));
  CHECK(c.completion_recall() == Approx(3.0 / 4.0));
  // Per class: ground 1/1, building 1/(1+1+1), person 1/(1+1); 3, 4, 5 absent.
  CHECK(c.class_iou(1) == Approx(1.0));
  CHECK(c.class_iou(2) == Approx(1.0 / 3.0));
  CHECK(c.class_iou(6) == Approx(0.5));
  CHECK(std::isnan(c.class_iou(3)));  // predicted only where the label is ignored
  CHECK(c.miou() == Approx((1.0 + 1.0 / 3.0 + 0.5) / 3.0));

  SscConfusion twice = c;
  twice.merge(c);
  CHECK(twice.total() == 14u);
  CHECK(twice.completion_iou() == Approx(c.completion_iou()));

  CHECK_THROWS_AS(c.add({0, 9}, {0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(c.add({0}, {0, 1}), std::invalid_argument);
}
