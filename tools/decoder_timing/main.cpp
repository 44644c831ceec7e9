// mapcomm-decoder-timing: the paper's Section V-C. For each Sensor horizon T^S, runs the
// in-process AS loop once with the Kalman decoder and once with the predecessor's QP decoder
// (common/qp) and records the Actor's decoder time per step, the accumulated cost and the bits.
//
//   mapcomm-decoder-timing SCENARIO --horizons 20,40,80 --out DIR [--seed N] [--set k=v ...]
//                          [--run-timeout SECONDS] [--decoders kalman,qp]
//
// Results: DIR/decoder_timing.csv (TimingCsv.hpp), one row per (horizon, decoder) run, rewritten
// atomically as each run ends. Resumable: pairs already in the CSV with status ok or timeout are
// skipped (delete the row to redo one); error rows are retried. Each run executes in a forked
// child process (TimedRun.hpp) that the parent kills (SIGKILL) when it exceeds --run-timeout; the
// row then has status "timeout" and the statistics of the steps completed so far (decoder_ms from
// the decoder calls only, no cost).
// Progress: one line per run on stderr (updated in place on a terminal). At the end a table of
// mean decoder ms per step and the ratio QP / Kalman is printed to stdout.
// Exit codes: 0 every run ended, 3 some run failed (an error row), 2 bad input, 6 the machine
//             failed (app/ExitCodes.hpp: the CSV could not be written, out of memory).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "TimedRun.hpp"
#include "TimingCsv.hpp"
#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/app/CommandLine.hpp"
#include "mapcomm/app/ExitCodes.hpp"
#include "mapcomm/app/Log.hpp"
#include "mapcomm/io/Files.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

using namespace mapcomm;
using namespace mapcomm::decoder_timing;

namespace {

std::vector<int> parseHorizons(const std::string& text) {
  std::vector<int> horizons;
  for (const std::string& item : splitFields(text, ',')) {
    std::size_t used = 0;
    int h = -1;
    try {
      h = std::stoi(item, &used);
    } catch (const std::exception&) {
    }
    if (h < 0 || used != item.size()) throw std::invalid_argument("--horizons: '" + item + "' is not a horizon >= 0");
    horizons.push_back(h);
  }
  if (horizons.empty()) throw std::invalid_argument("--horizons: give at least one horizon, e.g. 20,40,80");
  return horizons;
}

void printTable(const std::vector<Row>& rows, const std::vector<int>& horizons) {
  std::map<std::pair<int, std::string>, Row> latest;  // the last row of each pair wins
  for (const Row& r : rows) latest[{r.horizon, r.decoder}] = r;
  std::cout << "T^S   kalman_ms/step      qp_ms/step          qp/kalman   kalman_cost   qp_cost   steps(k/qp)\n";
  for (int h : horizons) {
    auto k = latest.find({h, "kalman"});
    auto q = latest.find({h, "qp"});
    auto cell = [](decltype(k) it, decltype(k) end, int digits) {
      if (it == end) return std::string("-");
      return fixed(it->second.meanMs, digits) + (it->second.status == "ok" ? "" : " (" + it->second.status + ")");
    };
    std::cout << std::left << std::setw(6) << h << std::setw(20) << cell(k, latest.end(), 4) << std::setw(20)
              << cell(q, latest.end(), 3);
    // The ratio only for two complete runs (a timed-out run's mean covers its early steps only).
    const bool both = k != latest.end() && q != latest.end() && k->second.status == "ok" && q->second.status == "ok" &&
                      k->second.meanMs > 0.0;
    std::cout << std::setw(12) << (both ? fixed(q->second.meanMs / k->second.meanMs, 1) : "-");
    std::cout << std::setw(14) << (k != latest.end() && k->second.cost ? fixed(*k->second.cost, 4) : "-");
    std::cout << std::setw(10) << (q != latest.end() && q->second.cost ? fixed(*q->second.cost, 4) : "-");
    std::cout << (k != latest.end() ? std::to_string(k->second.steps) : "-") << "/"
              << (q != latest.end() ? std::to_string(q->second.steps) : "-") << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  mapcomm::app::keepFreedMemory();  // as the programs do, for both decoders
  app::setLog("mapcomm-decoder-timing", app::LogLevel::Info);
  CLI::App cli{"mapcomm-decoder-timing: Actor decoder time vs the Sensor horizon T^S, Kalman vs the QP baseline"};
  std::string scenarioFile, horizonsText, outDir, decodersText = "kalman,qp", seedText = "1";
  double runTimeout = 600.0;
  std::vector<std::string> overrides;
  cli.add_option("scenario", scenarioFile, "scenario YAML file (noise-free: the QP decoder ignores noise)")->required();
  cli.add_option("--horizons", horizonsText, "comma-separated Sensor horizons T^S, e.g. 20,40,80")->required();
  cli.add_option("--out", outDir, "folder for decoder_timing.csv")->required();
  cli.add_option("--seed", seedText, "random seed, 0..4294967295 (default 1)");
  cli.add_option("--set", overrides, "override a scenario key, e.g. --set actor.noise_variance=1e-9");
  cli.add_option("--run-timeout", runTimeout, "seconds a single run may take before it is killed (default 600)");
  cli.add_option("--decoders", decodersText, "comma-separated subset of kalman,qp (default kalman,qp)");
  try {
    app::parseCommandLine(cli, argc, argv);
    const std::uint32_t seed = app::parseSeed(seedText);
    if (!(runTimeout > 0.0)) throw std::invalid_argument("--run-timeout must be > 0, got " + formatNumber(runTimeout));
    const std::vector<int> horizons = parseHorizons(horizonsText);
    const std::vector<std::string> decoders = splitFields(decodersText, ',');
    for (const std::string& d : decoders)
      if (d != "kalman" && d != "qp") throw std::invalid_argument("--decoders: '" + d + "' is not kalman or qp");
    io::checkOutputFolder(outDir);
    const std::string csvPath = (std::filesystem::path(outDir) / "decoder_timing.csv").string();
    std::vector<Row> rows = readCsv(csvPath);

    int failures = 0;
    for (int horizon : horizons) {
      for (const std::string& decoder : decoders) {
        const bool done = std::any_of(rows.begin(), rows.end(), [&](const Row& r) {
          return r.horizon == horizon && r.decoder == decoder && (r.status == "ok" || r.status == "timeout");
        });
        if (done) {
          std::cerr << "[T^S=" << horizon << " " << decoder << "] already in " << csvPath << ", skipped\n";
          continue;
        }
        std::vector<std::string> set = overrides;
        set.insert(set.end(), {"sensor.horizon=" + std::to_string(horizon), "decoder=" + decoder});
        const io::LoadedScenario loaded = io::loadScenario(scenarioFile, set);
        if (loaded.scenario.actors.front().noiseVariance > 1e-6 || loaded.scenario.channel.noiseVariance > 1e-6)
          app::logWarn(scenarioFile + " is not noise-free (actor " + formatNumber(loaded.scenario.actors.front().noiseVariance) +
                       ", channel " + formatNumber(loaded.scenario.channel.noiseVariance) + "); the QP decoder ignores noise");
        const std::optional<Row> row = runTimed(loaded, seed, runTimeout);
        if (!row) {
          ++failures;
          continue;
        }
        rows.push_back(*row);
        io::writeFileAtomically(csvPath, csvText(rows));  // after each run: a cut-short series keeps its rows
      }
    }
    std::cout << "mapcomm-decoder-timing: " << scenarioFile << ", seed " << seed << ", results in " << csvPath << "\n";
    printTable(rows, horizons);
    return failures == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    return app::logFailure(e);
  }
}
