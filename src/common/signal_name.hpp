// The name of a signal in messages about a process it ended.
#pragma once
#include <string>

namespace ranav {

/// "SIGSEGV" for SIGSEGV; the number when the signal has no name.
std::string signal_name(int sig);
/// "SIGSEGV (Segmentation fault)": the name and the system's description.
std::string signal_description(int sig);

}  // namespace ranav
