#include "risk/obstacle_type.hpp"

namespace ranav {

const char* to_string(ObstacleType t) {
  switch (t) {
    case ObstacleType::I_Static: return "type_I";
    case ObstacleType::II_Moving: return "type_II";
    case ObstacleType::III_TemporarilyStatic: return "type_III";
  }
  return "type_?";
}

}  // namespace ranav
