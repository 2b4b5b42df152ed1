# rrt (NBVP) and rrtstar (mav_active_3d_planning's RRT*) on the paper's maze from the first 10
# of paper.yaml's perturbed starts (the same scenario, jitter and seeds, so their episodes pair
# with paper.yaml's by seed). Fewer seeds because they cost 78 and 223 ms of CPU per planning
# cycle: 30 seeds would add about 75 minutes with -j 2 on a 2-core machine (docs/reproduction.md).
# Run: peacock-bench suite run bench/suites/paper_rrt.yaml --out results/paper_rrt -j 2 --plots
name: paper_rrt
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  - name: rrt
  - name: rrtstar  # mav_active_3d_planning's RRT*: value rewiring, the best of 4 yaws
modes: [kinematic, dynamic]
seeds: 10
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400
episode_wall_limit_s: 900
