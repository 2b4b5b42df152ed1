#!/usr/bin/env python3
"""The paper's central claim, Peacock vs MBP, over paired seeds (README "MBP baseline and the
LiDAR"). Seed i of both suites starts from the same pose. For every pair it takes the ratio
Peacock / MBP of the mapping rate and the mapping efficiency (defined for every episode) and of
the duration (only where both reached the goal: otherwise the duration is the time limit or the
time of a failure, not an arrival time), and prints the median ratio with its quartiles.

Usage: scripts/peacock_vs_mbp.py PEACOCK_SUITE_DIR PEACOCK_LABEL MBP_SUITE_DIR MBP_LABEL
  e.g. scripts/peacock_vs_mbp.py results/paper peacock results/paper_mbp mbp
The episode folders (DIR/episodes/<scenario>__<label>__<mode>__seed<N>/episode.json) must be
there: rerun the suites if only their tables are committed.
"""
import glob
import json
import os
import statistics
import sys


def quartiles(values):
    if len(values) == 1:
        return values[0], values[0], values[0]
    q = statistics.quantiles(values, n=4, method="inclusive")  # numpy's linear interpolation
    return q[0], statistics.median(values), q[2]


def episodes(suite_dir, label):
    out = {}
    for path in glob.glob(os.path.join(suite_dir, "episodes", "*", "episode.json")):
        parts = os.path.basename(os.path.dirname(path)).split("__")
        if len(parts) != 4 or parts[1] != label:
            continue
        with open(path, encoding="utf-8") as f:
            record = json.load(f)
        out[(record["mode"], record["seed"])] = record
    return out


def main(argv):
    if len(argv) != 5:
        sys.stderr.write(__doc__)
        return 2
    peacock = episodes(argv[1], argv[2])
    mbp = episodes(argv[3], argv[4])
    if not peacock or not mbp:
        sys.stderr.write("no episodes found for one of the labels (are the episode folders there?)\n")
        return 2
    print("| mode | pairs | goal reached: Peacock / MBP | duration ratio (both arrived) | "
          "rate of mapping ratio | mapping efficiency ratio |")
    print("|---|---:|---:|---:|---:|---:|")
    for mode in ("kinematic", "dynamic"):
        keys = sorted(k for k in peacock if k in mbp and k[0] == mode)
        if not keys:
            continue
        arrived = {"p": 0, "m": 0}
        duration, rate, efficiency = [], [], []
        for k in keys:
            p, m = peacock[k], mbp[k]
            pg, mg = p["status"] == "goal_reached", m["status"] == "goal_reached"
            arrived["p"] += pg
            arrived["m"] += mg
            pt, mt = p["table3"], m["table3"]
            if pg and mg:
                duration.append(pt["duration_s"] / mt["duration_s"])
            if mt["average_rate_of_mapping_m3ps"] > 0:
                rate.append(pt["average_rate_of_mapping_m3ps"] / mt["average_rate_of_mapping_m3ps"])
            if mt["mapping_efficiency_m3pm"] > 0:
                efficiency.append(pt["mapping_efficiency_m3pm"] / mt["mapping_efficiency_m3pm"])

        def cell(values):
            if not values:
                return "– (n=0)"
            q1, med, q3 = quartiles(values)
            return f"{med:.2f} [{q1:.2f}, {q3:.2f}] (n={len(values)})"

        print(f"| {mode} | {len(keys)} | {arrived['p']} / {arrived['m']} | {cell(duration)} | "
              f"{cell(rate)} | {cell(efficiency)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
