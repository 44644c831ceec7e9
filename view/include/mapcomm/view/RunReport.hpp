#pragma once
// report.html: one self-contained page per run (no external files): the summary, bits per step,
// cost per step, the template histogram and the final map (inline PNG, base64), and a "Wire"
// section that mapcomm-run redraws once it has merged the Sensor's files.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapcomm/io/Results.hpp"

namespace mapcomm::view {

/// What the page's "Wire" section shows: the paper's bits beside the IPv4 bytes each program
/// counted on the wire (DdsSession::wireCounts), and the encoder's timings.
struct ReportWire {
  long long bitsTotal = 0;                 // B, summary.json bits_total
  std::optional<WireCounts> actor;         // empty: no wire (one process, U, a profile without UDP)
  std::optional<WireCounts> sensor;        // empty: not merged, or no wire
  bool sensorProgram = false;              // RunOutput::sensorProgram
  std::optional<Percentiles> encoderMs;    // empty: the Sensor's timings are not merged
  bool uninformed = false;                 // U: no Sensor, no encoder
};

/// The page's HTML. `finalMapPng` is embedded as a data: URL.
std::string runReportHtml(const io::RunOutput& output, const std::vector<std::uint8_t>& finalMapPng);

/// The "Wire" section (between the markers <!-- wire --> and <!-- /wire -->).
std::string wireSectionHtml(const ReportWire& wire);

/// Replaces the "Wire" section of a page made by runReportHtml with `wire`'s; false (and `html`
/// unchanged) if the page has no such section.
bool replaceWireSection(std::string& html, const ReportWire& wire);

/// Standard base64 (RFC 4648, with padding).
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace mapcomm::view
