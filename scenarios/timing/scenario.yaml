# Scenario 3 of the paper (Section V-D, "Computational Time Analysis"): the Actor's decoder time
# against the Sensor's horizon T^S, our Kalman decoder vs the predecessor's QP decoder
# (mapcomm-decoder-timing sweeps `sensor.horizon`; U, AS and FI also run with mapcomm-simulate).
#
# Positions are [row, col], 0-based, row 0 = top of the map image. The paper keeps the Actor's
# start and the Sensor's start of its Scenario 2 and fixes the goal at (86,49), 4 rows from the
# target's start (90,49) there; those positions belong to the paper's Earth map, which we do not
# have. Here the Actor starts where it starts in our Scenario 2 (scenarios/earth), the goal is on
# the same north-western side of the map as Scenario 2's target, and the Sensor's start and
# lawnmower were chosen for the 7 x 7 window (see below and scenarios/README.md).
#
# Terrain (epsilon = 0.501): as in Scenario 2, the Actor starts on the southern valley floor and
# the belt of steep ridges at rows ~53-95 lies between it and the north-western valley floor;
# the way round is the passage along the west edge (columns ~1-13, rows ~58-90). The goal is
# further north than Scenario 2's target, in a cleft of the next ridge band (rows ~5-25): from the
# valley floor it is reached only round the east side of that band (via column ~40 up to row 12
# and back west). An Actor that only sees its own 5 x 5 window (U) first goes north-east into the
# dead-end valley inside the belt (to about (57, 64)), comes back to the start (step ~300) and
# then takes the western passage (532 steps, seed 1). An informed Actor takes the western
# passage at once and reaches the valley floor near (26, 29) at step ~130; both AS and FI then
# spend about 100 more steps finding the way into the goal's cleft, which the Sensor does not
# cover (226-228 steps, seed 1). The long informed run is wanted here: abstractions are sent only
# while the Actor runs, so with about 226 steps a sweep of T^S up to 200 adds abstractions at
# every point (with Scenario 2's target start (31, 32) as the goal the informed Actor would stop
# after ~130 steps and the sweep would flatten beyond T^S = 130).
name: timing

map:
  # 128 x 128 Earth map (Jacksboro Fault DEM, see scenarios/maps/README.md), as in Scenario 2.
  file: ../maps/earth_jacksboro_128.png

# The predecessor's 10 abstraction templates for a 7 x 7 window (paper: "a finite set of 10
# abstractions, as illustrated in Figure 6 of [psomiadis2023]"); n_a = 4 bits.
templates: ../templates/sensor7x7-10.txt

actor:
  # Start: as in Scenario 2, easy cell (x = 0.080) on the southern valley floor.
  start: [98, 23]
  # Fixed goal: passable cell (x = 0.385) in the cleft at row 15, column 30, 16 rows north of
  # Scenario 2's target start.
  goal: [15, 30]
  window: [5, 5]          # paper: as in Scenario 2 (5 x 5)
  # Paper: no noise. Our decoder (and the loader) need positive variances, so both noises are
  # tiny instead (standard deviation ~3e-5, far below the 12-bit quantisation step 1/4095).
  noise_variance: 1.0e-9
  goal_moves: false       # paper: the target location is fixed

sensor:
  # The lawnmower: lanes 30 cells long along rows, 7 rows apart (= the window height, so the
  # footprints of neighbouring lanes just touch): west along row 60 from column 34 to 5 (steps
  # 0-29), 7 cells south, east along row 67 to column 34 (steps 36-65), 7 south, west along
  # row 74 (steps 72-101), and so on, one lane further south every 37 steps. The first lane lies
  # on the northern edge of the ridge belt and across the northern end of the western passage, 38
  # rows ahead of the Actor, which gets there at step ~70; the following lanes sweep the
  # passage and the western half of the belt from north to south (rows 57-80, columns 2-37 by
  # step 105), towards the Actor. That is what tells the informed Actor that the straight way
  # north is closed and the western passage is open. (Scenario 2's Sensor start (83, 34) with
  # north-going lanes does not work with a 7 x 7 window: the 7-cell strip it covers inside the
  # belt does not keep the Actor out of the dead-end valley, FI 368 steps vs U 430 with the goal
  # at (31, 32).) The start (x = 0.72) is on a ridge; the drone flies over obstacles.
  # The path stays on the map for sensor.horizon up to 358; at step 358 it would leave the map's
  # bottom edge ([128, 34]), so sweeps must keep T^S <= 358.
  start: [60, 34]
  window: [7, 7]          # paper: 7 x 7 (must equal the codebook's window)
  horizon: 105            # default T^S (as in Scenario 2); swept with --set sensor.horizon=N
  path:
    pattern: lawnmower
    lane_direction: west
    shift_direction: south
    lane_length: 30
    lane_spacing: 7

channel:
  noise_variance: 1.0e-9  # paper: no noise (tiny instead, see actor.noise_variance)
  timeout: 2.0            # two-process (DDS) runs only: how long the Actor waits for a sample

planner:
  epsilon: 0.501          # paper: as in Scenario 2
  a: 0.025                # paper: a = 0.025 (all scenarios)

prior:
  mean: 0.5               # paper: as in Scenario 2, x_0 ~ N(0.5, I)

encoder:
  sigma: 20               # paper: sigma = 20 (all scenarios)
  lambda_per_cell: 0.02   # paper: lambda(theta) = 0.02 k^theta (all scenarios)

bits:
  value: 12               # paper: n_m = 12
  index: 4                # 10 templates need 4 bits (paper: n_a = 4)
