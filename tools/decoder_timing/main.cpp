// mapcomm-decoder-timing: the paper's Section V-C. For each Sensor horizon T^S, runs the
// in-process AS loop once with the Kalman decoder and once with the predecessor's QP decoder
// (common/qp) and records the Actor's decoder time per step, the accumulated cost and the bits.
//
//   mapcomm-decoder-timing SCENARIO --horizons 20,40,80 --out DIR [--seed N] [--set k=v ...]
//                          [--run-timeout SECONDS] [--decoders kalman,qp]
//
// Results: DIR/decoder_timing.csv, one row per (horizon, decoder) run, appended as each run
// ends. Resumable: pairs already in the CSV with status ok or timeout are skipped (delete the row
// to redo one); error rows are retried. Each run executes in a forked child process that the
// parent kills (SIGKILL) when it exceeds --run-timeout; the row then has status "timeout" and the
// statistics of the steps completed so far (decoder_ms from the decoder calls only, no cost).
// Progress: one line per run on stderr (updated in place on a terminal). At the end a table of
// mean decoder ms per step and the ratio QP / Kalman is printed to stdout.
#include <CLI/CLI.hpp>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mapcomm/app/Allocator.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/core/MapEstimator.hpp"
#include "mapcomm/core/RunSummary.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"
#include "mapcomm/qp/QpDecoder.hpp"

using namespace mapcomm;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

const char* kHeader =
    "horizon,decoder,status,steps,mean_decoder_ms,p50_decoder_ms,p99_decoder_ms,accumulated_cost,bits,reached_goal,"
    "seed,wall_seconds";

