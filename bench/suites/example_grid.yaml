# A small example of every suite key (docs/suites.md "Suites"): Peacock's speed as a grid, two seeds.
name: example_grid
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  - name: peacock
    label: peacock-speed
    params: {speed: [3, 5], period: 1.0}   # a list is a grid axis: speed=3, speed=5
modes: [kinematic]
seeds: [0, 1]                 # or a count: 10 means seeds 0..9
start_jitter: {position: 0.5, yaw_deg: 5}
camera_noise: 0.0             # m, depth noise standard deviation
time_limit: 60                # s of episode time
episode_wall_limit_s: 300     # s of wall-clock time per episode process
