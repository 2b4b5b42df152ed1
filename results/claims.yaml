# Every claim the paper makes about its results, and every claim docs/reproduction.md makes
# about the comparison, with the measurement that re-tests it. `peacock-bench claims
# results/claims.yaml --out results/claims.md` computes each verdict from the committed
# results named here (episodes.csv of each folder, Google Benchmark JSON); scripts/reproduce.sh
# runs it last. Paths are relative to this file. Kinds: paired (A better than B over the seeds
# both flew), never (no episode of A ends so), at_most and complexity (benchmark figures).
#
# Readings: `peacock` is Peacock as this project flies it (Table 2 with the choices of
# docs/paper_fidelity.md, the limit checks and the tuned 4 m/s, T = 1.5 s: this project's
# additions); `peacock-v5-t1` is Table 2's v = 5 m/s as the nominal speed with T = 1 s (the
# additions kept); `peacock-literal` is Algorithm 1 as printed (no limit checks, no unknown-space
# blocking, no recovery; safety ball and flight volume kept); `peacock-no-limit-checks` is the
# paper's unfiltered bunch with this project's other choices.
claims:
  # --- The paper (Section 5, Table 1, Table 3) ---------------------------------------------
  - id: completes_sooner_than_mbp
    source: paper
    claim: "Peacock completes the 3D maze sooner than MBP (Table 3: 140.24 s against 326.90 s)."
    note: >-
      Time to goal, censored: an episode that ends without reaching the goal counts as arriving
      at the latest end time of the two groups (the 400 s limit when either ran out of time).
      `mbp` flies the same camera and limits as Peacock; the paper's MBP flew a 20 m LiDAR at
      2.5 m/s (`paper_mbp`, the same seeds' starts).
    tests:
      - {kind: paired, reading: ours, metric: time_to_goal_s, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "Table 2's v and T", metric: time_to_goal_s, a: {results: paper, label: peacock-v5-t1}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: as printed, metric: time_to_goal_s, a: {results: paper, label: peacock-literal}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: time_to_goal_s, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: faster_than_mbp
    source: paper
    claim: "Peacock flies the maze at a higher average velocity than MBP (3.33 m/s against 2.37 m/s)."
    tests:
      - {kind: paired, reading: ours, metric: average_velocity_mps, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "Table 2's v and T", metric: average_velocity_mps, a: {results: paper, label: peacock-v5-t1}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: average_velocity_mps, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: maps_faster_than_mbp
    source: paper
    claim: "Peacock's average rate of mapping is overwhelmingly better than MBP's (154.82 against 35.61 m³/s)."
    note: >-
      The rate is mapped volume / duration, so an episode that ends early at the goal scores
      high; the volume at the paper's 140.24 s (claim maps_more_by_140s) compares the same time.
    tests:
      - {kind: paired, reading: ours, metric: average_rate_of_mapping_m3ps, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "Table 2's v and T", metric: average_rate_of_mapping_m3ps, a: {results: paper, label: peacock-v5-t1}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: average_rate_of_mapping_m3ps, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: maps_more_by_140s
    source: paper
    claim: "Fig. 4: Peacock's mapped volume rises more sharply than MBP's (compared at Table 3's 140.24 s)."
    note: >-
      Over the pairs where both episodes lasted until 140.24 s (the volume there is undefined
      for an episode that ended earlier).
    tests:
      - {kind: paired, reading: ours, metric: mapped_volume_at_reference_time_m3, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: mapped_volume_at_reference_time_m3, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: shorter_flight_than_mbp
    source: paper
    claim: "Peacock's flight is shorter than MBP's (467.3 m against 773.6 m)."
    tests:
      - {kind: paired, reading: ours, metric: flight_length_m, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: flight_length_m, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: maps_more_than_mbp
    source: paper
    claim: "Even with the shorter flight, Peacock maps more volume than MBP (27,712 against 11,642 m³)."
    tests:
      - {kind: paired, reading: ours, metric: mapped_volume_m3, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: mapped_volume_m3, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: more_efficient_than_mbp
    source: paper
    claim: "Peacock's mapping efficiency is better than MBP's (46.46 against 15.05 m³/m)."
    tests:
      - {kind: paired, reading: ours, metric: mapping_efficiency_m3pm, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "Table 2's v and T", metric: mapping_efficiency_m3pm, a: {results: paper, label: peacock-v5-t1}, b: {results: paper, label: mbp}}
      - {kind: paired, reading: "ours; MBP as the paper ran it", metric: mapping_efficiency_m3pm, a: {results: paper, label: peacock}, b: {results: paper_mbp, label: mbp}}
  - id: full_obstacle_avoidance
    source: paper
    claim: "Thanks to its receding horizon, Peacock guarantees full obstacle avoidance without prior knowledge of the map."
    note: >-
      Read as: no episode crashes. A single crash from any start contradicts a guarantee.
    tests:
      - {kind: never, reading: ours, metric: crashed, a: {results: paper, label: peacock}}
      - {kind: never, reading: "Table 2's v and T", metric: crashed, a: {results: paper, label: peacock-v5-t1}}
      - {kind: never, reading: as printed, metric: crashed, a: {results: paper, label: peacock-literal}}
  - id: lighter_than_rrt
    source: paper
    claim: "Peacock is lightweight: it needs less computation per planning cycle than RRT and RRT* (Table 1)."
    note: >-
      Each episode's median thread CPU time per planning cycle (measured on the host that ran
      the suite, so host-dependent), paired by seed over the 10 starts rrt and rrtstar flew.
      `rrt` is NBVP's receding-horizon RRT, `rrtstar` mav_active_3d_planning's RRT*, both with
      gains at the camera's range (docs/planners/rrt.md).
    tests:
      - {kind: paired, reading: ours, metric: planning_cpu_median_ms, a: {results: paper, label: peacock}, b: {results: paper_rrt, label: rrt}}
      - {kind: paired, reading: ours, metric: planning_cpu_median_ms, a: {results: paper, label: peacock}, b: {results: paper_rrt, label: rrtstar}}
      - {kind: paired, reading: "as printed", metric: planning_cpu_median_ms, a: {results: paper, label: peacock-literal}, b: {results: paper_rrt, label: rrt}}
      - {kind: paired, reading: "unfiltered bunch", metric: planning_cpu_median_ms, a: {results: paper, label: peacock-no-limit-checks}, b: {results: paper_rrt, label: rrt}}
  - id: precompute_about_1ms
    source: paper
    claim: "Precomputation of the peacock trajectory only takes around one millisecond (Table 1: avg. 1 ms)."
    note: Read as at most 2 ms for the whole bunch at Table 2's settings (2 x 81 first steps, 567 second steps).
    tests:
      - {kind: at_most, reading: Table 2, results: microbench/peacock.json, name: BM_PeacockPrecompute, at_most_ms: 2.0}
  - id: scoring_log_n
    source: paper
    claim: "Scoring the bunch takes only O(log N) computation in the map size N (Table 1)."
    note: >-
      One scoring of the whole bunch (Algorithm 1 as printed) on synthetic maps of 900 to 7.4
      million nodes; the claim holds when the best-fitting curve grows no faster than log N.
    tests:
      - {kind: complexity, reading: as printed, results: microbench/peacock.json, name: BM_PeacockScoreVsMapSize, size_counter: map_nodes, claimed: log_n}

  # --- docs/reproduction.md and docs/fair_baselines.md about the comparison ---------------
  - id: tuned_reading_arrives_more_often
    source: README
    claim: "Peacock at the tuned 4 m/s and T = 1.5 s reaches the goal more often than at Table 2's 5 m/s and T = 1 s."
    tests:
      - {kind: paired, reading: ours against Table 2's v and T, metric: goal_reached, a: {results: paper, label: peacock}, b: {results: paper, label: peacock-v5-t1}}
  - id: limit_checks_keep_peacock_flying
    source: README
    claim: "The limit checks (this project's addition) are what let Peacock reach the goal: without them, and as printed, it reaches it less often."
    tests:
      - {kind: paired, reading: ours against the unfiltered bunch, metric: goal_reached, a: {results: paper, label: peacock}, b: {results: paper, label: peacock-no-limit-checks}}
      - {kind: paired, reading: ours against as printed, metric: goal_reached, a: {results: paper, label: peacock}, b: {results: paper, label: peacock-literal}}
  - id: peacock_arrives_sooner_than_frontier
    source: README
    claim: "frontier is slower to the goal than Peacock."
    tests:
      - {kind: paired, reading: ours, metric: time_to_goal_s, a: {results: paper, label: peacock}, b: {results: paper, label: frontier}}
  - id: frontier_covers_more
    source: README
    claim: "frontier has the highest coverage of the maze."
    tests:
      - {kind: paired, reading: ours, metric: coverage, a: {results: paper, label: frontier}, b: {results: paper, label: peacock}}
      - {kind: paired, metric: coverage, a: {results: paper, label: frontier}, b: {results: paper, label: mbp}}
  - id: peacock_lighter_than_frontier_and_mbp
    source: README
    claim: "Peacock's planning cycle costs less CPU than frontier's and mbp's."
    tests:
      - {kind: paired, reading: ours, metric: planning_cpu_median_ms, a: {results: paper, label: peacock}, b: {results: paper, label: frontier}}
      - {kind: paired, reading: ours, metric: planning_cpu_median_ms, a: {results: paper, label: peacock}, b: {results: paper, label: mbp}}
  - id: rrtstar_arrives_more_often_than_rrt
    source: README
    claim: "mav_active_3d_planning's RRT* (rrtstar) reaches the goal more often than NBVP's RRT (rrt)."
    tests:
      - {kind: paired, metric: goal_reached, a: {results: paper_rrt, label: rrtstar}, b: {results: paper_rrt, label: rrt}}
