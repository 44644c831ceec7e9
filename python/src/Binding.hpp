#pragma once
// What the files of the Python module share: the scenario as Python holds it, and the
// conversions between core types and Python values (cells, numpy arrays, frameworks).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mapcomm/core/GridMap.hpp"
#include "mapcomm/core/MapDecoder.hpp"
#include "mapcomm/core/Scenario.hpp"
#include "mapcomm/io/ScenarioLoader.hpp"

namespace mapcomm::python {

namespace py = pybind11;

/// mapcomm.Scenario: a loaded scenario, shared read-only by every run made from it (runs in
/// several threads read it at once; nothing writes it after loading).
struct ScenarioHandle {
  std::shared_ptr<const io::LoadedScenario> loaded;
};

/// Loads `path` with `overrides` ("key=value", as --set) with the GIL released.
ScenarioHandle loadScenarioHandle(const std::string& path, const std::vector<std::string>& overrides);

/// `values` moved into a numpy array that owns them: no copy. `shape`'s product is values.size().
template <class T>
py::array_t<T> ownedArray(std::vector<T>&& values, const std::vector<py::ssize_t>& shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free);
}

/// Cells as an (n, 2) int64 array of [row, col].
py::array_t<std::int64_t> cellArray(const std::vector<Cell>& cells);
/// Linear indices of `grid` as an (n, 2) int64 array of [row, col].
py::array_t<std::int64_t> cellArray(const GridShape& grid, const std::vector<int>& indices);
/// (row, col).
py::tuple cellTuple(const Cell& cell);
/// A cell given as (row, col) or as a linear index (row * cols + col); `what` names it in the
/// errors: TypeError for another kind of value, IndexError for a cell off `grid`.
Cell cellOf(const GridShape& grid, py::handle cell, const std::string& what);
int cellIndexOf(const GridShape& grid, py::handle cell, const std::string& what);

/// The framework named "u", "as", "fi" or "asw" (parseFramework: ValueError naming the choices).
Framework frameworkOf(const std::string& name);
/// The seed as the programs take it (0..4294967295); ValueError otherwise.
std::uint32_t seedOf(py::handle seed);
/// The Actor's decoder that the scenario's `decoder` key names, as mapcomm-simulate builds it
/// (app::decoderFactoryFor) for the Kalman ones; 'qp' is not in the module (ValueError).
DecoderFactory decoderFactoryOf(const Scenario& scenario);

void bindPieces(py::module_& m);
void bindRuns(py::module_& m);

}  // namespace mapcomm::python
