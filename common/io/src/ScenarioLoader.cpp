#include "mapcomm/io/ScenarioLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mapcomm/io/Files.hpp"
#include "mapcomm/io/Fnv1a.hpp"
#include "mapcomm/io/MapImage.hpp"

namespace mapcomm::io {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kKeys = {
    "name",
    "map.file",
    "templates",
    "decoder",
    "actor.start",
    "actor.goal",
    "actor.window",
    "actor.noise_variance",
    "actor.max_steps",
    "actor.goal_moves",
    "sensor.start",
    "sensor.window",
    "sensor.horizon",
    "sensor.path.pattern",
    "sensor.path.lane_direction",
    "sensor.path.shift_direction",
    "sensor.path.lane_length",
    "sensor.path.lane_spacing",
    "channel.noise_variance",
    "channel.timeout",
    "channel.resend",
    "planner.epsilon",
    "planner.a",
    "planner.ties",
    "prior.mean",
    "encoder.sigma",
    "encoder.lambda_per_cell",
    "encoder.max_interval",
    "encoder.message_bits",
    "bits.value",
    "bits.index",
};

bool isKeyOrPrefix(const std::string& key) {
  for (const std::string& k : kKeys)
    if (k == key || k.rfind(key + ".", 0) == 0) return true;
  return false;
}

void checkKeys(const YAML::Node& node, const std::string& prefix, const std::string& file) {
  if (!node.IsMap()) return;
  for (const auto& entry : node) {
    // A sequence or mapping as a key ("? [a, b]") would otherwise escape as yaml-cpp's
    // conversion error, without the file's name.
    if (!entry.first.IsScalar())
      throw std::invalid_argument(file + ": a key " + (prefix.empty() ? "" : "under '" + prefix + "' ") +
                                  "is not a plain name");
    const std::string key = prefix.empty() ? entry.first.as<std::string>() : prefix + "." + entry.first.as<std::string>();
    if (!isKeyOrPrefix(key)) throw std::invalid_argument(file + ": unknown key '" + key + "'");
    const bool leaf = std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end();
    if (!leaf) {
      if (!entry.second.IsMap()) throw std::invalid_argument(file + ": key '" + key + "' must be a mapping");
      checkKeys(entry.second, key, file);
    }
  }
}

// Recursion, not reassignment: assigning yaml-cpp nodes copies content into the tree.
std::optional<YAML::Node> lookupParts(const YAML::Node& node, const std::vector<std::string>& parts, std::size_t i) {
  if (i == parts.size()) return node;
  if (!node.IsMap()) return std::nullopt;
  const YAML::Node child = node[parts[i]];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return lookupParts(child, parts, i + 1);
}

std::optional<YAML::Node> lookup(const YAML::Node& root, const std::string& key) {
  return lookupParts(root, splitFields(key, '.'), 0);
}

void assignParts(YAML::Node node, const std::vector<std::string>& parts, std::size_t i, const YAML::Node& value) {
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  if (!node[parts[i]].IsDefined() || !node[parts[i]].IsMap()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
  assignParts(node[parts[i]], parts, i + 1, value);
}

template <typename T>
T get(const YAML::Node& root, const std::string& key, const T& fallback, const std::string& file, const char* what) {
  const std::optional<YAML::Node> node = lookup(root, key);
  if (!node) return fallback;
  try {
    return node->as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(file + ": " + key + " must be " + what +
                                (node->IsScalar() ? ", got '" + node->Scalar() + "'" : std::string()));
  }
}

std::pair<int, int> getPair(const YAML::Node& root, const std::string& key, std::pair<int, int> fallback,
                            const std::string& file, bool required) {
  const std::optional<YAML::Node> node = lookup(root, key);
  if (!node) {
    if (required) throw std::invalid_argument(file + ": missing key '" + key + "' ([row, col], 0-based)");
    return fallback;
  }
  try {
    if (node->IsSequence() && node->size() == 2) return {(*node)[0].as<int>(), (*node)[1].as<int>()};
  } catch (const YAML::Exception&) {
  }
  throw std::invalid_argument(file + ": " + key + " must be a pair of integers [a, b]");
}

void setOverride(YAML::Node& root, const std::string& assignment, const std::string& file) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("--set '" + assignment + "' must be key=value (e.g. actor.noise_variance=1e-5)");
  const std::string key = assignment.substr(0, equals);
  if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
    throw std::invalid_argument("--set: unknown scenario key '" + key + "' (" + file + ")");
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(equals + 1));
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("--set " + key + ": value is not valid YAML: " + e.what());
  }
  assignParts(root, splitFields(key, '.'), 0, value);
}

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read " + what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string canonical(const Scenario& s) {
  std::ostringstream out;
  out << std::setprecision(17);
  auto cell = [](const Cell& c) { return "[" + std::to_string(c.row) + "," + std::to_string(c.col) + "]"; };
  out << "actor " << cell(s.actor.start) << cell(s.actor.goal) << s.actor.window.rows << "x" << s.actor.window.cols << " "
      << s.actor.noiseVariance << " " << s.actor.maxSteps << " " << s.actor.goalMoves << "\n"
      << "sensor " << cell(s.sensor.start) << s.sensor.window.rows << "x" << s.sensor.window.cols << " " << s.sensor.horizon
      << " " << s.sensor.path.laneDirection << " " << s.sensor.path.shiftDirection << " " << s.sensor.path.laneLength << " "
      << s.sensor.path.laneSpacing << "\n"
      << "channel " << s.channel.noiseVariance << "\n"
      << "planner " << s.planner.epsilon << " " << s.planner.a << " prior " << s.priorMean
      << (s.planner.ties == PlannerTies::CostToGo ? " ties cost-to-go" : "") << "\n"
      << "encoder " << s.encoder.sigma << " " << s.encoder.lambdaPerCell << " bits " << s.bits.value << " " << s.bits.index
      << " decoder " << toString(s.decoder) << " asw " << s.encoder.maxInterval << " " << s.encoder.messageBits << "\n";
  return out.str();
}

}  // namespace

