#pragma once
// Per-topic QoS profiles in a Fast DDS XML profile file (config/dds/README.md): data_writer and
// data_reader profiles named after the mapcomm topics. Fast DDS silently ignores a profile no
// code asks for, so a misspelt topic name would quietly fall back to the defaults; this check
// makes it an error instead.
#include <string>

namespace mapcomm::transport {

/// Throws std::runtime_error naming the file, the line and the element if the file is not
/// well-formed XML, or if a data_writer / data_reader profile is named after no mapcomm topic
/// ("mapcomm_abstraction", "mapcomm_plan", "mapcomm_hello") and is not the default profile
/// (is_default_profile="true").
void checkTopicProfiles(const std::string& profileFile);

}  // namespace mapcomm::transport
