# Sourced by scripts/fuzz.sh and scripts/fuzz_cpu_budget.sh: the libFuzzer targets of tests/fuzz,
# each as target:corpus folder under tests/fuzz/corpus (the dictionary is
# tests/fuzz/<target>.dict), and the -timeout each gets.
fuzz_targets=(scenario_yaml:scenario sdf_world:sdf planner_params:planner_params
  suite_file:suite waypoint_csv:waypoints plan_snapshot:snapshot mesh_file:mesh)

# -timeout in seconds for a target. A planning cycle runs about 200x slower in the fuzz build
# than in Release (an mbp cycle of 0.2 s took 43 s), so planner_params gets 120 s: about 0.6 s of
# a Release cycle.
fuzz_timeout() {
  if [[ $1 == planner_params ]]; then echo 120; else echo 20; fi
}
