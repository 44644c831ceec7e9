#include "mapcomm/io/Files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace mapcomm::io {
namespace {
std::function<void(const std::string&)> gWarn = [](const std::string& message) { std::cerr << "warning: " << message << std::endl; };

// ": <the system's reason>" if a call set errno since it was cleared, else "".
std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }
}  // namespace

void setWarningHandler(std::function<void(const std::string&)> handler) { gWarn = std::move(handler); }
void warn(const std::string& message) { gWarn(message); }

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  writeFileAtomically(path, [&bytes](std::ostream& out) { out << bytes; });
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = path + ".tmp";
  errno = 0;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw MachineFailure(path + ": cannot create the file" + reason());
    write(out);
    out.flush();
    if (out) out.close();  // checked too: some file systems (NFS) report a failed write only there
    if (!out) {
      const std::string message = path + ": write failed" + reason();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw MachineFailure(message);
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw MachineFailure(path + ": cannot write: " + error.message());
  }
}

void checkOutputFolder(const std::string& folder, const std::string& flag) {
  if (folder.empty()) throw std::invalid_argument(flag + ": the folder name is empty");
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::invalid_argument(flag + " '" + folder + "': cannot create the output folder: " + error.message());
  if (!std::filesystem::is_directory(folder)) throw std::invalid_argument(flag + " '" + folder + "' is not a folder");
  const std::filesystem::path probe = std::filesystem::path(folder) / (".mapcomm-probe-" + std::to_string(::getpid()));
  const bool written = static_cast<bool>(std::ofstream(probe, std::ios::binary | std::ios::trunc) << "probe\n");
  std::filesystem::remove(probe, error);
  if (!written) throw std::invalid_argument(flag + " '" + folder + "': cannot write in the output folder");
}

}  // namespace mapcomm::io
