# The paper's maze (Table 3, Fig. 4) through the suite: Peacock's readings, frontier and mbp,
# both vehicle modes, the same 30 perturbed starts (rrt and rrtstar: paper_rrt.yaml). Run:
#   peacock-bench suite run bench/suites/paper.yaml --out results/paper -j 2 --plots
# Adding a planner is one entry under planners.
name: paper
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  # Peacock as the README documents it, and three other readings (literal is
  # literalAlgorithm1Params(), as in scripts/reproduce.sh).
  - name: peacock
    label: peacock
  - name: peacock
    label: peacock-v5-t1  # Table 2's v as the nominal speed, and T = 1 s (docs/paper_fidelity.md)
    params: {speed: 5.0, period: 1.0}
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
  # The baselines, each with the defaults its docs/planners/ note justifies (tuned by the
  # protocol of bench/suites/tuning.yaml where it applies). rrt and rrtstar fly the same starts
  # in paper_rrt.yaml, at fewer seeds (docs/reproduction.md says why).
  - name: frontier
  - name: mbp  # on the same camera and limits as the others (paper_maze_mbp.yaml: as the paper ran it)
modes: [kinematic, dynamic]
seeds: 30  # issue 24: enough for the paired tests of results/claims.md
# Each seed starts within 1 m and 10 deg of the pad's pose, so one lucky or unlucky route is
# not the result (docs/reproduction.md "Reproduction").
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400               # s of episode time, the same for every planner
episode_wall_limit_s: 900     # wall-clock guard per episode process
