#pragma once
// A DDS domain of this test process's own: the first of 1..219 whose lock file
// /tmp/mapcomm-domain-N.lock it can lock (the same files the system tests and mapcomm-run
// claim), held until the process exits. Tests running in parallel then never share a domain.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace mapcomm::testing {

inline int claimTestDomain() {
  static const int domain = [] {
    for (int i = 0; i < 219; ++i) {
      const int d = 1 + static_cast<int>((getpid() + i) % 219);
      const int fd = open(("/tmp/mapcomm-domain-" + std::to_string(d) + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock lives with us
      if (fd >= 0) close(fd);
    }
    throw std::runtime_error("no free DDS domain in 1..219");
  }();
  return domain;
}

}  // namespace mapcomm::testing
