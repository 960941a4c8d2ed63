#include "perception/perceived_object.hpp"

namespace ranav {

const char* to_string(PerceivedType t) {
  switch (t) {
    case PerceivedType::I_Static: return "I";
    case PerceivedType::II_Moving: return "II";
    case PerceivedType::III_TemporarilyStatic: return "III";
  }
  return "III";
}

}  // namespace ranav
