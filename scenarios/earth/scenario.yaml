# Scenario 2 of the paper (Section V-C, "Scenario 2: Earth (Moving Target)"): the Actor (rover)
# has to reach a target that moves on a random walk (one move to a random traversable 4-neighbour
# on every even step) and whose position it always knows; the paper averages 100 seeded runs of U,
# AS and FI (`--seed 1` ... `--seed 100`; the seed drives the target's walk and the noises).
#
# Positions are [row, col], 0-based, row 0 = top of the map image. The paper's positions
# (p^A_0 = (12,57), p^A_G(0) = (90,49), p^S_0 = (46,62)) belong to its Earth map, which we do not
# have; the positions below were chosen for OUR Earth map (see scenarios/README.md for how, and
# for the results).
#
# Terrain (epsilon = 0.501; about half the map is steeper): the Actor starts on the floor of the
# southern valley (the dark valley that runs in from the west edge below the middle of the map);
# the target starts 67 rows to the north on the broad north-western valley floor. Between them a
# belt of steep ridges (cells > 0.501) crosses the map at rows ~53-95. The straight route north
# leads into the belt: an Actor that only sees its own 5 x 5 window (U) goes north-east into a
# valley inside the belt (rows ~57-95, columns ~30-64), follows it up to its closed end near
# (58, 63), comes all the way back to the start (step ~230) and only then takes the way round
# (370 steps, seed 1). That way round is a passage along the west edge of the map (columns ~1-13,
# rows ~58-90) out of the belt onto the north-western valley floor; an Actor that knows the belt
# is closed takes it at once (126-150 steps, seeds 1-3).
name: earth

map:
  # 128 x 128 Earth map (Jacksboro Fault DEM, see scenarios/maps/README.md); the paper's Earth map
  # is also 128 x 128.
  file: ../maps/earth_jacksboro_128.png

# As in Scenario 1: the paper's 16 abstraction templates for a 15 x 15 window (n_a = 4 bits).
templates: ../templates/sensor15x15-16.txt

actor:
  # Start: easy cell (x = 0.080) on the southern valley floor, row 98, column 23.
  start: [98, 23]
  # The target's start: easy cell (x = 0.223) on the north-western valley floor, 67 rows north
  # and 9 columns east of the Actor, north of the ridge belt. It then walks at random over
  # traversable cells (in seeds 1-3 it stays within rows 24-38, columns 21-41 until AS or FI
  # catch it; it has longer to wander in the U runs).
  goal: [31, 32]
  window: [5, 5]          # paper: 5 x 5 field of view
  noise_variance: 1.0e-6  # paper: v^A ~ N(0, 1e-6 I)
  goal_moves: true        # paper: the target moves on every even step

sensor:
  # The lawnmower: first lane north along column 34 from row 83 to row 32 (steps 0-51), shift
  # 15 cells west along row 32 (steps 52-66), second lane south along column 19 from row 33 to
  # row 70 (steps 67-104). With the 15 x 15 window it sweeps columns 12-41 over rows ~25-90: the
  # ridge belt between the Actor and the target, including the mouth of the dead-end valley
  # (columns 30-41) and the ridges north of the start that close the straight route. It starts
  # 15 rows north of the Actor and flies north at the Actor's speed on the first lane, so it is
  # ahead of the Actor and shows the belt before the Actor has to choose between the dead-end
  # valley and the western passage. The start (x = 0.56) is on a ridge; the drone flies over
  # obstacles. The whole path for 105 steps stays on the map.
  start: [83, 34]
  window: [15, 15]        # paper: as in Scenario 1 (15 x 15, 16 templates)
  horizon: 105            # paper: T^S = 105
  path:
    pattern: lawnmower
    lane_direction: north
    shift_direction: west
    lane_length: 52
    lane_spacing: 15      # = the window width, so neighbouring lanes' footprints just touch

channel:
  noise_variance: 1.0e-5  # paper: v^S ~ N(0, 1e-5 I)
  timeout: 2.0            # two-process (DDS) runs only: how long the Actor waits for a sample

planner:
  epsilon: 0.501          # paper: epsilon = 0.501
  a: 0.025                # paper: a = 0.025 (Section V, all scenarios)

prior:
  mean: 0.5               # paper: x_0 ~ N(0.5, I)

encoder:
  sigma: 20               # paper: sigma = 20 (all scenarios)
  lambda_per_cell: 0.02   # paper: lambda(theta) = 0.02 k^theta (all scenarios)

bits:
  value: 12               # paper: n_m = 12
  index: 4                # paper: n_a = 4 (16 templates)
