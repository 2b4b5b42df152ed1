# A small cluttered world: a field of cylinder trees with 1.6 m gaps (our own, not the paper's;
# docs/scenarios.md "A cluttered world"). Paths are relative to this file; omitted keys take the paper's
# values, as in paper_maze.yaml.
name: tree_field
world: ../worlds/tree_field.world
model_paths: []

# The field and a 5 m strip past its east edge.
map_bounds: {min: [-10, -10, 0], max: [35, 10, 6]}
# Trunks are 6 m tall: a ceiling at 5 m keeps planners in the field, the floor at 1 m off the
# ground, as in the maze.
flight_volume:
  - {min: [-10, -10, 1.0], max: [35, 10, 5]}
# Past the east edge of the field (the last trunks stand at x = 29).
goal_region: {min: [31, -10, 0], max: [35, 10, 6]}

# The centre of the four trunks at (+-1, +-1), facing east along the lane y = 0.
start: {position: [0, 0, 0.5], yaw_deg: 0}
takeoff_altitude: 2.0
time_limit: 120
reference_time: 60
