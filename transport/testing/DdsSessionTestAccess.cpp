#include "DdsSessionTestAccess.hpp"

#include "../src/DdsSessionImpl.hpp"

namespace mapcomm::transport {

void DdsSessionTestAccess::writeRawAbstraction(DdsSession& session, const msg::Abstraction& sample) {
  session.impl_->write(Topic::Abstraction, sample, "writeRawAbstraction");
}

void DdsSessionTestAccess::writeRawPlan(DdsSession& session, const msg::Plan& sample) {
  session.impl_->write(Topic::Plan, sample, "writeRawPlan");
}

void DdsSessionTestAccess::writeRawHello(DdsSession& session, const msg::Hello& sample) {
  session.impl_->write(Topic::Hello, sample, "writeRawHello");
}

}  // namespace mapcomm::transport
