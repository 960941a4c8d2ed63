#include "common/signal_name.hpp"

#include <cstring>

namespace ranav {

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : std::to_string(sig);
}

std::string signal_description(int sig) {
  const char* what = ::strsignal(sig);
  return signal_name(sig) + " (" + (what ? what : "unknown") + ")";
}

}  // namespace ranav
