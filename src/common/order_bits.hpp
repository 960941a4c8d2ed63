// Doubles as integer keys with the same order, for priority queues that
// compare many keys: an unsigned compare is cheaper than the branches of a
// double compare and orders exactly as `<` on finite doubles does.
#pragma once
#include <cstdint>
#include <cstring>

namespace ranav {

/// An unsigned integer that orders as the finite (non-NaN) double x does:
/// a < b exactly when order_bits(a) < order_bits(b). The sign bit is set for
/// x >= 0 and every bit flipped for x < 0; adding 0.0 first turns -0.0 into
/// +0.0, so that the two zeros, equal as doubles, get one key.
inline uint64_t order_bits(double x) {
  const double y = x + 0.0;
  uint64_t b;
  std::memcpy(&b, &y, sizeof b);
  return (b >> 63) ? ~b : b | (uint64_t{1} << 63);
}

}  // namespace ranav
