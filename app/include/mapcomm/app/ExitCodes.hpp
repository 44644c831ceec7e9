#pragma once
// The exit codes the programs share, and the one mapping from an exception that ended a program
// to its code (README, "Exit codes"). Each program adds its own (3, 4, 130, ...) in its header.
#include <exception>
#include <string>

namespace mapcomm::app {

inline constexpr int kExitBadInput = 2;       // an argument, file or peer the program refused
inline constexpr int kExitMachineFailed = 6;  // input accepted, then the machine failed (below)

/// True for the failures of the machine rather than of the input: io::MachineFailure (a file
/// could not be created, written, synced or renamed: a full disk, a quota, an I/O error) and
/// std::bad_alloc (out of memory).
bool isMachineFailure(const std::exception& e);

/// Logs `e` as the program's error line and returns kExitMachineFailed for a machine failure
/// (the line then starts "the machine failed: " and ends with `remedy`, if given: what to do once
/// there is room, e.g. the two programs' --resume), else kExitBadInput.
int logFailure(const std::exception& e, const std::string& remedy = "");

}  // namespace mapcomm::app
