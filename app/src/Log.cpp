#include "mapcomm/app/Log.hpp"

#include "mapcomm/io/Files.hpp"

#include <iostream>
#include <mutex>
#include <stdexcept>

namespace mapcomm::app {
namespace {
std::string gProgram = "mapcomm";
LogLevel gLevel = LogLevel::Info;
std::mutex gMutex;

void emit(LogLevel level, const char* tag, const std::string& message) {
  if (static_cast<int>(level) > static_cast<int>(gLevel)) return;
  std::lock_guard<std::mutex> lock(gMutex);
  std::cerr << gProgram << ": " << tag << message << std::endl;
}
}  // namespace

LogLevel parseLogLevel(const std::string& text) {
  if (text == "error") return LogLevel::Error;
  if (text == "warn") return LogLevel::Warn;
  if (text == "info") return LogLevel::Info;
  if (text == "debug") return LogLevel::Debug;
  throw std::invalid_argument("--log-level must be one of error, warn, info, debug, got '" + text + "'");
}

void setLog(const std::string& program, LogLevel level) {
  gProgram = program;
  gLevel = level;
  io::setWarningHandler(logWarn);
}
void logError(const std::string& message) { emit(LogLevel::Error, "error: ", message); }
void logWarn(const std::string& message) { emit(LogLevel::Warn, "warning: ", message); }
void logInfo(const std::string& message) { emit(LogLevel::Info, "", message); }
void logDebug(const std::string& message) { emit(LogLevel::Debug, "debug: ", message); }

}  // namespace mapcomm::app
