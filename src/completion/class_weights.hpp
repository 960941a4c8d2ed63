// Class weights of LMSCNet's cross-entropy: w_c = 1 / ln(n_c + offset), where
// n_c is the number of training voxels labelled c (ignore excluded). LMSCNet
// computes them from voxel counts, not fractions: with a fraction f < 1,
// ln(f + 0.001) < 0 and the weights would be negative.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "perception/ssc/ssc_grid.hpp"

namespace ranav::completion {

using ClassCounts = std::array<uint64_t, ssc::kNumClasses>;

/// Adds the voxels of `label` to `counts` per class; kIgnore is skipped.
/// Throws std::invalid_argument for a value that is neither a class nor kIgnore.
void count_classes(const std::vector<uint8_t>& label, ClassCounts& counts);

/// w_c = 1 / ln(n_c + offset) for n_c >= 2; a class absent from the training
/// set (n_c = 0) never is a target and gets 0; a single voxel (n_c = 1, where
/// ln(1 + offset) ≈ offset makes the weight explode) is weighted as n_c = 2.
std::vector<float> class_weights(const ClassCounts& counts, double offset);

}  // namespace ranav::completion
