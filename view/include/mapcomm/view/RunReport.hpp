#pragma once
// report.html: one self-contained page per run (no external files): the summary, bits per step,
// cost per step, the template histogram and the final map (inline PNG, base64).
#include <cstdint>
#include <string>
#include <vector>

#include "mapcomm/io/Results.hpp"

namespace mapcomm::view {

/// The page's HTML. `finalMapPng` is embedded as a data: URL.
std::string runReportHtml(const io::RunOutput& output, const std::vector<std::uint8_t>& finalMapPng);

/// Standard base64 (RFC 4648, with padding).
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace mapcomm::view
