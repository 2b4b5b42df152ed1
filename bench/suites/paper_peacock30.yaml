# Peacock at its defaults (the tuning protocol's reading, README "Fair baselines") on the paper's
# maze from 30 perturbed starts per mode, for Table 3 beside the paper's row (README
# "Reproduction"). Run: peacock-bench suite run bench/suites/paper_peacock30.yaml --out
# results/paper_peacock30 -j 2 --plots
name: paper_peacock30
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  - name: peacock
modes: [kinematic, dynamic]
seeds: 30
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400
episode_wall_limit_s: 900
