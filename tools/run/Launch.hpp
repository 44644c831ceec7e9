#pragma once
// What mapcomm-run checks before it starts its two programs (the arguments it forwards), and what
// it reports once they have ended: each program's own line, mapcomm-run's exit code (documented in
// tools/run/main.cpp and the README) and the result files that exist.
#include <cstdint>
#include <string>
#include <vector>

namespace mapcomm::tools {

/// Checks the arguments mapcomm-run would start `program` ("mapcomm-actor", "mapcomm-sensor")
/// with, by the program's own rules (app::parseRunOptions, transport::resolveDdsConfig), so that
/// a bad value is refused before anything starts, with the program's message.
void checkForwardedArguments(const std::string& program, const std::vector<std::string>& arguments);

/// How one program ended.
struct ChildOutcome {
  std::string name;        // "actor" or "sensor"
  int exitCode = 0;        // when it exited
  int signal = 0;          // the signal that killed it; else 0
  bool stoppedByUs = false;  // mapcomm-run stopped it (timeout, or mapcomm-run was interrupted)
};

/// mapcomm-run's exit code, the first that applies: 2 a program refused its input or peer,
/// 6 the machine failed in a program (app::kExitMachineFailed: a file it could not write, out of
/// memory), 5 a program was killed by a signal mapcomm-run did not send, 130 a program was
/// interrupted, 3 the Sensor lost its Actor, 4 the Actor did not reach the goal, 1 any other
/// failure, 0.
int runExitCode(const std::vector<ChildOutcome>& children);

/// "exit 3", "exit 6, the machine failed", or "killed by signal 9 (Killed)".
std::string describeEnd(const ChildOutcome& child);

/// The line of `log` that says how program `program` ended: its last own error line
/// ("mapcomm-actor: error: ..."), else its last line; terminal colour codes removed. Only the
/// bytes from `from` on are read (a resumed run's log follows the earlier run's).
std::string outcomeLine(const std::string& log, const std::string& program, std::uintmax_t from = 0);

/// Which of the run's result files exist in `folder`, in the README's order.
std::vector<std::string> existingResultFiles(const std::string& folder);

}  // namespace mapcomm::tools
