# Provenance of mars_analogue_great_sand_dunes_256.png, written by mapcomm-prepare-map.
map: "mars_analogue_great_sand_dunes_256.png"
map_encoding: "16-bit grayscale PNG, value = pixel / 65535, pixel row r col c = cell [r, c], row 0 at the top"
source:
  file: "great_sand_dunes_dem.tif"
  sha256: "b92317a55ab2d83753cb99c5c46e285892c740053fa012894052ea033a26cf98"
  driver: "GTiff"
  band: 1
  data_type: "Float32"
  elevation_unit: "m"
  width: 512
  height: 512
window:  # DEM pixels; col, row = top-left, 0-based, row 0 at the top
  col: 0
  row: 0
  width: 512
  height: 512
size:  # map cells
  width: 256
  height: 256
resampling: "area average: each map cell's elevation is the area-weighted mean of the DEM pixels under its rectangle, before the slope formula"
formula: "z_j = sum over the 8 neighbours j' of cell j of |y_j - y_j'| (y = elevation); x_j = (z_j - min z) / (max z - min z)"
border: "neighbours outside the window are taken from the surrounding DEM where it has them; neighbours outside the DEM or on nodata are dropped"
min_z: 0  # in the DEM's elevation unit
max_z: 1098.96936
created_utc: "2026-12-15T04:11:42Z"
tool: "mapcomm-prepare-map"
tool_version: "0.1.0"
