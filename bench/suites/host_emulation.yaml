# The host emulation suite (docs/determinism.md "Determinism"): every registered planner, both vehicle
# modes, one seed, short episodes of the paper's maze with the camera (the LiDAR casts through
# the same EmbreeScene::castPacket). scripts/host_emulation.sh runs it as this host would, then
# under each forced alternative (Embree's kernels for every ISA this CPU has, glibc's libm
# variants masked) and requires every result to be identical: status, every metric, map hash.
name: host_emulation
scenarios: [../../env/scenarios/paper_maze.yaml]
planners:
  - name: peacock
  - name: rrt
  - name: rrtstar
  - name: frontier
  - name: mbp
modes: [kinematic, dynamic]
seeds: 1
start_jitter: {position: 0.5, yaw_deg: 5}
time_limit: 60                # s of episode time, as the regression suite
episode_wall_limit_s: 600     # wall-clock guard per episode process (ASan builds are slow)
