#pragma once
// Test-only access to a DdsSession's writers: publishes samples exactly as given, without
// encoding or checks, so that tests can inject malformed or foreign samples. Linked only into
// tests (target mapcomm_transport_testing).
#include "mapcomm.h"
#include "mapcomm/transport/DdsSession.hpp"

namespace mapcomm::transport {

struct DdsSessionTestAccess {
  static void writeRawAbstraction(DdsSession& session, const msg::Abstraction& sample);
  static void writeRawPlan(DdsSession& session, const msg::Plan& sample);
  static void writeRawHello(DdsSession& session, const msg::Hello& sample);
};

}  // namespace mapcomm::transport
