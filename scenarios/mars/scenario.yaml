# Scenario 1 of the paper (Section V-B, "Scenario 1: Mars"): the Actor (rover) drives to a fixed
# goal on a large map, helped by the Sensor (drone) flying a lawnmower path; run with U, AS and FI,
# and at two levels of Actor perception noise (V^A = 1e-3 here; the paper's second table column is
# `--set actor.noise_variance=1e-5`).
#
# Positions are [row, col], 0-based, row 0 = top of the map image. The paper's positions
# (p^A_0 = (25,130), p^A_G = (150,70), p^S_0 = (85,100)) belong to its HiRISE Mars map, which we do
# not have; the positions below were chosen for OUR Mars-analogue map (see scenarios/README.md for
# how, and for the results).
#
# Terrain between start and goal (epsilon = 0.201): the Actor starts near the top edge in the
# gentle terrain east of the Sangre de Cristo block and drives about 140 rows south to a cell just
# north of a field of steep ground around rows 125-150. The straight route (down columns 142-165)
# crosses, at rows ~88-125, two chains of thin steep scarps (cells > 0.201) that run from the
# north-west to the south-east (rows ~89-99 at columns 159-176, and rows ~97-125 at columns 165-214,
# where they end against a large steep block). An Actor that only sees its own 11 x 11 window
# (U) reaches the first chain near (88, 164), slips through it at (94, 165) and then follows the
# corridor between the chains east-south-east until it dead-ends at the block near (109, 208),
# and has to come back (360 steps, seed 1). An Actor that knows the terrain ahead goes down
# columns 146-154 west of both chains and joins columns 160-166 at rows ~105-120 (186-188 steps,
# seed 1).
name: mars

map:
  # 256 x 256 Mars-analogue map (Great Sand Dunes DEM, see scenarios/maps/README.md); the paper
  # uses a 256 x 256 HiRISE Mars map.
  file: ../maps/mars_analogue_great_sand_dunes_256.png

# The paper's 16 abstraction templates for a 15 x 15 window (n_a = 4 bits).
templates: ../templates/sensor15x15-16.txt

actor:
  # Start: easy cell (x = 0.077) 5 rows below the top edge, column 142.
  start: [5, 142]
  # Goal: easy cell (x = 0.125) at row 143, 138 rows south and 22 columns east of the start,
  # beyond both scarp chains and just north-east of the steep ground at rows 126-150,
  # columns 140-160.
  goal: [143, 164]
  window: [11, 11]        # paper: 11 x 11 field of view
  noise_variance: 1.0e-3  # paper: V^A = 1e-3 (first table column); 1e-5 in the second column

sensor:
  # The lawnmower: first lane south along column 150 from row 20 to row 119 (steps 0-99), shift
  # 15 cells east along row 119 (steps 100-114), second lane north along column 165 from row 118
  # to row 54 (steps 115-179). With the 15 x 15 window the two lanes sweep columns 143-172 over
  # rows 13-126: the whole band between the start column and the goal column, including the
  # western ends of both scarp chains and the gap the informed Actor uses. The Sensor starts 15
  # rows south of the Actor and moves south at the Actor's speed on the first lane, so it is
  # always ahead of the Actor: it has seen rows up to 125 by step 98, before the informed Actor
  # reaches the first scarp chain's latitude (row 88, steps ~107-112). The whole path for 180 steps stays on the map (the paper's p^S_0 = (85,100) is for
  # its map).
  start: [20, 150]
  window: [15, 15]        # paper: 15 x 15 (must equal the codebook's window)
  horizon: 180            # paper: T^S = 180
  path:
    pattern: lawnmower
    lane_direction: south
    shift_direction: east
    lane_length: 100
    lane_spacing: 15      # = the window width, so neighbouring lanes' footprints just touch

channel:
  noise_variance: 1.0e-4  # paper: v^S ~ N(0, 1e-4 I)
  timeout: 2.0            # two-process (DDS) runs only: how long the Actor waits for a sample

planner:
  epsilon: 0.201          # paper: epsilon = 0.201
  a: 0.025                # paper: a = 0.025

prior:
  mean: 0.2               # paper: x_0 ~ N(0.2, I) (mean below epsilon)

encoder:
  sigma: 20               # paper: sigma = 20 (path-weight width, cells)
  lambda_per_cell: 0.02   # paper: lambda(theta) = 0.02 k^theta

bits:
  value: 12               # paper: n_m = 12
  index: 4                # paper: n_a = 4 (16 templates)
