// The lower-level pieces for experiments: a loaded scenario, the codebook and its templates, the
// decoder fed by hand, the quantiser and the bit packing of an abstraction.
#include <pybind11/stl.h>

#include <cmath>
#include <set>

#include "Binding.hpp"
#include "mapcomm/core/Abstraction.hpp"
#include "mapcomm/core/MapEstimator.hpp"
#include "mapcomm/core/PayloadCoding.hpp"
#include "mapcomm/core/Quantizer.hpp"
#include "mapcomm/io/Results.hpp"

namespace mapcomm::python {
namespace {

/// The codebook's window as (rows, cols).
py::tuple windowTuple(const WindowShape& w) { return py::make_tuple(w.rows, w.cols); }

/// Template `theta` as a window-shaped int array: the compressed cell (0..k-1) each window cell
/// belongs to, -1 where the template sends nothing.
py::array_t<std::int64_t> templateLabels(const Codebook& codebook, int theta) {
  if (theta < 0 || theta >= codebook.size())
    throw py::index_error("template " + std::to_string(theta) + " is not in the codebook (0.." +
                          std::to_string(codebook.size() - 1) + ")");
  const WindowShape& w = codebook.window();
  std::vector<std::int64_t> labels(static_cast<std::size_t>(w.cellCount()), -1);
  const CompressionTemplate& t = codebook.at(theta);
  for (std::size_t g = 0; g < t.groups.size(); ++g)
    for (int offset : t.groups[g]) labels[static_cast<std::size_t>(offset)] = static_cast<std::int64_t>(g);
  return ownedArray(std::move(labels), {w.rows, w.cols});
}

void checkTheta(const Codebook& codebook, int theta) {
  if (theta < 0 || theta >= codebook.size())
    throw py::index_error("template " + std::to_string(theta) + " is not in the codebook (0.." +
                          std::to_string(codebook.size() - 1) + ")");
}

BitParams bitParamsOf(int valueBits, int indexBits) {
  if (valueBits < 1 || valueBits > 16) throw py::value_error("value_bits must be in 1..16, got " + std::to_string(valueBits));
  if (indexBits < 0 || indexBits > 16) throw py::value_error("index_bits must be in 0..16, got " + std::to_string(indexBits));
  return BitParams{valueBits, indexBits};
}

std::vector<int> distinctCells(const GridShape& grid, const py::iterable& cells, const std::string& what) {
  std::vector<int> out;
  std::set<int> seen;
  for (py::handle cell : cells) {
    const int j = cellIndexOf(grid, cell, what);
    if (!seen.insert(j).second) throw py::value_error(what + ": cell " + toString(grid.cellAt(j)) + " is given twice");
    out.push_back(j);
  }
  if (out.empty()) throw py::value_error(what + ": no cells");
  return out;
}

void checkMeasurement(double value, double variance) {
  if (!std::isfinite(value)) throw py::value_error("the measured value must be a finite number");
  if (!(variance > 0.0) || !std::isfinite(variance))
    throw py::value_error("the measurement variance must be a positive finite number, got " + formatNumber(variance));
}

/// A map's (rows, cols), both positive; TypeError or ValueError otherwise.
GridShape gridOf(py::handle shape) {
  if (!PySequence_Check(shape.ptr()) || py::isinstance<py::str>(shape) || py::len(shape) != 2)
    throw py::type_error("shape must be (rows, cols)");
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(shape);
  const GridShape grid{pair[0].cast<int>(), pair[1].cast<int>()};
  if (grid.rows < 1 || grid.cols < 1) throw py::value_error("shape must be (rows, cols), both positive");
  return grid;
}

py::list rowsList(const GridShape& grid, const std::vector<AbstractionRow>& rows) {
  py::list out;
  for (const AbstractionRow& row : rows) out.append(cellArray(grid, row.cells));
  return out;
}

}  // namespace

void bindPieces(py::module_& m) {
  m.def("step_columns", [] {
    std::vector<std::string> names;
    for (const io::StepColumn& c : io::stepColumns()) names.push_back(c.name);
    return names;
  }, "steps.csv's column names, in order (the keys of a result's steps).");
  m.def("scenario_keys", &io::scenarioKeys, "The dotted keys a scenario file (and an override) may set.");

  py::class_<Codebook>(m, "Codebook", "The codebook of compression templates (the paper's Theta).")
      .def_static("load", &Codebook::load, py::arg("path"), "Parses a codebook file (format: common/core/.../Codebook.hpp).")
      .def_static("parse", &Codebook::parse, py::arg("text"), py::arg("source") = "<text>")
      .def_property_readonly("window", [](const Codebook& c) { return windowTuple(c.window()); }, "(rows, cols) of the window")
      .def("__len__", &Codebook::size)
      .def_property_readonly("names", [](const Codebook& c) {
        std::vector<std::string> names;
        for (const CompressionTemplate& t : c.templates()) names.push_back(t.name);
        return names;
      }, "the templates' names, in index order")
      .def_property_readonly("full_resolution_index", &Codebook::fullResolutionIndex,
                             "the template that sends every window cell on its own (FI's), or -1")
      .def("compressed_cells", [](const Codebook& c, int theta) { checkTheta(c, theta); return c.at(theta).compressedCellCount(); },
           py::arg("theta"), "k(theta), the template's compressed cells over the whole window")
      .def("labels", &templateLabels, py::arg("theta"),
           "Template theta as a window-shaped int64 array: each window cell's compressed cell (0..k-1), -1 where nothing is sent.")
      .def("rows", [](const Codebook& c, int theta, py::handle centre, py::handle shape) {
        checkTheta(c, theta);
        const GridShape grid = gridOf(shape);
        return rowsList(grid, abstractionRows(grid, c, theta, cellOf(grid, centre, "centre")));
      }, py::arg("theta"), py::arg("centre"), py::arg("shape"),
           "A^theta(centre) on a map of `shape` (rows, cols): one (n, 2) array of [row, col] per compressed cell sent, "
           "clipped at the map's edge (abstractionRows).");

  py::class_<ScenarioHandle>(m, "Scenario", "A loaded, validated scenario (load_scenario); runs made from it share it.")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.loaded->scenario.name; })
      .def_property_readonly("file", [](const ScenarioHandle& h) { return h.loaded->scenario.sourceFile; })
      .def_property_readonly("map_file", [](const ScenarioHandle& h) { return h.loaded->scenario.mapFile; })
      .def_property_readonly("templates_file", [](const ScenarioHandle& h) { return h.loaded->scenario.templatesFile; })
      .def_property_readonly("shape", [](const ScenarioHandle& h) {
        return py::make_tuple(h.loaded->map.shape().rows, h.loaded->map.shape().cols);
      }, "(rows, cols) of the map")
      .def_property_readonly("map", [](py::object self) {
        const ScenarioHandle& h = self.cast<const ScenarioHandle&>();
        const GridMap& map = h.loaded->map;
        // A read-only view of the loaded map (no copy); it keeps the scenario alive.
        py::array_t<double> view({map.shape().rows, map.shape().cols}, map.values().data(), self);
        view.attr("setflags")(py::arg("write") = false);
        return view;
      }, "the true map, rows x cols, values in [0, 1] (1: not traversable); a read-only view")
      .def_property_readonly("codebook", [](const ScenarioHandle& h) -> const Codebook& { return h.loaded->codebook(); },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("hash", [](const ScenarioHandle& h) { return h.loaded->hash; },
                             "the first 64 bits of the SHA-256 of the effective scenario, the map and the codebooks (the session handshake's)")
      .def_property_readonly("prior_mean", [](const ScenarioHandle& h) { return h.loaded->scenario.priorMean; })
      .def_property_readonly("actor_start", [](const ScenarioHandle& h) { return cellTuple(h.loaded->scenario.actors.front().start); })
      .def_property_readonly("actor_goal", [](const ScenarioHandle& h) { return cellTuple(h.loaded->scenario.actors.front().goal); })
      .def_property_readonly("sensor_start", [](const ScenarioHandle& h) { return cellTuple(h.loaded->scenario.sensors.front().start); })
      .def_property_readonly("sensor_horizon", [](const ScenarioHandle& h) { return h.loaded->scenario.sensors.front().horizon; })
      .def_property_readonly("sensor_positions", [](const ScenarioHandle& h) {
        const Scenario& s = h.loaded->scenario;
        return cellArray(lawnmowerPositions(s.sensors.front().start, s.sensors.front().path, s.sensors.front().horizon));
      }, "p^S_0 .. p^S_{T^S-1}, the Sensor's lawnmower path, as an (n, 2) array")
      .def_property_readonly("max_steps", [](const ScenarioHandle& h) { return h.loaded->scenario.maxSteps(h.loaded->map.shape()); })
      .def_property_readonly("value_bits", [](const ScenarioHandle& h) { return h.loaded->scenario.bits.value; }, "n_m")
      .def_property_readonly("index_bits", [](const ScenarioHandle& h) { return h.loaded->scenario.bits.index; }, "n_a")
      .def_property_readonly("actor_noise_variance", [](const ScenarioHandle& h) { return h.loaded->scenario.actors.front().noiseVariance; }, "V^A")
      .def_property_readonly("channel_noise_variance", [](const ScenarioHandle& h) { return h.loaded->scenario.channel.noiseVariance; }, "V^S")
      .def_property_readonly("decoder", [](const ScenarioHandle& h) { return toString(h.loaded->scenario.decoder); })
      .def("__repr__", [](const ScenarioHandle& h) {
        return "<mapcomm.Scenario '" + h.loaded->scenario.name + "' " + std::to_string(h.loaded->map.shape().rows) + " x " +
               std::to_string(h.loaded->map.shape().cols) + " from " + h.loaded->scenario.sourceFile + ">";
      });
  m.def("_load_scenario", &loadScenarioHandle, py::arg("path"), py::arg("overrides"));

  py::class_<MapEstimator>(m, "Decoder",
                           "The exact Kalman map decoder (MapEstimator), fed by hand. Cells are (row, col) or linear "
                           "indices; prior x ~ N(prior_mean 1, I).")
      .def(py::init([](int rows, int cols, double priorMean, const std::string& decoder) {
             if (rows < 1 || cols < 1) throw py::value_error("rows and cols must be positive");
             if (!std::isfinite(priorMean)) throw py::value_error("prior_mean must be a finite number");
             const DecoderKind kind = parseDecoderKind(decoder);
             if (kind == DecoderKind::Qp) throw py::value_error("Decoder is the Kalman decoder: 'kalman' or 'kalman-sparse'");
             return MapEstimator(GridShape{rows, cols}, priorMean, kalmanFactorisation(kind));
           }),
           py::arg("rows"), py::arg("cols"), py::arg("prior_mean") = 0.2, py::arg("decoder") = "kalman")
      .def_property_readonly("shape", [](const MapEstimator& d) { return py::make_tuple(d.grid().rows, d.grid().cols); })
      .def_property_readonly("prior_mean", &MapEstimator::priorMean)
      .def_property_readonly("average_count", &MapEstimator::averageCount, "averages (non-singleton readings) so far")
      .def_property_readonly("touched_cell_count", &MapEstimator::touchedCellCount)
      .def("add_direct", [](MapEstimator& d, py::handle cell, double value, double variance, int count) {
        checkMeasurement(value, variance);
        if (count < 1) throw py::value_error("count must be at least 1, got " + std::to_string(count));
        d.addDirect(cellIndexOf(d.grid(), cell, "cell"), value, variance, count);
      }, py::arg("cell"), py::arg("value"), py::arg("variance"), py::arg("count") = 1,
           "`count` readings of one cell, each `value` with noise variance `variance` (> 0).")
      .def("add_average", [](MapEstimator& d, const py::iterable& cells, double value, double variance) {
        checkMeasurement(value, variance);
        d.addAverage(distinctCells(d.grid(), cells, "cells"), value, variance);
      }, py::arg("cells"), py::arg("value"), py::arg("variance"),
           "One reading of the mean of `cells` (distinct) with noise variance `variance` (> 0).")
      .def("update", [](MapEstimator& d) {
        const std::vector<int>& changed = d.update();
        return cellArray(d.grid(), changed);
      }, "Solves; returns the cells whose projected estimate changed since the last update, as an (n, 2) array.")
      .def("mean", [](MapEstimator& d, py::handle cell) { return d.mean(cellIndexOf(d.grid(), cell, "cell")); },
           py::arg("cell"), "The posterior mean x_hat' at `cell`, unprojected (solves if needed).")
      .def("projected_mean", [](MapEstimator& d) {
        std::vector<double> estimate = d.projectedMean();
        return ownedArray(std::move(estimate), {d.grid().rows, d.grid().cols});
      }, "The estimate projected into [0, 1], rows x cols (calls update(); O(N)).")
      .def("covariance", [](MapEstimator& d, const py::iterable& cells) {
        const std::vector<int> js = distinctCells(d.grid(), cells, "cells");
        const Eigen::MatrixXd block = d.covarianceBlock(js);
        py::array_t<double> out({block.rows(), block.cols()});
        auto view = out.mutable_unchecked<2>();
        for (Eigen::Index a = 0; a < block.rows(); ++a)
          for (Eigen::Index b = 0; b < block.cols(); ++b) view(a, b) = block(a, b);
        return out;
      }, py::arg("cells"), "The posterior covariance block Sigma[cells, cells] (cells distinct).");

  py::class_<Quantizer>(m, "Quantizer", "Uniform quantisation of values on [0, 1] with n_m bits.")
      .def(py::init([](int bits) {
             if (bits < 1 || bits > 16) throw py::value_error("bits must be in 1..16, got " + std::to_string(bits));
             return Quantizer(bits);
           }),
           py::arg("bits"))
      .def_property_readonly("bits", &Quantizer::bits)
      .def_property_readonly("max_code", &Quantizer::maxCode)
      .def("encode", [](const Quantizer& q, double value) {
        if (std::isnan(value)) throw py::value_error("cannot quantise NaN");
        return q.encode(value);
      }, py::arg("value"), "Clamps to [0, 1] and rounds to the nearest of 2^bits levels.")
      .def("decode", [](const Quantizer& q, std::uint32_t code) {
        if (code > q.maxCode()) throw py::value_error("code " + std::to_string(code) + " exceeds " + std::to_string(q.maxCode()));
        return q.decode(code);
      }, py::arg("code"))
      .def_property_readonly("variance", &Quantizer::variance, "the rounding error's variance, step^2 / 12");

  m.def("encode_payload", [](int theta, const std::vector<std::uint32_t>& codes, const std::string& framework, int valueBits,
                             int indexBits, int interval) {
    const Framework f = frameworkOf(framework);
    const BitParams bits = bitParamsOf(valueBits, indexBits);
    if (f == Framework::Uninformed) throw py::value_error("the u framework sends no abstraction");
    if (sendsTemplateIndex(f) && (theta < 0 || (indexBits < 31 && theta >= (1 << indexBits))))
      throw py::value_error("theta " + std::to_string(theta) + " does not fit in index_bits = " + std::to_string(indexBits));
    if (interval < 1) throw py::value_error("interval must be at least 1, got " + std::to_string(interval));
    if (f != Framework::WireAware && interval != 1) throw py::value_error("only asw sends an interval");
    for (std::uint32_t code : codes)
      if (code >= (1u << valueBits))
        throw py::value_error("code " + std::to_string(code) + " does not fit in value_bits = " + std::to_string(valueBits));
    const std::vector<std::uint8_t> payload = encodePayload(theta, codes, f, bits, interval);
    return py::bytes(reinterpret_cast<const char*>(payload.data()), payload.size());
  }, py::arg("theta"), py::arg("codes"), py::arg("framework"), py::arg("value_bits"), py::arg("index_bits"),
        py::arg("interval") = 1,
        "The abstraction payload on the wire (docs/protocol.md): [gamma(interval) in asw] [theta in index_bits, not in fi] "
        "codes in value_bits each, MSB first, zero-padded to whole bytes.");
  m.def("decode_abstraction", [](const py::bytes& payload, py::handle sensorPosition, py::handle shape, const Codebook& codebook,
                                 const std::string& framework, int valueBits, int indexBits) {
    const Framework f = frameworkOf(framework);
    const BitParams bits = bitParamsOf(valueBits, indexBits);
    const GridShape grid = gridOf(shape);
    const std::string text = payload;
    AbstractionPacket packet;
    packet.payload.assign(text.begin(), text.end());
    DecodedAbstraction out;
    if (auto rejection = decodeAbstraction(packet, cellOf(grid, sensorPosition, "sensor_position"), grid, codebook, f, bits, out))
      throw py::value_error("abstraction rejected: " + rejection->reason);
    py::dict d;
    d["theta"] = out.theta;
    d["interval"] = out.interval;
    d["codes"] = out.codes;
    d["bits"] = out.bits;
    d["rows"] = rowsList(grid, out.rows);
    return d;
  }, py::arg("payload"), py::arg("sensor_position"), py::arg("shape"), py::arg("codebook"), py::arg("framework"),
        py::arg("value_bits"), py::arg("index_bits"),
        "Decodes a payload as the Actor does (decodeAbstraction): theta, interval, codes, bits (n_t) and the rows of "
        "A^theta at the Sensor position. ValueError with the Actor's reason if it would reject it.");
}

}  // namespace mapcomm::python
