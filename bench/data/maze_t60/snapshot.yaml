# One planning cycle's inputs (bench/sim/plan_snapshot.hpp). Numbers round-trip.
source: "paper_maze, planner peacock, dynamic mode, seed 0, commit 3d93a609f420"
time_s: 60.938
position: [-4.391063843258608, -39.88276987229733, 6.285892941201381]
velocity: [-4.989910185689785, 0.31711529421893675, 0.00018242790852280864]
yaw: 3.078128142217198
reference_position: [-4.391058788143759, -39.882769820133525, 6.285970332067603]
reference_velocity: [-4.989933629746777, 0.3171157055747206, 0]
map:
  resolution: 0.5
  prob_hit: 0.65
  prob_miss: 0.35
  clamping_min: 0.1192
  clamping_max: 0.971
  occupancy_threshold: 0.5
  max_range: 15
  range_model: euclidean
map_file: snapshot.ot
map_hash: 9360059885841001879
