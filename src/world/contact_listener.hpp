// Records which obstacles Box2D reports touching the robot. Box2D calls back
// from inside b2World::Step, where the world must not be changed: the world
// reads this record after the step and decides there.
#pragma once
#include <box2d/box2d.h>

#include <map>
#include <vector>

namespace ranav {

/// Body user data of the robot; obstacles carry their index + 1.
inline constexpr uintptr_t kRobotUserData = ~uintptr_t(0);

class ContactListener : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override;
  void EndContact(b2Contact* contact) override;
  /// Indices of the obstacles touching the robot now, ascending.
  std::vector<int> touching() const;

 private:
  /// The obstacle index when the contact is between the robot and an obstacle, else -1.
  static int obstacle_of(b2Contact* contact);
  std::map<int, int> touching_;  // obstacle index -> touching fixture pairs
};

}  // namespace ranav
