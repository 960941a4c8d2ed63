#include "suite/family.hpp"

#include "suite/crowd.hpp"
#include "suite/doorway.hpp"
#include "suite/occluded_corner.hpp"
#include "suite/plaza_group.hpp"
#include "suite/street_crossing.hpp"

namespace ranav {

const std::vector<std::string>& family_names() {
  static const std::vector<std::string> names{"street_crossing", "occluded_corner", "doorway",
                                              "plaza_group", "crowd", kStaticControl};
  return names;
}

const std::vector<std::string>& base_families() {
  static const std::vector<std::string> names{"street_crossing", "occluded_corner", "doorway", "plaza_group", "crowd"};
  return names;
}

std::unique_ptr<Family> make_family(const std::string& name) {
  if (name == "street_crossing") return std::make_unique<StreetCrossing>();
  if (name == "occluded_corner") return std::make_unique<OccludedCorner>();
  if (name == "doorway") return std::make_unique<Doorway>();
  if (name == "plaza_group") return std::make_unique<PlazaGroup>();
  if (name == "crowd") return std::make_unique<CrowdFamily>();
  return nullptr;
}

}  // namespace ranav
