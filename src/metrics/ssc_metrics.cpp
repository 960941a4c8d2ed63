#include "metrics/ssc_metrics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ranav {

namespace {
double ratio(uint64_t num, uint64_t den) {
  return den == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(num) / static_cast<double>(den);
}
}  // namespace

void SscConfusion::add(const std::vector<uint8_t>& prediction, const std::vector<uint8_t>& label) {
  if (prediction.size() != label.size())
    throw std::invalid_argument("SscConfusion::add: prediction has " + std::to_string(prediction.size()) +
                                " voxels, label " + std::to_string(label.size()));
  add(prediction.data(), label.data(), label.size());
}

void SscConfusion::add(const uint8_t* prediction, const uint8_t* label, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (label[i] == kIgnore) continue;
    if (label[i] >= K || prediction[i] >= K)
      throw std::invalid_argument("SscConfusion::add: voxel " + std::to_string(i) + " has label " +
                                  std::to_string(label[i]) + ", prediction " + std::to_string(prediction[i]));
    ++m_[label[i]][prediction[i]];
  }
}

void SscConfusion::merge(const SscConfusion& other) {
  for (int l = 0; l < K; ++l)
    for (int p = 0; p < K; ++p) m_[static_cast<size_t>(l)][static_cast<size_t>(p)] += other.count(l, p);
}

uint64_t SscConfusion::total() const {
  uint64_t n = 0;
  for (const auto& row : m_)
    for (uint64_t v : row) n += v;
  return n;
}

// Completion: occupied (any class but empty) against empty.
double SscConfusion::completion_iou() const {
  uint64_t tp = 0, fp = 0, fn = 0;
  for (int l = 0; l < K; ++l)
    for (int p = 0; p < K; ++p) {
      const uint64_t v = count(l, p);
      if (l != 0 && p != 0) tp += v;
      else if (l == 0 && p != 0) fp += v;
      else if (l != 0 && p == 0) fn += v;
    }
  return ratio(tp, tp + fp + fn);
}

double SscConfusion::completion_precision() const {
  uint64_t tp = 0, fp = 0;
  for (int l = 0; l < K; ++l)
    for (int p = 1; p < K; ++p) (l != 0 ? tp : fp) += count(l, p);
  return ratio(tp, tp + fp);
}

double SscConfusion::completion_recall() const {
  uint64_t tp = 0, fn = 0;
  for (int l = 1; l < K; ++l)
    for (int p = 0; p < K; ++p) (p != 0 ? tp : fn) += count(l, p);
  return ratio(tp, tp + fn);
}

double SscConfusion::class_iou(int c) const {
  const uint64_t tp = count(c, c);
  uint64_t fp = 0, fn = 0;
  for (int o = 0; o < K; ++o) {
    if (o == c) continue;
    fp += count(o, c);
    fn += count(c, o);
  }
  return ratio(tp, tp + fp + fn);
}

double SscConfusion::miou() const {
  double sum = 0.0;
  int n = 0;
  for (int c = 1; c < K; ++c) {
    const double iou = class_iou(c);
    if (std::isnan(iou)) continue;
    sum += iou;
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / n;
}

}  // namespace ranav
