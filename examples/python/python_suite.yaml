# A Python planner beside Peacock in one suite (docs/python.md "Suites"): the example greedy
# frontier planner (greedy_frontier.py beside this file, imported from this folder), run by
# `peacock-bench suite run` in child processes like any other episode.
#   build/peacock-bench suite run examples/python/python_suite.yaml --out /tmp/py_suite -j 2
name: python_example
scenarios: [../../env/scenarios/l_corridor.yaml]
planners:
  - name: peacock
  - python: greedy_frontier:GreedyFrontier
    label: greedy_frontier
    params: {leg: 3.0}
modes: [kinematic]
seeds: 3
start_jitter: {position: 0.5, yaw_deg: 5}
time_limit: 30
