// The one mapping from the exception that ended a program to its exit code: 6 for a failure of
// the machine (io::MachineFailure, std::bad_alloc), 2 for any other (bad input).
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/io/Files.hpp"

namespace mapcomm::app {
namespace {

TEST(ExitCodes, MachineFailuresAreToldFromBadInput) {
  EXPECT_EQ(logFailure(io::MachineFailure("out/steps.csv: write failed: No space left on device")), kExitMachineFailed);
  EXPECT_EQ(logFailure(std::bad_alloc()), kExitMachineFailed);
  EXPECT_EQ(logFailure(std::invalid_argument("--seed: not a number")), kExitBadInput);
  EXPECT_EQ(logFailure(std::runtime_error("map.png: map file does not exist")), kExitBadInput);
  EXPECT_TRUE(isMachineFailure(io::MachineFailure("x")));
  EXPECT_FALSE(isMachineFailure(std::runtime_error("x")));
  EXPECT_EQ(kExitMachineFailed, 6);
  EXPECT_EQ(kExitBadInput, 2);
}

}  // namespace
}  // namespace mapcomm::app
