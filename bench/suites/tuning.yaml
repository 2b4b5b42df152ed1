# The tuning protocol (docs/fair_baselines.md "Fair baselines", issue 23): every planner's free parameters get
# the same budget (a 2 x 2 grid = 4 points, on the project's own four worlds, kinematic, 2 seeds:
# 32 episodes each), never the paper maze we report. `suite report` ranks each entry's grid
# points per world by success rate, median coverage and median volume at the reference time, and
# tuning.md marks the point with the lowest rank sum; the defaults are set from it. Run:
#   peacock-bench suite run bench/suites/tuning.yaml --out results/tuning -j 2
# Axes: the two parameters of each planner that its reference leaves to the user and that our
# scenario rescaled; the rest keep their reference's values.
name: tuning
scenarios:
  - ../../env/scenarios/l_corridor.yaml
  - ../../env/scenarios/tree_field.yaml
  - ../../env/scenarios/open_field.yaml
  - ../../env/scenarios/narrow_corridor.yaml
planners:
  - name: peacock  # the paper's open points: its 5 m/s nominal or not, and T (docs/paper_fidelity.md)
    params: {speed: [5.0, 4.0], period: [1.0, 1.5]}
  - name: rrt      # NBVP's edge length and its discount per edge (docs/planners/rrt.md "RRT and RRT*")
    params: {extension_range: [3.0, 2.0], lambda_per_extension: [0.5, 0.25]}
  - name: frontier # FUEL's direction-change weight and its replanning period
    params: {w_dir: [1.5, 0.75], replan_period: [1.5, 3.0]}
  - name: mbp      # mbplanner's executed length and its global-planner trigger
    params: {max_traverse_length: [10.0, 5.0], global_trigger_cycles: [3, 6]}
modes: [kinematic]
seeds: 2
start_jitter: {position: 0.5, yaw_deg: 5}
episode_wall_limit_s: 900
