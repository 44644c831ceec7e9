// A file that cannot be written once the input was accepted is io::MachineFailure (exit 6 in the
// programs), for the result files (writeFileAtomically) and the journal alike. The full disk is a
// file-size limit (RLIMIT_FSIZE, with SIGXFSZ ignored a write past it fails with EFBIG, as one
// on a full disk fails with ENOSPC), set in a child process so that this one keeps no limit.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "mapcomm/io/Files.hpp"
#include "mapcomm/io/Journal.hpp"

namespace mapcomm {
namespace {

namespace fs = std::filesystem;

fs::path tempFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mapcomm-machine-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs `body` in a child process with files limited to `limitBytes`; the child's exit code (0:
// `body` found what it expected; it prints why not on stderr otherwise).
int withFileSizeLimit(rlim_t limitBytes, const std::function<int()>& body) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{limitBytes, limitBytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(90);
    int code = 91;
    try {
      code = body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return 92;
  return WEXITSTATUS(status);
}

bool mentions(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return true;
  std::fprintf(stderr, "'%s' does not mention '%s'\n", text.c_str(), part.c_str());
  return false;
}

TEST(MachineFailure, AResultFileThatDoesNotFit) {
  const fs::path dir = tempFolder("result");
  const std::string path = (dir / "steps.csv").string();
  EXPECT_EQ(withFileSizeLimit(4096, [&] {
              try {
                io::writeFileAtomically(path, std::string(100000, 'x'));
              } catch (const io::MachineFailure& e) {
                return mentions(e.what(), path + ": write failed: File too large") ? 0 : 1;
              }
              return 2;
            }),
            0);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));  // removed again
  // Streamed content likewise (estimate.csv is written so).
  EXPECT_EQ(withFileSizeLimit(4096, [&] {
              try {
                io::writeFileAtomically(path, [](std::ostream& out) {
                  for (int i = 0; i < 20000; ++i) out << i << ",0.5\n";
                });
              } catch (const io::MachineFailure& e) {
                return mentions(e.what(), "File too large") ? 0 : 1;
              }
              return 2;
            }),
            0);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // Without the limit the same write succeeds.
  io::writeFileAtomically(path, std::string(100000, 'x'));
  EXPECT_EQ(fs::file_size(path), 100000u);
  // A file that cannot even be created (its folder is gone) is the machine's failure too.
  EXPECT_THROW(io::writeFileAtomically((dir / "gone" / "summary.json").string(), "{}"), io::MachineFailure);
  fs::remove_all(dir);
}

TEST(MachineFailure, AJournalRecordThatDoesNotFit) {
  const fs::path dir = tempFolder("journal");
  const std::string path = (dir / "actor.journal").string();
  io::JournalHeader header;
  header.role = "actor";
  header.framework = "as";
  header.nonce = 1;
  constexpr int kLimit = 1000;
  EXPECT_EQ(withFileSizeLimit(kLimit, [&] {
              io::JournalWriter writer = io::JournalWriter::create(path, header);
              const std::vector<std::uint8_t> record(100, 0x5A);
              try {
                for (int i = 0; i < 100; ++i) writer.append(1, record);
              } catch (const io::MachineFailure& e) {
                return mentions(e.what(), path + ": cannot write the journal: File too large") ? 0 : 1;
              }
              return 2;
            }),
            0);
  // What was written is a journal whose whole records a resume keeps: those that fitted.
  const std::optional<io::JournalContents> contents = io::readJournal(path);
  ASSERT_TRUE(contents.has_value());
  EXPECT_GT(contents->records.size(), 0u);
  EXPECT_LE(contents->wholeBytes + contents->tornBytes, static_cast<std::uint64_t>(kLimit));
  EXPECT_GT(contents->wholeBytes + 8 + 101, static_cast<std::uint64_t>(kLimit));  // the next record did not fit
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mapcomm
