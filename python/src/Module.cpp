// mapcomm._core: the extension under the Python package mapcomm (python/mapcomm/__init__.py).
// It binds the core and the file adapters; it computes nothing of its own.
//
// Errors: the core's and the loader's exceptions become Python's with their messages:
// io::FileNotFound -> FileNotFoundError, std::invalid_argument -> ValueError, std::out_of_range ->
// IndexError, anything else -> RuntimeError (pybind11's translation).
#include <pybind11/stl.h>

#include <limits>

#include "Binding.hpp"
#include "mapcomm/core/MapEstimator.hpp"
#include "mapcomm/io/Allocator.hpp"
#include "mapcomm/io/Files.hpp"

namespace mapcomm::python {

ScenarioHandle loadScenarioHandle(const std::string& path, const std::vector<std::string>& overrides) {
  std::shared_ptr<const io::LoadedScenario> loaded;
  {
    py::gil_scoped_release release;
    loaded = std::make_shared<const io::LoadedScenario>(io::loadScenario(path, overrides));
  }
  return ScenarioHandle{std::move(loaded)};
}

py::array_t<std::int64_t> cellArray(const std::vector<Cell>& cells) {
  std::vector<std::int64_t> values;
  values.reserve(2 * cells.size());
  for (const Cell& c : cells) {
    values.push_back(c.row);
    values.push_back(c.col);
  }
  return ownedArray(std::move(values), {static_cast<py::ssize_t>(cells.size()), 2});
}

py::array_t<std::int64_t> cellArray(const GridShape& grid, const std::vector<int>& indices) {
  std::vector<Cell> cells;
  cells.reserve(indices.size());
  for (int j : indices) cells.push_back(grid.cellAt(j));
  return cellArray(cells);
}

py::tuple cellTuple(const Cell& cell) { return py::make_tuple(cell.row, cell.col); }

namespace {

long long integerOf(py::handle value, const std::string& what) {
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(what + " must be an integer, got " + std::string(py::str(py::type::of(value).attr("__name__"))));
  const long long v = PyLong_AsLongLong(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())).ptr());
  if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
  return v;
}

}  // namespace

Cell cellOf(const GridShape& grid, py::handle cell, const std::string& what) {
  Cell c;
  if (PyIndex_Check(cell.ptr()) && !PyBool_Check(cell.ptr())) {
    const long long index = integerOf(cell, what);
    if (index < 0 || index >= grid.cellCount())
      throw py::index_error(what + ": cell index " + std::to_string(index) + " is off the " + std::to_string(grid.rows) +
                            " x " + std::to_string(grid.cols) + " map (0.." + std::to_string(grid.cellCount() - 1) + ")");
    return grid.cellAt(static_cast<int>(index));
  }
  if (!PySequence_Check(cell.ptr()) || py::isinstance<py::str>(cell) || py::len(cell) != 2)
    throw py::type_error(what + " must be [row, col] or a cell index");
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(cell);
  const long long row = integerOf(pair[0], what + "'s row"), col = integerOf(pair[1], what + "'s column");
  if (row < 0 || row >= grid.rows || col < 0 || col >= grid.cols)
    throw py::index_error(what + " [" + std::to_string(row) + ", " + std::to_string(col) + "] is off the " +
                          std::to_string(grid.rows) + " x " + std::to_string(grid.cols) + " map");
  c.row = static_cast<int>(row);
  c.col = static_cast<int>(col);
  return c;
}

int cellIndexOf(const GridShape& grid, py::handle cell, const std::string& what) {
  return grid.index(cellOf(grid, cell, what));
}

Framework frameworkOf(const std::string& name) { return parseFramework(name); }

std::uint32_t seedOf(py::handle seed) {
  const bool integer = PyIndex_Check(seed.ptr()) && !PyBool_Check(seed.ptr());
  if (integer) {
    const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(seed.ptr()));
    const py::int_ max(std::numeric_limits<std::uint32_t>::max());
    if (value >= py::int_(0) && value <= max) return value.cast<std::uint32_t>();
  }
  throw py::value_error("seed must be an integer in 0..4294967295, got " + std::string(py::repr(seed)));
}

DecoderFactory decoderFactoryOf(const Scenario& scenario) {
  if (scenario.decoder != DecoderKind::Qp) return kalmanDecoderFactory(kalmanFactorisation(scenario.decoder));
  throw py::value_error(scenario.sourceFile + ": decoder 'qp' (the Ipopt baseline) is not in the Python module; "
                        "mapcomm-simulate runs it");
}

}  // namespace mapcomm::python

PYBIND11_MODULE(_core, m) {
  using namespace mapcomm::python;
  m.doc() = "mapcomm's core (estimation, encoding, planning, the in-process run) bound for Python";
  // The programs' allocator setting (each main() makes it): without it the step loop's large
  // buffers are mapped and unmapped every step and a Mars AS run takes about twice as long.
  mapcomm::io::keepFreedMemory();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mapcomm::io::FileNotFound& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    }
  });
  bindPieces(m);
  bindRuns(m);
}
