# A narrow corridor of our own (not in the paper): 3 m wide, 4 m tall, Z-shaped (east, north,
# west), with a ball and a pillar to pass. docs/scenarios.md "A narrow corridor".
name: narrow_corridor
world: ../worlds/narrow_corridor.world
model_paths: []

map_bounds: {min: [-2, -2, 0], max: [31, 21, 4]}
# The three legs, below the 4 m walls.
flight_volume:
  - {min: [-1.5, -1.5, 1.0], max: [30, 1.5, 3.5]}
  - {min: [27, -1.5, 1.0], max: [30, 20, 3.5]}
  - {min: [12, 17, 1.0], max: [30, 20, 3.5]}
# The west end of the third leg.
goal_region: {min: [12, 17, 0], max: [15, 20, 4]}

start: {position: [0, 0, 0.5], yaw_deg: 0}
takeoff_altitude: 2.0
time_limit: 120
reference_time: 60
