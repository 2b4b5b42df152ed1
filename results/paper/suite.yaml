# The paper's maze (Table 3, Fig. 4) through the suite: every exploration planner, both vehicle
# modes, the same perturbed starts. Run: peacock-bench suite run bench/suites/paper.yaml
#   --out results/paper -j 2 --plots. Adding a planner is one entry under planners.
name: paper
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  # Peacock as the README documents it, and three other readings (literal is
  # literalAlgorithm1Params(), as in scripts/reproduce.sh).
  - name: peacock
    label: peacock
  - name: peacock
    label: peacock-v5-t1  # Table 2's v as the nominal speed, and T = 1 s (README "Peacock")
    params: {speed: 5.0, period: 1.0}
  - name: peacock
    label: peacock-kill  # Peacock as flown before issue 23: a first step over a limit is killed
    params: {limit_rule: kill, recovery_change_height: false, speed: 5.0, period: 1.0}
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
  # The baselines, each with the defaults its README section justifies (tuned by the protocol
  # of bench/suites/tuning.yaml where it applies).
  - name: rrt
  - name: rrtstar  # mav_active_3d_planning's RRT*: value rewiring, the best of 4 yaws
  - name: rrt
    label: rrt-2026-12-20  # rrt as flown before issue 23 (stop-and-go, 4.5 m gains), once beside
    params: {execution: stop_and_go, gain_range: 4.5, lambda_per_extension: 1.5}
  - name: frontier
  - name: mbp  # on the same camera and limits as the others (paper_maze_mbp.yaml: as the paper ran it)
modes: [kinematic, dynamic]
seeds: 10
# Each seed starts within 1 m and 10 deg of the pad's pose, so one lucky or unlucky route is
# not the result (README "Reproduction").
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400               # s of episode time, the same for every planner
episode_wall_limit_s: 900     # wall-clock guard per episode process
