"""The example planner beside Peacock: l_corridor, kinematic, seeds 0-4, 0.5 m start jitter,
60 s, through pb.run_episode (the C++ episode runner). Prints a markdown table of medians.

Run: LD_PRELOAD=build/python/libpeacock_pinned_libm.so PYTHONPATH=build/python:examples/python python3 examples/python/compare.py
"""

import os
import statistics
import sys

import peacock_bench as pb
from greedy_frontier import GreedyFrontier

SCENARIO = os.path.join(os.path.dirname(__file__), "..", "..", "env/scenarios/l_corridor.yaml")
COLUMNS = [("duration_s", "Duration (s)"), ("flight_length_m", "Flight length (m)"),
           ("average_velocity_mps", "Avg. velocity (m/s)"),
           ("mapped_volume_m3", "Mapped volume (m³)"),
           ("average_rate_of_mapping_m3ps", "Rate of mapping (m³/s)"),
           ("mapping_efficiency_m3pm", "Mapping efficiency (m³/m)")]


def main(seeds=range(5)):
    world = pb.load_world(SCENARIO, {"time_limit": 60, "start_jitter": 0.5})
    print("| Planner | Episodes | Statuses | " + " | ".join(c[1] for c in COLUMNS) + " |")
    print("|---|---:|---|" + "---:|" * len(COLUMNS))
    for label, make in (("peacock", lambda: "peacock"),
                        ("greedy_frontier (Python)", GreedyFrontier)):
        records = [pb.run_episode(world, make(), seed=seed) for seed in seeds]
        statuses = {}
        for r in records:
            statuses[r["status"]] = statuses.get(r["status"], 0) + 1
        cells = [f"{statistics.median(r['table3'][key] for r in records):.2f}"
                 for key, _ in COLUMNS]
        status_text = ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()))
        print(f"| {label} | {len(records)} | {status_text} | " + " | ".join(cells) + " |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
