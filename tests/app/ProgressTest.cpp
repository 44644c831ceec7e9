// app::Progress: a line rewritten in place on a terminal (a pseudo-terminal here), nothing on a
// pipe, and the last update shown at the end even when the interval held it back.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mapcomm/app/Progress.hpp"

namespace mapcomm::app {
namespace {

std::string readAll(int fd) {
  std::string out;
  char buffer[256];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

TEST(ProgressTest, SilentOnAPipe) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::FILE* writer = ::fdopen(fds[1], "w");
  ASSERT_NE(writer, nullptr);
  {
    Progress progress(writer, std::chrono::milliseconds(0));
    EXPECT_FALSE(progress.enabled());
    progress.update(3, 10, 42);
  }
  std::fclose(writer);
  EXPECT_EQ(readAll(fds[0]), "");
  ::close(fds[0]);
}

TEST(ProgressTest, OnATerminalTheFirstAndTheLastUpdateAreShown) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const int slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave, 0);
  std::FILE* terminal = ::fdopen(slave, "w");
  ASSERT_NE(terminal, nullptr);
  {
    Progress progress(terminal, std::chrono::hours(1));  // only the first update passes the interval
    EXPECT_TRUE(progress.enabled());
    progress.update(0, 75, 16);
    progress.update(1, 74, 52);
    progress.update(149, 0, 6240);
  }
  std::fclose(terminal);
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  const std::string shown = readAll(master);
  ::close(master);
  EXPECT_NE(shown.find("step 0, distance to goal 75 cells, 16 bits"), std::string::npos) << shown;
  EXPECT_EQ(shown.find("step 1,"), std::string::npos) << "held back by the interval: " << shown;
  const std::string last = "\rstep 149, distance to goal 0 cells, 6240 bits\033[K";
  ASSERT_NE(shown.find(last), std::string::npos) << shown;
  // Ended with a newline (the terminal may turn \n into \r\n).
  EXPECT_NE(shown.find('\n', shown.find(last)), std::string::npos) << shown;
}

}  // namespace
}  // namespace mapcomm::app
