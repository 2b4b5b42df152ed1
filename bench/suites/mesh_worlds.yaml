# Every planner at its defaults on the two mesh worlds of our own (issue 26: env/scenarios/
# mesh_office.yaml, mesh_tunnel.yaml, made by scripts/make_mesh_worlds.py), both modes, three
# perturbed starts each: evidence that mesh worlds load and fly for every planner, not a
# ranking (three seeds separate nothing; docs/scenarios.md "Worlds made of meshes").
# Run: peacock-bench suite run bench/suites/mesh_worlds.yaml --out results/mesh_worlds -j 2 --plots
name: mesh_worlds
scenarios: [../../env/scenarios/mesh_office.yaml, ../../env/scenarios/mesh_tunnel.yaml]
planners:
  - name: peacock
  - name: rrt
  - name: rrtstar
  - name: frontier
  - name: mbp
modes: [kinematic, dynamic]
seeds: 3
start_jitter: {position: 0.3, yaw_deg: 10}
episode_wall_limit_s: 1800
