# The CI regression suite (docs/ci.md "CI regression check"): every registered exploration planner,
# both vehicle modes, 2 seeds, with short episodes: 60 s of the paper's maze, and the held-short
# L corridor, which Peacock finishes goal_reached, so a goal-reaching regression is caught within
# CI's budget. `bash scripts/test.sh` runs it and compares it with results/baseline.json;
# `bash scripts/refresh_baseline.sh` rewrites that file after an intended change.
name: regression
scenarios: [../../env/scenarios/paper_maze.yaml, ../../env/scenarios/l_corridor.yaml]
planners:
  - name: peacock
  - name: rrt
  - name: rrtstar
  - name: frontier
modes: [kinematic, dynamic]
seeds: 2
# The seeds differ by their start (within 0.5 m and 5 deg), so every planner flies two routes.
start_jitter: {position: 0.5, yaw_deg: 5}
time_limit: 60                # s of episode time (the corridor's own limit is 60 s too)
episode_wall_limit_s: 600     # wall-clock guard per episode process (ASan builds are slow)
