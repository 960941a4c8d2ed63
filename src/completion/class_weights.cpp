#include "completion/class_weights.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ranav::completion {

void count_classes(const std::vector<uint8_t>& label, ClassCounts& counts) {
  for (uint8_t v : label) {
    if (v == ssc::kIgnore) continue;
    if (v >= ssc::kNumClasses) throw std::invalid_argument("label value " + std::to_string(v) + " is not a class");
    ++counts[v];
  }
}

std::vector<float> class_weights(const ClassCounts& counts, double offset) {
  std::vector<float> w(counts.size(), 0.0f);
  for (size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] == 0) continue;
    const double n = counts[c] < 2 ? 2.0 : static_cast<double>(counts[c]);
    w[c] = static_cast<float>(1.0 / std::log(n + offset));
  }
  return w;
}

}  // namespace ranav::completion
