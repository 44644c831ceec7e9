#include "TimedRun.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>
#include <vector>

#include "StepTimingDecoder.hpp"
#include "mapcomm/app/DecoderChoice.hpp"
#include "mapcomm/core/InProcessRun.hpp"
#include "mapcomm/core/RunSummary.hpp"

namespace mapcomm::decoder_timing {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double mean(const std::vector<double>& values) {
  return values.empty() ? 0.0 : std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// The child: one run, results as a "result ..." or "error ..." line on the pipe.
[[noreturn]] void runChild(const io::LoadedScenario& loaded, std::uint64_t seed, int fd) {
  try {
    const DecoderFactory inner = app::decoderFactoryFor(loaded.scenario);
    const DecoderFactory reporting = [&](const GridShape& grid, double prior) -> std::unique_ptr<MapDecoder> {
      return std::make_unique<StepTimingDecoder>(inner(grid, prior), fd);
    };
    const InProcessResult r = runInProcess(loaded.scenario, loaded.map, loaded.codebook(), Framework::AbstractionSelection,
                                           seed, reporting);
    std::vector<double> ms;
    for (const StepRecord& s : r.steps) ms.push_back(s.decoderMs);
    std::ostringstream out;
    out << std::setprecision(12) << "result " << r.summary.steps << ' ' << mean(ms) << ' ' << r.summary.decoderMs.p50
        << ' ' << r.summary.decoderMs.p99 << ' ' << r.summary.accumulatedCost << ' ' << r.summary.bitsTotal << ' '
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

}  // namespace

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::optional<Row> runTimed(const io::LoadedScenario& loaded, std::uint64_t seed, double timeoutSeconds) {
  const int horizon = loaded.scenario.sensors.front().horizon;
  const std::string decoder = toString(loaded.scenario.decoder);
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
    runChild(loaded, seed, fds[1]);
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
      progress.show("step " + std::to_string(stepMs.size()) + ", decoder " + fixed(mean(stepMs), 3) + " ms/step, " +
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
      row.meanMs = mean(stepMs);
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

}  // namespace mapcomm::decoder_timing
