#include "Launch.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/app/RunOptions.hpp"
#include "mapcomm/transport/DdsConfig.hpp"

namespace mapcomm::tools {
namespace {

// Drops ANSI escape sequences (ESC [ parameters final-byte), which Fast DDS's log writes.
std::string withoutColour(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\x1b' && i + 1 < line.size() && line[i + 1] == '[') {
      i += 2;
      while (i < line.size() && !(line[i] >= '@' && line[i] <= '~')) ++i;
      continue;
    }
    out += line[i];
  }
  return out;
}

bool any(const std::vector<ChildOutcome>& children, bool (*test)(const ChildOutcome&)) {
  return std::any_of(children.begin(), children.end(), test);
}

}  // namespace

void checkForwardedArguments(const std::string& program, const std::vector<std::string>& arguments) {
  std::vector<std::string> all{program};
  all.insert(all.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const app::RunOptions options = app::parseRunOptions(static_cast<int>(all.size()), argv.data(), program);
  transport::resolveDdsConfig({options.domain, options.profile, options.peers, options.session, options.security});
}

std::string describeEnd(const ChildOutcome& child) {
  std::string end = child.signal != 0 ? "killed by signal " + std::to_string(child.signal) + " (" +
                                            strsignal(child.signal) + ")"
                                      : "exit " + std::to_string(child.exitCode);
  if (child.signal == 0 && child.exitCode == app::kExitMachineFailed) end += ", the machine failed";
  return child.stoppedByUs ? end + ", stopped by mapcomm-run" : end;
}

int runExitCode(const std::vector<ChildOutcome>& children) {
  if (any(children, [](const ChildOutcome& c) { return !c.stoppedByUs && c.signal == 0 && c.exitCode == 2; })) return 2;
  if (any(children, [](const ChildOutcome& c) { return !c.stoppedByUs && c.signal == 0 && c.exitCode == app::kExitMachineFailed; }))
    return app::kExitMachineFailed;
  if (any(children, [](const ChildOutcome& c) { return !c.stoppedByUs && c.signal != 0; })) return 5;
  if (any(children, [](const ChildOutcome& c) { return c.stoppedByUs || c.exitCode == 130; })) return 130;
  if (any(children, [](const ChildOutcome& c) { return c.name == "sensor" && c.exitCode == 3; })) return 3;
  if (any(children, [](const ChildOutcome& c) { return c.name == "actor" && c.exitCode == 4; })) return 4;
  if (any(children, [](const ChildOutcome& c) { return c.exitCode != 0; })) return 1;
  return 0;
}

std::string outcomeLine(const std::string& log, const std::string& program, std::uintmax_t from) {
  std::ifstream in(log);
  in.seekg(static_cast<std::streamoff>(from));
  std::string line, last, error;
  const std::string own = program + ": error: ";
  while (std::getline(in, line)) {
    line = withoutColour(line);
    if (line.empty()) continue;
    last = line;
    if (line.rfind(own, 0) == 0) error = line;
  }
  return error.empty() ? last : error;
}

std::vector<std::string> existingResultFiles(const std::string& folder) {
  std::vector<std::string> found;
  for (const char* name : {"summary.json", "steps.csv", "estimate.csv", "final_map.png", "report.html", "run.json",
                           "sensor_steps.csv", "sensor_summary.json"})
    if (std::filesystem::is_regular_file(std::filesystem::path(folder) / name)) found.emplace_back(name);
  return found;
}

}  // namespace mapcomm::tools
