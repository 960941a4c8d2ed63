// The paper's three obstacle types (Section IV). The type decides which risk
// model a source uses: Type I and Type III get the static Gaussian (eq. 1-3),
// Type II the velocity-dependent dynamic model (eq. 4-6).
#pragma once

namespace ranav {

/// Type I permanently static (building, wall, tree), Type II moving (observed
/// moving), Type III temporarily static (a person or vehicle standing still).
enum class ObstacleType { I_Static, II_Moving, III_TemporarilyStatic };

/// A short name for logs and parameter keys ("type_I", "type_II", "type_III").
const char* to_string(ObstacleType t);

}  // namespace ranav
