# The paper suite's planners with planning latency (docs/fair_baselines.md "Fair baselines"): the same maze,
# starts and limits as paper.yaml, but each planning cycle costs its planner's measured median
# CPU time on the simulated clock (env/scenarios/paper_maze_latency.yaml), flown on the previous
# reference, so a planner's cost shows in its exploration, not only in a CPU column. Kinematic,
# seeds 0-9. Run: peacock-bench suite run bench/suites/paper_latency.yaml --out
# results/paper_latency -j 2
name: paper_latency
scenarios: [../../env/scenarios/paper_maze_latency.yaml]
planners:
  - name: peacock
  - name: rrt
  - name: rrtstar
  - name: frontier
  - name: mbp
modes: [kinematic]
seeds: 10
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400
episode_wall_limit_s: 900
