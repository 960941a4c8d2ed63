// Semantic scene completion metrics with the SemanticKITTI definitions
// (Behley et al., ICCV 2019; used by LMSCNet): a confusion matrix over
// (prediction, label) voxel pairs where labels equal to 255 (ignore) are
// skipped;
//   completion:  occupied = any class other than empty (0);
//                IoU = TP / (TP + FP + FN), precision = TP / (TP + FP),
//                recall = TP / (TP + FN) over occupied-vs-empty;
//   semantics:   IoU_c = TP_c / (TP_c + FP_c + FN_c) per class c, and
//                mIoU = mean of IoU_c over the classes 1..K-1 (empty excluded).
// A ratio with a zero denominator is NaN (SemanticKITTI's evaluator divides
// by max(denominator, eps) and reports 0; a NaN here says "no voxel of this
// class in labels nor predictions"); mIoU averages the classes that are not NaN.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ranav {

class SscConfusion {
 public:
  /// Number of classes, ids 0..K-1, 0 = empty (ranav::ssc::kNumClasses).
  static constexpr int K = 7;
  /// The label value skipped by add().
  static constexpr uint8_t kIgnore = 255;

  /// Counts voxel pairs. A label of kIgnore is skipped; any other label or
  /// prediction outside 0..K-1 throws std::invalid_argument, as do buffers of
  /// different sizes.
  void add(const std::vector<uint8_t>& prediction, const std::vector<uint8_t>& label);
  void add(const uint8_t* prediction, const uint8_t* label, size_t n);
  /// Adds the counts of another accumulator (e.g. of another thread).
  void merge(const SscConfusion& other);

  /// Voxels with label `label` predicted as `prediction`.
  uint64_t count(int label, int prediction) const { return m_[static_cast<size_t>(label)][static_cast<size_t>(prediction)]; }
  /// Voxels counted (labels not ignored).
  uint64_t total() const;

  double completion_iou() const;
  double completion_precision() const;
  double completion_recall() const;
  /// IoU of class c (1..K-1; 0 gives the IoU of empty).
  double class_iou(int c) const;
  /// Mean of class_iou(1..K-1), skipping NaN classes; NaN when all are NaN.
  double miou() const;

 private:
  std::array<std::array<uint64_t, K>, K> m_{};  // m_[label][prediction]
};

}  // namespace ranav