struct Row {
  int horizon = 0;
  std::string decoder, status;
  int steps = 0;
  double meanMs = 0.0, p50Ms = 0.0, p99Ms = 0.0;
  std::optional<double> cost;
  std::optional<long long> bits;
  std::optional<bool> reachedGoal;
  std::uint64_t seed = 0;
  double wallSeconds = 0.0;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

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

// Rows of an existing CSV; lines that do not parse (e.g. cut by a crash) are ignored.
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
    const std::vector<std::string> f = splitCsv(line);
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

std::vector<int> parseHorizons(const std::string& text) {
  std::vector<int> horizons;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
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

// Forwards to a decoder and reports, after each update(), the time spent in the decoder
// since the previous one (a step's decoder time) as "step <ms>\n" on a pipe.
class ReportingDecoder : public MapDecoder {
 public:
  ReportingDecoder(std::unique_ptr<MapDecoder> inner, int fd) : inner_(std::move(inner)), fd_(fd) {}
  void addDirect(int cell, double value, double variance, int count) override {
    const auto t = Clock::now();
    inner_->addDirect(cell, value, variance, count);
    pendingMs_ += msSince(t);
  }
  void addAverage(const std::vector<int>& cells, double value, double variance) override {
    const auto t = Clock::now();
    inner_->addAverage(cells, value, variance);
    pendingMs_ += msSince(t);
  }
  const std::vector<int>& update() override {
    const auto t = Clock::now();
    const std::vector<int>& changed = inner_->update();
    pendingMs_ += msSince(t);
    char line[64];
    const int n = std::snprintf(line, sizeof line, "step %.6f\n", pendingMs_);
    if (n > 0 && ::write(fd_, line, static_cast<std::size_t>(n)) < 0) {
    }  // the parent may be gone; nothing to do
    pendingMs_ = 0.0;
    return changed;
  }
  double projectedMeanAt(int cell) const override { return inner_->projectedMeanAt(cell); }
  int cellCount() const override { return inner_->cellCount(); }

 private:
  std::unique_ptr<MapDecoder> inner_;
  int fd_;
  double pendingMs_ = 0.0;
};

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The child: one run, results as a "result ..." or "error ..." line on the pipe.
[[noreturn]] void runChild(const io::LoadedScenario& loaded, const std::string& decoder, std::uint64_t seed, int fd) {
  try {
    const DecoderFactory inner = decoder == "qp" ? qpDecoderFactory() : kalmanDecoderFactory();
    const DecoderFactory reporting = [&](const GridShape& grid, double prior) -> std::unique_ptr<MapDecoder> {
      return std::make_unique<ReportingDecoder>(inner(grid, prior), fd);
    };
    const InProcessResult r = runInProcess(loaded.scenario, loaded.map, loaded.codebook, Framework::AbstractionSelection,
                                           seed, reporting);
    std::vector<double> ms;
    for (const StepRecord& s : r.steps) ms.push_back(s.decoderMs);
    const double mean = ms.empty() ? 0.0 : std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    std::ostringstream out;
    out << std::setprecision(12) << "result " << r.summary.steps << ' ' << mean << ' ' << r.summary.decoderMs.p50 << ' '
        << r.summary.decoderMs.p99 << ' ' << r.summary.accumulatedCost << ' ' << r.summary.bitsTotal << ' '
        << (r.summary.reachedGoal ? 1 : 0) << '\n';
    writeAll(fd, out.str());
    ::_exit(0);
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    writeAll(fd, "error " + what + "\n");
    ::_exit(1);
  }
}

struct Progress {
  bool tty = ::isatty(STDERR_FILENO) != 0;
  std::string label;
  void show(const std::string& text, bool final) const {
    if (tty) std::cerr << '\r' << label << ' ' << text << "\033[K";
    else if (final) std::cerr << label << ' ' << text;
    if (final) std::cerr << '\n';
    std::cerr << std::flush;
  }
};

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

// Runs one (horizon, decoder) pair in a child process under the time limit; returns its row,
// or nothing (with a message on stderr) if the child failed.
std::optional<Row> runOne(const io::LoadedScenario& loaded, int horizon, const std::string& decoder, std::uint64_t seed,
                          double timeoutSeconds) {
  Progress progress;
  progress.label = "[T^S=" + std::to_string(horizon) + " " + decoder + "]";
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe() failed");
  std::cout << std::flush;
  std::cerr << std::flush;
  const auto start = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    ::close(fds[0]);
    runChild(loaded, decoder, seed, fds[1]);
  }
  ::close(fds[1]);

  std::vector<double> stepMs;
  std::string buffer, resultLine, errorLine;
  bool timedOut = false, eof = false;
  auto lastShown = Clock::now() - std::chrono::seconds(1);
  while (!eof) {
    const double left = timeoutSeconds - secondsSince(start);
    if (left <= 0.0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(250.0, std::ceil(left * 1000.0))));
    if (ready > 0) {
      char chunk[4096];
      const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
      if (n <= 0) {
        eof = true;
      } else {
        buffer.append(chunk, static_cast<std::size_t>(n));
        std::size_t newline;
        while ((newline = buffer.find('\n')) != std::string::npos) {
          const std::string line = buffer.substr(0, newline);
          buffer.erase(0, newline + 1);
          if (line.rfind("step ", 0) == 0) stepMs.push_back(std::stod(line.substr(5)));
          else if (line.rfind("result ", 0) == 0) resultLine = line.substr(7);
          else if (line.rfind("error ", 0) == 0) errorLine = line.substr(6);
        }
      }
    }
    if (Clock::now() - lastShown > std::chrono::milliseconds(250)) {
      const double mean = stepMs.empty() ? 0.0 : std::accumulate(stepMs.begin(), stepMs.end(), 0.0) / stepMs.size();
      progress.show("step " + std::to_string(stepMs.size()) + ", decoder " + fixed(mean, 3) + " ms/step, " +
                        fixed(secondsSince(start), 1) + " s",
                    false);
      lastShown = Clock::now();
    }
  }
  if (timedOut) ::kill(pid, SIGKILL);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);

  Row row;
  row.horizon = horizon;
  row.decoder = decoder;
  row.seed = seed;
  row.wallSeconds = secondsSince(start);
  if (timedOut) {
    row.status = "timeout";
    row.steps = static_cast<int>(stepMs.size());
    if (!stepMs.empty()) {
      row.meanMs = std::accumulate(stepMs.begin(), stepMs.end(), 0.0) / stepMs.size();
      const Percentiles p = percentiles(stepMs);
      row.p50Ms = p.p50;
      row.p99Ms = p.p99;
    }
    progress.show("TIMED OUT after " + fixed(timeoutSeconds, 0) + " s at step " + std::to_string(row.steps) +
                      " (decoder " + fixed(row.meanMs, 3) + " ms/step so far)",
                  true);
    return row;
  }
  if (resultLine.empty()) {
    std::string why = !errorLine.empty() ? errorLine
                      : WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                            : "exit status " + std::to_string(WEXITSTATUS(status));
    progress.show("FAILED: " + why, true);
    return std::nullopt;
  }
  std::istringstream in(resultLine);
  double cost = 0.0;
  long long bits = 0;
  int reached = 0;
  in >> row.steps >> row.meanMs >> row.p50Ms >> row.p99Ms >> cost >> bits >> reached;
  row.status = "ok";
  row.cost = cost;
  row.bits = bits;
  row.reachedGoal = reached != 0;
  progress.show(std::to_string(row.steps) + " steps, decoder mean " + fixed(row.meanMs, 3) + " ms/step (p50 " +
                    fixed(row.p50Ms, 3) + ", p99 " + fixed(row.p99Ms, 3) + "), cost " + fixed(cost, 4) + ", bits " +
                    std::to_string(bits) + (reached ? "" : ", goal NOT reached") + ", " + fixed(row.wallSeconds, 1) +
                    " s",
                true);
  return row;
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
  CLI::App cli{"mapcomm-decoder-timing: Actor decoder time vs the Sensor horizon T^S, Kalman vs the QP baseline"};
  std::string scenarioFile, horizonsText, outDir, decodersText = "kalman,qp";
  long long seed = 1;
  double runTimeout = 600.0;
  std::vector<std::string> overrides;
  cli.add_option("scenario", scenarioFile, "scenario YAML file (noise-free: the QP decoder ignores noise)")->required();
  cli.add_option("--horizons", horizonsText, "comma-separated Sensor horizons T^S, e.g. 20,40,80")->required();
  cli.add_option("--out", outDir, "folder for decoder_timing.csv")->required();
  cli.add_option("--seed", seed, "random seed, 0..4294967295 (default 1)");
  cli.add_option("--set", overrides, "override a scenario key, e.g. --set actor.noise_variance=1e-9");
  cli.add_option("--run-timeout", runTimeout, "seconds a single run may take before it is killed (default 600)");
  cli.add_option("--decoders", decodersText, "comma-separated subset of kalman,qp (default kalman,qp)");
  CLI11_PARSE(cli, argc, argv);
  try {
    if (seed < 0 || seed > 4294967295LL) throw std::invalid_argument("--seed must be in 0..4294967295");
    if (!(runTimeout > 0.0)) throw std::invalid_argument("--run-timeout must be > 0");
    const std::vector<int> horizons = parseHorizons(horizonsText);
    std::vector<std::string> decoders;
    {
      std::stringstream in(decodersText);
      std::string d;
      while (std::getline(in, d, ',')) {
        if (d != "kalman" && d != "qp") throw std::invalid_argument("--decoders: '" + d + "' is not kalman or qp");
        decoders.push_back(d);
      }
    }
    std::filesystem::create_directories(outDir);
    const std::string csvPath = (std::filesystem::path(outDir) / "decoder_timing.csv").string();
    std::vector<Row> rows = readCsv(csvPath);
    const bool fresh = !std::filesystem::exists(csvPath) || std::filesystem::file_size(csvPath) == 0;
    std::ofstream csv(csvPath, std::ios::app);
    if (!csv) throw std::runtime_error("cannot write " + csvPath);
    if (fresh) csv << kHeader << '\n' << std::flush;

    int failures = 0;
    for (int horizon : horizons) {
      std::vector<std::string> set = overrides;
      set.push_back("sensor.horizon=" + std::to_string(horizon));
      const io::LoadedScenario loaded = io::loadScenario(scenarioFile, set);
      if (loaded.scenario.actor.noiseVariance > 1e-6 || loaded.scenario.channel.noiseVariance > 1e-6)
        std::cerr << "mapcomm-decoder-timing: warning: " << scenarioFile << " is not noise-free (actor "
                  << loaded.scenario.actor.noiseVariance << ", channel " << loaded.scenario.channel.noiseVariance
                  << "); the QP decoder ignores noise\n";
      for (const std::string& decoder : decoders) {
        const bool done = std::any_of(rows.begin(), rows.end(), [&](const Row& r) {
          return r.horizon == horizon && r.decoder == decoder && (r.status == "ok" || r.status == "timeout");
        });
        if (done) {
          std::cerr << "[T^S=" << horizon << " " << decoder << "] already in " << csvPath << ", skipped\n";
          continue;
        }
        const std::optional<Row> row = runOne(loaded, horizon, decoder, static_cast<std::uint64_t>(seed), runTimeout);
        if (!row) {
          ++failures;
          continue;
        }
        csv << csvLine(*row) << '\n' << std::flush;
        rows.push_back(*row);
      }
    }
    std::cout << "mapcomm-decoder-timing: " << scenarioFile << ", seed " << seed << ", results in " << csvPath << "\n";
    printTable(rows, horizons);
    return failures == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "mapcomm-decoder-timing: error: " << e.what() << "\n";
    return 2;
  }
}
