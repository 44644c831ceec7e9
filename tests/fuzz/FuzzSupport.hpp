#pragma once
// Shared by the fuzz harnesses (tests/fuzz/*/Fuzz.cpp): a check that aborts (libFuzzer and the
// replay driver both report an abort as a crash, with the input that caused it) and a private
// scratch folder for the harnesses whose code under test reads files.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

// A property of the code under test that the harness asserts (not assert(): NDEBUG must not
// silence a harness).
#define FUZZ_CHECK(condition)                                                              \
  do {                                                                                     \
    if (!(condition)) {                                                                    \
      std::fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)

namespace mapcomm::fuzz {

/// The outcome of the input being run, for the replay driver (ReplayMain.cpp), which checks each
/// seed's expected outcome (<harness>/seeds.txt): a harness calls markAccepted() once the code
/// under test accepted the input and every check on it passed. libFuzzer does not look at it.
inline bool& lastInputAccepted() {
  static bool accepted = false;
  return accepted;
}
inline void markAccepted() { lastInputAccepted() = true; }

/// A fresh folder under $TMPDIR (or /tmp), removed when the process exits normally. One per
/// process: libFuzzer runs one input at a time, so files in it are rewritten for every input.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/mapcomm-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    return std::filesystem::path(pattern);
  }();
  static const struct Remover {
    ~Remover() {
      std::error_code ignored;
      std::filesystem::remove_all(folder, ignored);
    }
  } remover;
  return folder;
}

/// Writes `size` bytes to `path` (truncating it).
inline void writeBytes(const std::filesystem::path& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  FUZZ_CHECK(out.good());
}

}  // namespace mapcomm::fuzz
