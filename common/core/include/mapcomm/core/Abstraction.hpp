#pragma once
// The abstraction operator A^theta(p): rows of compressed-cell means over a window.
#include <vector>

#include "mapcomm/core/Codebook.hpp"
#include "mapcomm/core/GridMap.hpp"

namespace mapcomm {

/// One row of A^theta: the mean of the listed fine cells (linear map indices, ascending).
struct AbstractionRow {
  std::vector<int> cells;
};

/// Rows of A^theta(centre) for template `theta` of `codebook`, the window centred at `centre`.
/// Fine cells off the map drop out of their compressed cell; a compressed cell with no in-map
/// fine cell is omitted, so the result may have fewer rows than the template's nominal k.
/// Precondition: `centre` is on the map.
std::vector<AbstractionRow> abstractionRows(const GridShape& grid, const Codebook& codebook, int theta,
                                            const Cell& centre);

/// o = A x for the given rows (noise-free compressed values).
std::vector<double> applyRows(const std::vector<AbstractionRow>& rows, const std::vector<double>& x);

}  // namespace mapcomm
