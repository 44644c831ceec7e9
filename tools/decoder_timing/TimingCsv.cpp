#include "TimingCsv.hpp"

#include "mapcomm/core/GridMap.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace mapcomm::decoder_timing {
namespace {

const char* kHeader =
    "horizon,decoder,status,steps,mean_decoder_ms,p50_decoder_ms,p99_decoder_ms,accumulated_cost,bits,reached_goal,"
    "seed,wall_seconds";

std::string csvLine(const Row& r) {
  std::ostringstream out;
  out << std::setprecision(10) << r.horizon << ',' << r.decoder << ',' << r.status << ',' << r.steps << ',' << r.meanMs
      << ',' << r.p50Ms << ',' << r.p99Ms << ',';
  if (r.cost) out << *r.cost;
  out << ',';
  if (r.bits) out << *r.bits;
  out << ',';
  if (r.reachedGoal) out << (*r.reachedGoal ? 1 : 0);
  out << ',' << r.seed << ',' << std::setprecision(4) << r.wallSeconds;
  return out.str();
}

}  // namespace

std::vector<Row> readCsv(const std::string& path) {
  std::vector<Row> rows;
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    const std::vector<std::string> f = splitFields(line, ',');
    if (f.size() != 12) continue;
    try {
      Row r;
      r.horizon = std::stoi(f[0]);
      r.decoder = f[1];
      r.status = f[2];
      r.steps = std::stoi(f[3]);
      r.meanMs = std::stod(f[4]);
      r.p50Ms = std::stod(f[5]);
      r.p99Ms = std::stod(f[6]);
      if (!f[7].empty()) r.cost = std::stod(f[7]);
      if (!f[8].empty()) r.bits = std::stoll(f[8]);
      if (!f[9].empty()) r.reachedGoal = f[9] == "1";
      r.seed = std::stoull(f[10]);
      r.wallSeconds = std::stod(f[11]);
      rows.push_back(r);
    } catch (const std::exception&) {
    }
  }
  return rows;
}

std::string csvText(const std::vector<Row>& rows) {
  std::string text = std::string(kHeader) + '\n';
  for (const Row& r : rows) text += csvLine(r) + '\n';
  return text;
}

}  // namespace mapcomm::decoder_timing
