# The maze as the paper ran MBP (Table 3's MBP row): a 20 m VLP-16-like LiDAR and 2.5 m/s
# (env/scenarios/paper_maze_mbp.yaml), mbp with its defaults, and Peacock on the same terms
# for reference. Seeds and starts as bench/suites/paper.yaml, so seed i here and seed i there
# start from the same pose: the README's Peacock-vs-MBP ratios pair them.
# Run: peacock-bench suite run bench/suites/paper_mbp.yaml --out results/paper_mbp -j 2 --plots
name: paper_mbp
scenarios: [../../env/scenarios/paper_maze_mbp.yaml]
planners:
  - name: mbp
  - name: peacock
    label: peacock-2.5
    params: {speed: 2.5}  # Peacock's speed must not exceed the scenario's 2.5 m/s
modes: [kinematic, dynamic]
seeds: 10
start_jitter: {position: 1.0, yaw_deg: 10}
time_limit: 400               # s of episode time, as bench/suites/paper.yaml
episode_wall_limit_s: 900     # wall-clock guard per episode process
