// Builds a generated scene piece by piece in the family's own frame (robot
// from (0, 0) to (L, 0), the starter's side at y < 0) and writes it as a
// scenario document, mirrored in y when asked. Ids are the class and a
// counter (building_1, car_2, starter_1, ...); numbers are rounded to 1 mm so
// that the files read as written by hand.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "scenario/scenario.hpp"
#include "suite/common_params.hpp"

namespace ranav {

/// Radius and height of every person of the suite (a pedestrian's footprint).
inline constexpr double kPersonRadius = 0.25;
inline constexpr double kPersonHeight = 1.75;

/// A person who stands until a trigger fires, then walks its waypoints.
struct StarterSpec {
  Vec2 position = Vec2::Zero();
  std::vector<Vec2> waypoints;      // walked in order, stops at the last
  double trigger_distance = -1.0;   // m, nominal; < 0: no distance trigger
  double sight_range = -1.0;        // m, line-of-sight trigger's max_range; < 0: none
  double heading_jitter_deg = 0.0;  // per-trial jitter U[-h, h] of the walking direction
  bool social_force = false;        // walks by social force (docs/pedestrians.md) once started
};

/// How a walker walks: its script, or social force toward its waypoints,
/// seeing the robot only when `avoid_robot` (docs/pedestrians.md).
struct WalkerMotion {
  bool social_force = false;
  bool avoid_robot = false;
};

class SceneBuilder {
 public:
  SceneBuilder(const CommonSceneParams& common, double length);

  double length() const { return length_; }
  const CommonSceneParams& common() const { return common_; }
  void set_bounds(const Vec2& lo, const Vec2& hi);
  void set_description(std::string text) { description_ = std::move(text); }

  /// Static obstacles; each returns its id.
  std::string building(const Vec2& center, const Vec2& size, double height);
  std::string wall(const Vec2& center, const Vec2& size, double height);
  std::string vehicle(const Vec2& center, const Vec2& size);
  std::string tree(const Vec2& center, double radius);
  /// A bench or kiosk: a low box of no semantic class the planners know.
  std::string bench(const Vec2& center, const Vec2& size);
  std::string standing_person(const Vec2& p);
  /// A person walking its waypoints from t = 0 at `speed`, stopping at the
  /// last one or looping back to the first.
  std::string walker(const Vec2& p, const std::vector<Vec2>& waypoints, double speed, bool loop,
                     WalkerMotion motion = {});
  std::string starter(const StarterSpec& spec);
  /// A group of starters of which `starts` start per trial (issue 17's groups).
  void group(const std::vector<std::string>& members, int starts);

  /// Distance from `p` to the nearest footprint placed so far (+inf when none).
  double clearance(const Vec2& p) const;
  /// The footprints placed so far, in order.
  const std::vector<Shape>& shapes() const { return shapes_; }

  /// The scenario document (ordered keys), mirrored in y when `mirror`; no
  /// `generator` block yet.
  nlohmann::ordered_json document(const std::string& name, bool mirror) const;

 private:
  std::string next_id(const std::string& prefix);
  struct Entry {
    std::string id, cls;
    Shape shape;
    double height = 1.0;
    enum class Kind { Stationary, Walker, Starter } kind = Kind::Stationary;
    std::vector<Vec2> waypoints;
    double speed = 0.0;
    bool loop = false;
    WalkerMotion motion;
    double trigger_distance = -1.0, sight_range = -1.0;
  };
  struct GroupEntry {
    std::string id;
    std::vector<std::string> members;
    int starts = 1;
  };
  std::string add(const std::string& prefix, Entry entry);
  std::string add_static(const std::string& prefix, const std::string& cls, Shape shape, double height);
  nlohmann::ordered_json obstacle_json(const Entry& e, bool mirror) const;

  CommonSceneParams common_;
  double length_;
  Vec2 bounds_lo_, bounds_hi_;
  std::string description_;
  std::vector<Shape> shapes_;
  std::vector<Entry> entries_;
  std::vector<nlohmann::ordered_json> randomize_;  // carry no coordinates: the same mirrored or not
  std::vector<GroupEntry> groups_;
  std::vector<std::pair<std::string, int>> counters_;
};

/// x rounded to 1 mm.
double round_mm(double x);

}  // namespace ranav
