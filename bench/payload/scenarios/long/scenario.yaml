# A longer loopback run for the payload benchmark (bench/payload/run-payload-bench --scenario
# bench/payload/scenarios/long/scenario.yaml): 250 abstractions per framework on the shipped
# Mars-analogue map, so that the per-message figures are dominated by the lock-step loop rather
# than by discovery at start-up. Not the paper's Mars scenario (scenarios/mars/scenario.yaml):
# start, goal, path and horizon here are only chosen to give a long run.
name: payload-long
map: {file: ../../../../scenarios/maps/mars_analogue_great_sand_dunes_256.png}
templates: ../../../../scenarios/templates/sensor15x15-16.txt
actor: {start: [128, 10], goal: [128, 245], window: [5, 5], noise_variance: 1.0e-3}
sensor:
  start: [8, 8]
  window: [15, 15]
  horizon: 250
  path: {pattern: lawnmower, lane_direction: east, shift_direction: south, lane_length: 240, lane_spacing: 15}
channel: {noise_variance: 1.0e-4, timeout: 2.0}
planner: {epsilon: 0.201, a: 0.025}
prior: {mean: 0.2}
encoder: {sigma: 20, lambda_per_cell: 0.02}
bits: {value: 12, index: 4}
