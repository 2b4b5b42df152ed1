# A short L-shaped corridor (12 m wide, 6 m tall walls, one pillar): the held-short regression
# scenario. The path is 40 m east, then 30 m north into the goal bay; a planner that explores
# at all reaches it well within the time limit, so a goal-reaching regression shows up within
# a minute of simulated time (bench/suites/regression.yaml).
name: l_corridor
world: ../worlds/l_corridor.world
map_bounds: {min: [-3, -7, 0], max: [41, 37, 6]}
flight_volume:
  - {min: [-2, -6, 1.0], max: [40, 36, 5.5]}
goal_region: {min: [28, 28, 0], max: [40, 36, 6]}
start: {position: [0, 0, 0.5], yaw_deg: 0}
time_limit: 60
reference_time: 30
