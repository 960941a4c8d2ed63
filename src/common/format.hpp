// One number printed with a printf format ("%.1f"), for the Markdown tables
// and figure labels that want a fixed number of digits.
#pragma once
#include <cstdio>
#include <string>

namespace ranav {

inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace ranav
