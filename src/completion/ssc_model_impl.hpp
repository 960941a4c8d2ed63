// What SscModel hides: the libtorch network. Included only by the completion
// .cpp files that need torch (the model and the trainer) and by the tests.
#pragma once
#include <nlohmann/json.hpp>

#include "completion/lmscnet.hpp"
#include "completion/ssc_model.hpp"

namespace ranav::completion {

struct SscModel::Impl {
  Lmscnet net{nullptr};
  nlohmann::json training = nlohmann::json::object();
};

}  // namespace ranav::completion
