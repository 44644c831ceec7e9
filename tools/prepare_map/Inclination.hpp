#pragma once
// The paper's inclination map (Simulations section), standard library only:
//
//   z_j = sum over the 8 neighbours j' of cell j of |y_j - y_j'|     (y = elevation)
//   x_j = (z_j - min z) / (max z - min z)                            (min, max over the map)
//
// Border rule. A map is usually a window of a larger DEM. A cell on the window's edge takes its
// neighbours from the DEM around the window wherever the DEM has them, so the edge of a crop
// shows no artefact (a cell with fewer neighbours would get a systematically smaller z). Only
// neighbours that fall outside the DEM (or on nodata) are dropped; cells on the DEM's own
// border therefore sum over 5 neighbours (3 at a corner), as in the plain formula.
//
// Resampling. A window of width x height DEM pixels can be turned into a map of cols x rows
// cells (cols <= width, rows <= height). Each map cell covers an exact rectangle of
// width / cols by height / rows DEM pixels; its elevation is the area-weighted mean of the DEM
// pixels under that rectangle (a pixel cut by the rectangle counts with the part inside). The
// slope formula is applied to these averaged elevations, on the coarse lattice. The neighbours
// of the map's edge cells are the lattice cells just outside the window; one is used only if its
// whole rectangle lies inside the DEM and holds no nodata pixel. At native resolution (no
// resampling) every rectangle is one DEM pixel, and the map is the plain formula.
//
// Cell spacing: the formula, like the paper's, sums raw differences; it does not divide by the
// distance between cell centres (a DEM's cells are often not square). The normalisation makes the
// elevation unit irrelevant.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace mapcomm::prepare_map {

/// A rectangle of DEM pixels: top-left column and row (0-based, row 0 at the top), size.
struct PixelWindow {
  int col = 0;
  int row = 0;
  int width = 0;
  int height = 0;
  bool operator==(const PixelWindow& o) const {
    return col == o.col && row == o.row && width == o.width && height == o.height;
  }
};

/// A rows x cols grid of doubles, row-major (index = row * cols + col).
struct Grid {
  int rows = 0;
  int cols = 0;
  std::vector<double> values;
  double at(int row, int col) const { return values[static_cast<std::size_t>(row) * cols + col]; }
};

/// Part of a DEM held in memory: the elevations of `region`, a rectangle inside a DEM of
/// demWidth x demHeight pixels. valid[i] false marks a nodata pixel; an empty `valid` means
/// every pixel is valid.
struct DemPatch {
  int demWidth = 0;
  int demHeight = 0;
  PixelWindow region;
  std::vector<double> elevation;  // region.height x region.width, row-major
  std::vector<bool> valid;
};

/// The map is flat: max z = min z, so the normalisation is undefined.
class FlatTerrainError : public std::runtime_error {
 public:
  FlatTerrainError(double z, const std::string& what) : std::runtime_error(what), z_(z) {}
  double z() const { return z_; }

 private:
  double z_;
};

/// z_j for every cell of `elevation`, using the neighbours inside the grid (plain formula).
Grid neighbourDifferenceSums(const Grid& elevation);

/// z_j for the cells of `region` (a rectangle of `elevation`), using every neighbour inside
/// `elevation` whose `usable` flag is set (empty `usable` = all usable). The cells of `region`
/// must be usable themselves (std::invalid_argument otherwise). Result: region.height x
/// region.width.
Grid neighbourDifferenceSums(const Grid& elevation, const std::vector<bool>& usable, const PixelWindow& region);

/// The normalised map and the z range it was normalised with.
struct Normalised {
  Grid map;  // values in [0, 1]
  double minZ = 0.0;
  double maxZ = 0.0;
};

/// x_j = (z_j - min z) / (max z - min z). Throws FlatTerrainError if max z = min z.
Normalised normalise(const Grid& z);

/// The DEM pixels needed to compute a cols x rows map of `window`: the window and one map cell
/// around it, clipped to the DEM. `window` must lie inside the DEM.
PixelWindow requiredRegion(int demWidth, int demHeight, const PixelWindow& window, int cols, int rows);

/// Area-averaged elevations of the lattice of `window` divided into cols x rows cells, extended
/// by one lattice cell on each side: (rows + 2) x (cols + 2) cells, the window's cell [r, c] at
/// [r + 1, c + 1]. usable[i] tells whether lattice cell i lies wholly inside the DEM and the patch
/// and covers no nodata pixel (its elevation is 0 otherwise).
struct Lattice {
  Grid elevation;
  std::vector<bool> usable;
};
Lattice areaAverage(const DemPatch& patch, const PixelWindow& window, int cols, int rows);

/// The whole computation: area averaging (identity at native size), neighbour sums with the
/// border rule above, normalisation. `patch` must cover requiredRegion(...). Throws
/// std::invalid_argument on inconsistent arguments or nodata inside the window, and
/// FlatTerrainError for a flat map.
Normalised inclinationMap(const DemPatch& patch, const PixelWindow& window, int cols, int rows);

}  // namespace mapcomm::prepare_map
