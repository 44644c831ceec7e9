#pragma once
// Minimal levelled logging to stderr, one line per message, prefixed with the program's name.
#include <string>

namespace mapcomm::app {

enum class LogLevel { Error = 0, Warn = 1, Info = 2, Debug = 3 };
LogLevel parseLogLevel(const std::string& text);  // error|warn|info|debug, else std::invalid_argument

void setLog(const std::string& program, LogLevel level);
void logError(const std::string& message);
void logWarn(const std::string& message);
void logInfo(const std::string& message);
void logDebug(const std::string& message);

}  // namespace mapcomm::app
