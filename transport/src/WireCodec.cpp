#include "mapcomm/transport/WireCodec.hpp"

#include <stdexcept>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "mapcommPubSubTypes.h"

namespace mapcomm::transport {
namespace {

// Two-bit move codes (see idl/mapcomm.idl).
constexpr std::uint8_t kUp = 0;     // row - 1
constexpr std::uint8_t kDown = 1;   // row + 1
constexpr std::uint8_t kLeft = 2;   // col - 1
constexpr std::uint8_t kRight = 3;  // col + 1

// Bytes holding `moves` two-bit moves: ceil(2 * moves / 8).
std::size_t moveBytes(std::size_t moves) { return (moves + 3) / 4; }

// Bit position of move i inside its byte, MSB first: moves 0..3 at bits 7-6, 5-4, 3-2, 1-0.
unsigned moveShift(std::size_t i) { return 6u - 2u * static_cast<unsigned>(i % 4); }

std::uint16_t wireCoordinate(int value, const char* what) {
  if (value < 0 || value > kMaxWireCoordinate) {
    throw std::invalid_argument(std::string(what) + " " + std::to_string(value) + " does not fit the wire range 0.." +
                                std::to_string(kMaxWireCoordinate));
  }
  return static_cast<std::uint16_t>(value);
}

std::string offMap(const char* what, const Cell& cell, const GridShape& grid) {
  return std::string(what) + " " + toString(cell) + " is off the " + std::to_string(grid.rows) + " x " +
         std::to_string(grid.cols) + " map";
}

template <typename PubSubType, typename Sample>
std::size_t cdrSize(const Sample& sample) {
  PubSubType type;
  // The generated API takes void*; serialize() only reads the sample.
  void* data = const_cast<Sample*>(&sample);
  // The exact size of this sample (not the type's maximum, which assumes 100 elements per
  // unbounded sequence), plus the encapsulation header.
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    throw std::runtime_error(std::string("CDR serialization of a ") + type.getName() + " sample failed");
  }
  return payload.length;
}

}  // namespace

// ---- Abstraction ------------------------------------------------------------------------------

msg::Abstraction toWire(const AbstractionPacket& packet) {
  msg::Abstraction sample;
  sample.step(packet.step);
  sample.sensor_row(wireCoordinate(packet.sensorPosition.row, "sensor row"));
  sample.sensor_col(wireCoordinate(packet.sensorPosition.col, "sensor column"));
  sample.payload(packet.payload);
  return sample;
}

std::optional<std::string> fromWire(const msg::Abstraction& sample, AbstractionPacket& out,
                                    const std::optional<GridShape>& grid) {
  out.step = sample.step();
  out.sensorPosition = Cell{sample.sensor_row(), sample.sensor_col()};
  out.payload = sample.payload();
  if (grid && !grid->contains(out.sensorPosition)) {
    return "abstraction step " + std::to_string(out.step) + ": " + offMap("sensor position", out.sensorPosition, *grid);
  }
  return std::nullopt;
}

// ---- Plan -------------------------------------------------------------------------------------

msg::Plan toWire(const PlanPacket& packet) {
  msg::Plan sample;
  sample.step(packet.step);
  sample.actor_row(wireCoordinate(packet.actorPosition.row, "actor row"));
  sample.actor_col(wireCoordinate(packet.actorPosition.col, "actor column"));
  sample.finished(packet.finished);
  sample.applied_steps(packet.appliedSteps);

  const std::vector<Cell>& path = packet.path;
  if (path.size() > kMaxPathCells) {
    throw std::invalid_argument("plan path has " + std::to_string(path.size()) + " cells, the wire carries at most " +
                                std::to_string(kMaxPathCells));
  }
  if (!path.empty() && path.front() != packet.actorPosition) {
    throw std::invalid_argument("plan path starts at " + toString(path.front()) + ", not at the actor position " +
                                toString(packet.actorPosition));
  }
  const std::size_t moves = path.empty() ? 0 : path.size() - 1;
  std::vector<std::uint8_t> bytes(moveBytes(moves), 0);
  for (std::size_t i = 0; i < moves; ++i) {
    const int dr = path[i + 1].row - path[i].row;
    const int dc = path[i + 1].col - path[i].col;
    std::uint8_t code;
    if (dr == -1 && dc == 0) {
      code = kUp;
    } else if (dr == 1 && dc == 0) {
      code = kDown;
    } else if (dr == 0 && dc == -1) {
      code = kLeft;
    } else if (dr == 0 && dc == 1) {
      code = kRight;
    } else {
      throw std::invalid_argument("plan path is not 4-connected: cell " + std::to_string(i + 1) + " " +
                                  toString(path[i + 1]) + " does not neighbour " + toString(path[i]));
    }
    bytes[i / 4] |= static_cast<std::uint8_t>(code << moveShift(i));
  }
  sample.path_length(static_cast<std::uint16_t>(path.size()));
  sample.path_moves(std::move(bytes));
  return sample;
}

