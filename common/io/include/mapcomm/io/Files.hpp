#pragma once
// Writing files: the one atomic-write scheme of the project, and the output-folder check every
// program makes before any work.
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace mapcomm::io {

/// A failure of the machine, not of the input: a file that accepted input asked for could not
/// be created, written, synced or renamed into place (a full disk, a quota, an I/O error). Thrown
/// by writeFileAtomically and the journal (Journal.hpp); the programs exit 6 on it
/// (app/ExitCodes.hpp), and `--resume` writes the outputs from the journals once there is room.
class MachineFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An input file (scenario, map, codebook) that does not exist; what() names it. A runtime_error,
/// so the programs report it like any other; the Python module raises FileNotFoundError.
class FileNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `path` through a temporary file beside it (`path` + ".tmp") and a rename,
/// so that a reader never sees a half-written file. Throws MachineFailure naming the file and the
/// system's reason (e.g. "No space left on device"); the temporary file is removed then.
void writeFileAtomically(const std::string& path, const std::string& bytes);
/// The same, with the content streamed by `write` (a large file needs no copy in memory).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Creates `folder` if needed and proves that a file can be written in it (a probe file, removed
/// again). Throws std::invalid_argument naming `flag` (e.g. "--out") and the folder otherwise.
void checkOutputFolder(const std::string& folder, const std::string& flag = "--out");

/// Where the file adapters report an input they accept with a loss (an 8-bit map): by default
/// stderr; app::setLog routes it to the program's log.
void setWarningHandler(std::function<void(const std::string&)> handler);
void warn(const std::string& message);

}  // namespace mapcomm::io
