# One planning cycle's inputs (bench/plan_snapshot.hpp). Numbers round-trip.
source: "paper_maze, planner peacock, dynamic mode, seed 0, commit 9c8583e7c482"
time_s: 60.22
position: [40.555324591300604, -29.59730101060106, 5.52222560999484]
velocity: [-0.20723561337484336, 4.99556901170525, 0.00066668310553756]
yaw: 1.7119318068603238
reference_position: [40.55522785326821, -29.597273640038008, 5.5224521087372445]
reference_velocity: [-0.20684237855474175, 4.9957197910244755, 0]
map:
  resolution: 0.5
  prob_hit: 0.65
  prob_miss: 0.35
  clamping_min: 0.1192
  clamping_max: 0.971
  occupancy_threshold: 0.5
  max_range: 15
  search_depth: 15
map_file: snapshot.ot
map_hash: 17378797032066957753
