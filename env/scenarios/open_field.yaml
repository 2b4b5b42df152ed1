# An open field of our own (not in the paper): 60 x 60 m, 40 scattered boxes, cylinders and
# spheres. The start faces 45 deg, the goal is the far corner. docs/scenarios.md "An open field".
name: open_field
world: ../worlds/open_field.world
model_paths: []

map_bounds: {min: [-30, -30, 0], max: [30, 30, 6]}
flight_volume:
  - {min: [-30, -30, 1.0], max: [30, 30, 5]}
goal_region: {min: [25, 25, 0], max: [30, 30, 6]}

start: {position: [0, 0, 0.5], yaw_deg: 45}
takeoff_altitude: 2.0
time_limit: 300
reference_time: 100
