#include "mapcomm/io/Files.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace mapcomm::io {
namespace {
std::function<void(const std::string&)> gWarn = [](const std::string& message) { std::cerr << "warning: " << message << std::endl; };
}  // namespace

void setWarningHandler(std::function<void(const std::string&)> handler) { gWarn = std::move(handler); }
void warn(const std::string& message) { gWarn(message); }

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  writeFileAtomically(path, [&bytes](std::ostream& out) { out << bytes; });
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write");
    write(out);
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error(path + ": write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(path + ": cannot write: " + error.message());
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
