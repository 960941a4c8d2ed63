// The name of a signal in messages about a process it ended.
#pragma once
#include <string>

namespace ranav {

/// "SIGSEGV" for SIGSEGV; the number when the signal has no name.
std::string signal_name(int sig);

}  // namespace ranav