std::optional<std::string> fromWire(const msg::Plan& sample, const GridShape& grid, PlanPacket& out) {
  const std::string where = "plan step " + std::to_string(sample.step()) + ": ";
  out.step = sample.step();
  out.actorPosition = Cell{sample.actor_row(), sample.actor_col()};
  out.finished = sample.finished();
  out.appliedSteps = sample.applied_steps();
  out.path.clear();

  if (!grid.contains(out.actorPosition)) {
    return where + offMap("actor position", out.actorPosition, grid);
  }
  const std::size_t cells = sample.path_length();
  const std::size_t moves = cells == 0 ? 0 : cells - 1;
  const std::vector<std::uint8_t>& bytes = sample.path_moves();
  if (bytes.size() != moveBytes(moves)) {
    return where + "path_length " + std::to_string(cells) + " needs " + std::to_string(moveBytes(moves)) +
           " path_moves bytes, got " + std::to_string(bytes.size());
  }
  if (moves % 4 != 0) {
    // The unused low bits of the last byte must be zero (zero-padded encoding).
    const std::uint8_t usedMask = static_cast<std::uint8_t>(0xFFu << (2 * (4 - moves % 4)));
    if ((bytes.back() & static_cast<std::uint8_t>(~usedMask)) != 0) {
      return where + "non-zero padding bits after the last move";
    }
  }
  if (cells == 0) {
    return std::nullopt;
  }
  out.path.reserve(cells);
  Cell cell = out.actorPosition;
  out.path.push_back(cell);
  for (std::size_t i = 0; i < moves; ++i) {
    switch ((bytes[i / 4] >> moveShift(i)) & 0x3u) {
      case kUp: --cell.row; break;
      case kDown: ++cell.row; break;
      case kLeft: --cell.col; break;
      default: ++cell.col; break;  // kRight
    }
    if (!grid.contains(cell)) {
      return where + offMap(("path cell " + std::to_string(i + 1)).c_str(), cell, grid);
    }
    out.path.push_back(cell);
  }
  return std::nullopt;
}

// ---- Hello ------------------------------------------------------------------------------------

msg::Hello toWire(const HelloInfo& hello) {
  msg::Hello sample;
  sample.role(hello.role);
  sample.scenario_name(hello.scenarioName);
  sample.scenario_hash(hello.scenarioHash);
  sample.framework(hello.framework);
  sample.seed(hello.seed);
  sample.session_nonce(hello.sessionNonce);
  return sample;
}

std::optional<std::string> fromWire(const msg::Hello& sample, HelloInfo& out) {
  out.role = sample.role();
  out.scenarioName = sample.scenario_name();
  out.scenarioHash = sample.scenario_hash();
  out.framework = sample.framework();
  out.seed = sample.seed();
  out.sessionNonce = sample.session_nonce();
  if (out.role != "actor" && out.role != "sensor" && out.role != "test") {
    return "hello: unknown role '" + out.role + "' (expected actor, sensor or test)";
  }
  return std::nullopt;
}

// ---- Sizes ------------------------------------------------------------------------------------

std::size_t serializedSize(const msg::Abstraction& sample) { return cdrSize<msg::AbstractionPubSubType>(sample); }
std::size_t serializedSize(const msg::Plan& sample) { return cdrSize<msg::PlanPubSubType>(sample); }
std::size_t serializedSize(const msg::Hello& sample) { return cdrSize<msg::HelloPubSubType>(sample); }

}  // namespace mapcomm::transport
