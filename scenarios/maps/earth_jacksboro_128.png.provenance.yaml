# Provenance of earth_jacksboro_128.png, written by mapcomm-prepare-map.
map: "earth_jacksboro_128.png"
map_encoding: "16-bit grayscale PNG, value = pixel / 65535, pixel row r col c = cell [r, c], row 0 at the top"
source:
  file: "jacksboro_fault_dem.tif"
  sha256: "c654c24916f90299811f3cdeded366a1b6f60d4b8f7f669aa9ffed42cac3ec4f"
  driver: "GTiff"
  band: 1
  data_type: "Float32"
  elevation_unit: "m"
  width: 403
  height: 344
window:  # DEM pixels; col, row = top-left, 0-based, row 0 at the top
  col: 24
  row: 48
  width: 128
  height: 128
size:  # map cells
  width: 128
  height: 128
resampling: "none (native resolution)"
formula: "z_j = sum over the 8 neighbours j' of cell j of |y_j - y_j'| (y = elevation); x_j = (z_j - min z) / (max z - min z)"
border: "neighbours outside the window are taken from the surrounding DEM where it has them; neighbours outside the DEM or on nodata are dropped"
min_z: 6  # in the DEM's elevation unit
max_z: 320
created_utc: "2026-12-15T04:11:42Z"
tool: "mapcomm-prepare-map"
tool_version: "0.1.0"