const std::vector<std::string>& scenarioKeys() { return kKeys; }

LoadedScenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const auto loadStart = std::chrono::steady_clock::now();
  if (!fs::exists(path)) throw FileNotFound(path + ": scenario file does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw std::invalid_argument(path + ": a scenario must be a YAML mapping");
  for (const std::string& assignment : overrides) setOverride(root, assignment, path);
  checkKeys(root, "", path);

  Scenario s;
  s.sourceFile = path;
  const fs::path folder = fs::path(path).parent_path();
  auto resolve = [&](const std::string& relative) { return (folder / relative).lexically_normal().string(); };
  s.name = get<std::string>(root, "name", fs::path(path).parent_path().filename().string(), path, "a string");
  const std::string mapFile = get<std::string>(root, "map.file", "", path, "a file path");
  if (mapFile.empty()) throw std::invalid_argument(path + ": missing key 'map.file'");
  s.mapFile = resolve(mapFile);
  const std::string templates = get<std::string>(root, "templates", "", path, "a file path");
  if (templates.empty()) throw std::invalid_argument(path + ": missing key 'templates'");
  s.templatesFile = resolve(templates);
  const std::string decoder = get<std::string>(root, "decoder", toString(s.decoder), path, "'kalman', 'kalman-sparse' or 'qp'");
  try {
    s.decoder = parseDecoderKind(decoder);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": decoder " + e.what());
  }

  auto [ar, ac] = getPair(root, "actor.start", {0, 0}, path, true);
  s.actor.start = Cell{ar, ac};
  auto [gr, gc] = getPair(root, "actor.goal", {0, 0}, path, true);
  s.actor.goal = Cell{gr, gc};
  auto [awr, awc] = getPair(root, "actor.window", {s.actor.window.rows, s.actor.window.cols}, path, false);
  s.actor.window = WindowShape{awr, awc};
  s.actor.noiseVariance = get<double>(root, "actor.noise_variance", s.actor.noiseVariance, path, "a number");
  s.actor.maxSteps = get<int>(root, "actor.max_steps", s.actor.maxSteps, path, "an integer");
  s.actor.goalMoves = get<bool>(root, "actor.goal_moves", s.actor.goalMoves, path, "true or false");

  auto [sr, sc] = getPair(root, "sensor.start", {0, 0}, path, true);
  s.sensor.start = Cell{sr, sc};
  auto [swr, swc] = getPair(root, "sensor.window", {s.sensor.window.rows, s.sensor.window.cols}, path, false);
  s.sensor.window = WindowShape{swr, swc};
  s.sensor.horizon = get<int>(root, "sensor.horizon", s.sensor.horizon, path, "an integer");
  const std::string pattern = get<std::string>(root, "sensor.path.pattern", "lawnmower", path, "a string");
  if (pattern != "lawnmower") throw std::invalid_argument(path + ": sensor.path.pattern must be 'lawnmower', got '" + pattern + "'");
  s.sensor.path.laneDirection = get<std::string>(root, "sensor.path.lane_direction", s.sensor.path.laneDirection, path, "a direction");
  s.sensor.path.shiftDirection = get<std::string>(root, "sensor.path.shift_direction", s.sensor.path.shiftDirection, path, "a direction");
  s.sensor.path.laneLength = get<int>(root, "sensor.path.lane_length", s.sensor.path.laneLength, path, "an integer");
  s.sensor.path.laneSpacing = get<int>(root, "sensor.path.lane_spacing", s.sensor.path.laneSpacing, path, "an integer");

  s.channel.noiseVariance = get<double>(root, "channel.noise_variance", s.channel.noiseVariance, path, "a number");
  s.channel.timeoutSeconds = get<double>(root, "channel.timeout", s.channel.timeoutSeconds, path, "a number (seconds)");
  s.channel.resendSeconds = get<double>(root, "channel.resend", s.channel.resendSeconds, path, "a number (seconds)");
  s.planner.epsilon = get<double>(root, "planner.epsilon", s.planner.epsilon, path, "a number");
  s.planner.a = get<double>(root, "planner.a", s.planner.a, path, "a number");
  const std::string ties = get<std::string>(root, "planner.ties", "dijkstra", path, "'dijkstra' or 'cost-to-go'");
  if (ties != "dijkstra" && ties != "cost-to-go")
    throw std::invalid_argument(path + ": planner.ties must be 'dijkstra' or 'cost-to-go', got '" + ties + "'");
  s.planner.ties = ties == "cost-to-go" ? PlannerTies::CostToGo : PlannerTies::Dijkstra;
  s.priorMean = get<double>(root, "prior.mean", s.priorMean, path, "a number");
  s.encoder.sigma = get<double>(root, "encoder.sigma", s.encoder.sigma, path, "a number (cells)");
  s.encoder.lambdaPerCell = get<double>(root, "encoder.lambda_per_cell", s.encoder.lambdaPerCell, path, "a number");
  s.encoder.maxInterval = get<int>(root, "encoder.max_interval", s.encoder.maxInterval, path, "an integer (steps)");
  s.encoder.messageBits = get<double>(root, "encoder.message_bits", s.encoder.messageBits, path, "a number (bits)");
  s.bits.value = get<int>(root, "bits.value", s.bits.value, path, "an integer");
  s.bits.index = get<int>(root, "bits.index", s.bits.index, path, "an integer");

  GridMap map = loadMapImage(s.mapFile);
  if (!fs::exists(s.templatesFile)) throw FileNotFound(s.templatesFile + ": template codebook file does not exist");
  LoadedScenario loaded{s, std::move(map), Codebook::load(s.templatesFile), 0};
  validateScenario(loaded.scenario, loaded.map, loaded.codebook);

  const auto hashStart = std::chrono::steady_clock::now();
  Fnv1a hash;
  hash.add(canonical(loaded.scenario));
  hash.add(loaded.map.values().data(), loaded.map.values().size() * sizeof(double));
  hash.add(readFile(s.templatesFile, "template codebook"));
  loaded.hash = hash.value;
  const auto end = std::chrono::steady_clock::now();
  loaded.hashMs = std::chrono::duration<double, std::milli>(end - hashStart).count();
  loaded.loadMs = std::chrono::duration<double, std::milli>(end - loadStart).count();
  return loaded;
}

}  // namespace mapcomm::io
