# The paper's maze with planning latency charged to the simulated clock (docs/fair_baselines.md "Fair
# baselines"): each planner's cycle costs its median planning CPU time per cycle on the stated
# host, flown on the previous reference. Everything else is paper_maze.yaml's.
# Paths are relative to this file. Every key below is optional except world, map_bounds,
# goal_region and start; omitted keys take the paper's values (see docs/scenarios.md "Scenario file").
name: paper_maze_latency
world: ../worlds/peacock_maze.world
model_paths: []

# Mapped volume is counted inside the maze: 90 x 90 x 8 m (Table 2 "Dimension").
map_bounds: {min: [-45, -45, 0], max: [45, 45, 8]}
# Where the vehicle may fly: the maze. Its walls are 8 m tall and open to the sky, so a ceiling
# at 8 m keeps planners inside; the floor at 1 m keeps the 0.35 m vehicle off the ground, which
# the forward camera rarely sees.
flight_volume:
  - {min: [-45, -45, 1.0], max: [45, 45, 8]}
# "If it arrives at the final position, the algorithm stops": the maze is one path (bottom row
# east, second row west, west column north, fourth row east, top row west), and it ends in the
# top-left bay behind the upper-blocked wall w205 at x = -30. The gap in the outer wall at
# x = 45 is not the way out: it opens only onto the middle hall, which w14 closes off from the
# path (docs/scenarios.md "Scenario file"; SimulatedWorld.PaperMazeGoalIsTheEndOfTheMazePathNotTheOuterGap).
goal_region: {min: [-45, 30.4, 0], max: [-30.4, 45, 8]}

# On the take-off pad (model "home" at x = y = -37.5), facing +x along the first corridor.
start: {position: [-37.5, -37.5, 0.5], yaw_deg: 0}
takeoff_altitude: 2.0  # m (Section 4)
time_limit: 400        # s of episode time after take-off
reference_time: 140.24 # s, the paper's duration; mapped volume is also reported at this time
# Medians over results/paper's 10 kinematic episodes of each episode's median planning CPU time
# per cycle (timing.md), measured on 2026-12-21 on an AMD EPYC (x86-64-v4, 2 shared cores).
planning_latency:
  mode: fixed
  fixed_s: {peacock: 0.00145, rrt: 0.0782, rrtstar: 0.223, frontier: 0.0125, mbp: 0.0166}

vehicle:
  radius: 0.35    # m, collision sphere
  max_speed: 5.0  # m/s (Table 2, "Ours")
  max_acceleration: 10.0  # m/s^2, peak reference acceleration for every planner (not in the paper)

camera:           # Table 2
  width: 640
  height: 480
  hfov_deg: 60
  vfov_deg: 45
  min_range: 0.11
  max_range: 15
  rate_hz: 10
  pixel_stride: 4 # 160 x 120 rays; within 1% of full resolution on this maze (README)

map:              # Table 2
  resolution: 0.5
  prob_hit: 0.65
  prob_miss: 0.35
  max_range: 15
  # How max_range is measured: euclidean (distance from the camera, as the paper's
  # octomap_server does; hits near the image corners beyond 15 m only clear their ray) or
  # depth (along the optical axis, as the camera clips). docs/scenarios.md "Scenario file".
  range_model: euclidean
