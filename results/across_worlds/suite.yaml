# One benchmark table across worlds (issue 24 item 4): every planner at its defaults on every
# world of env/scenarios/ other than the paper's maze, both modes, 20 perturbed starts each (enough
# for the paired tests of the report: 5 could not reach significance after Holm).
# The maze's rows come from results/paper and results/paper_rrt (30 and 10 starts), which
# `peacock-bench rank` reads beside this folder (docs/reproduction.md "Across worlds").
# Run: peacock-bench suite run bench/suites/across_worlds.yaml --out results/across_worlds -j 2 --plots
# A world added to env/scenarios/ joins by one line below.
name: across_worlds
scenarios:
  - ../../env/scenarios/l_corridor.yaml
  - ../../env/scenarios/narrow_corridor.yaml
  - ../../env/scenarios/tree_field.yaml
  - ../../env/scenarios/open_field.yaml
  - ../../env/scenarios/mesh_office.yaml
  - ../../env/scenarios/mesh_tunnel.yaml
planners:
  - name: peacock
  - name: rrt
  - name: rrtstar
  - name: frontier
  - name: mbp
modes: [kinematic, dynamic]
seeds: 20
start_jitter: {position: 0.3, yaw_deg: 10}  # as mesh_worlds.yaml; tuning.yaml flies 0.5 m in the small worlds
episode_wall_limit_s: 1800
