# The host emulation test's mesh world (scripts/host_emulation.sh, docs/determinism.md): the
# COLLADA cave tunnel, whose non-axis-aligned triangles the camera casts through Embree's user
# geometry on every frame, so a kernel that rounds differently on another ISA would show here.
# rrt moves through it in both modes (results/mesh_worlds); Peacock cannot leave its start.
name: host_emulation_mesh
scenarios: [../../env/scenarios/mesh_tunnel.yaml]
planners:
  - name: rrt
modes: [kinematic, dynamic]
seeds: 1
start_jitter: {position: 0.3, yaw_deg: 10}
time_limit: 40                # s of episode time
episode_wall_limit_s: 900     # wall-clock guard per episode process (ASan builds are slow)
