# The paper suite (bench/suites/paper.yaml) at 3 seeds instead of 10: every exploration planner
# on the maze, both modes, the same perturbed starts: 42 episodes instead of 140, so it runs in
# minutes. results/paper_quick/ is its committed output; paper.yaml is the full reproduction.
name: paper_quick
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  # Peacock as the README documents it, and three other readings (literal is
  # literalAlgorithm1Params(), as in scripts/reproduce.sh).
  - name: peacock
    label: peacock
  - name: peacock
    label: peacock-no-limit-checks  # the paper's unfiltered bunch: neither speed nor acceleration
    params: {acceleration_check: false, speed_check: false, speed: 5.0, period: 1.0}
  - name: peacock
    label: peacock-literal  # the paper's literal Algorithm 1 (safety ball, flight volume on)
    params:
      speed: 5.0
      period: 1.0
      unknown_first_step_blocks: false
      unknown_in_safety_ball_blocks: false
      stopping_path_check: false
      acceleration_check: false
      speed_check: false
      recovery_stop_first: false
      recovery_toward_unknown: false
      recovery_change_height: false
  - name: peacock
    label: peacock-branch-only  # the other reading of an occupied second-step point
    params: {second_step_occupied: branch_only}
  # The baselines, each with the defaults its README section justifies.
  - name: rrt
  - name: rrtstar
  - name: frontier
modes: [kinematic, dynamic]
seeds: 3
# Each seed starts within 1 m and 10 deg of the pad's pose, so one lucky or unlucky route is
# not the result (docs/reproduction.md "Reproduction").
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400               # s of episode time, the same for every planner
episode_wall_limit_s: 900     # wall-clock guard per episode process
