#include "mapcomm/app/ExitCodes.hpp"

#include <new>

#include "mapcomm/app/Log.hpp"
#include "mapcomm/io/Files.hpp"

namespace mapcomm::app {

bool isMachineFailure(const std::exception& e) {
  return dynamic_cast<const io::MachineFailure*>(&e) != nullptr || dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
}

int logFailure(const std::exception& e, const std::string& remedy) {
  if (!isMachineFailure(e)) {
    logError(e.what());
    return kExitBadInput;
  }
  const bool memory = dynamic_cast<const std::bad_alloc*>(&e) != nullptr;
  // One line: mapcomm-run reports a program's last error line.
  logError(std::string("the machine failed: ") + (memory ? "out of memory (" + std::string(e.what()) + ")" : e.what()) +
           (remedy.empty() ? "" : "; " + remedy));
  return kExitMachineFailed;
}

}  // namespace mapcomm::app
