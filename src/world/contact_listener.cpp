#include "world/contact_listener.hpp"

namespace ranav {

int ContactListener::obstacle_of(b2Contact* contact) {
  const uintptr_t a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
  const uintptr_t b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
  if (a == kRobotUserData && b != kRobotUserData && b != 0) return static_cast<int>(b - 1);
  if (b == kRobotUserData && a != kRobotUserData && a != 0) return static_cast<int>(a - 1);
  return -1;
}

void ContactListener::BeginContact(b2Contact* contact) {
  const int i = obstacle_of(contact);
  if (i >= 0) ++touching_[i];
}

void ContactListener::EndContact(b2Contact* contact) {
  const int i = obstacle_of(contact);
  if (i < 0) return;
  auto it = touching_.find(i);
  if (it != touching_.end() && --it->second <= 0) touching_.erase(it);
}

std::vector<int> ContactListener::touching() const {
  std::vector<int> out;
  out.reserve(touching_.size());
  for (const auto& [index, pairs] : touching_) out.push_back(index);
  return out;
}

}  // namespace ranav
