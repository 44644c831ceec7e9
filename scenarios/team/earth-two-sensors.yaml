# Scenario 2 of the paper (scenarios/earth/: the Earth map, a moving target) with a second
# drone: for the team table of docs/results/team.md (scripts/team-results), Earth with 1 and
# 2 Sensors over 100 seeds.
name: earth-two-sensors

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

sensors:
  # Scenario 2's drone (scenarios/earth/scenario.yaml).
  - id: drone-0
    start: [83, 34]
    window: [15, 15]
    horizon: 105
    path: {pattern: lawnmower, lane_direction: north, shift_direction: west, lane_length: 52, lane_spacing: 15}
  # A second drone west of the first, over the rover's start: north along column 8 from row 98
  # to row 47, 15 cells east, then south along column 23.
  - id: drone-1
    start: [98, 8]
    window: [15, 15]
    horizon: 105
    path: {pattern: lawnmower, lane_direction: north, shift_direction: east, lane_length: 52, lane_spacing: 15}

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
