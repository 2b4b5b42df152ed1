#!/usr/bin/env python3
"""Regression check of planner results against a committed baseline (issue 11).

  regression_check.py snapshot DIR --out results/baseline.json
      Records every episode under DIR (a suite's output folder): its status, the Table 3
      columns, the volume at the reference time, coverage, map hash and build info.
  regression_check.py compare DIR results/baseline.json
      Prints every episode and metric that moved (old, new, relative change) and exits 1 when
      an episode's status changed, a metric drifted beyond its tolerance, or the set of
      episodes differs. Map hashes are compared as information only.

An episode is a folder holding episode.json; its key is the folder's path relative to DIR,
so the same suite file gives the same keys wherever it ran. Bad input (a missing, truncated
or malformed baseline or episode file, a DIR with no episodes) is reported with the file's
name and exits 2; it is never a silent pass.
"""

import argparse
import json
import os
import sys
import tempfile

SCHEMA = "peacock-bench/regression-baseline/1"

# Tolerances per metric: (relative, absolute); a change passes if it is within either.
# Episodes are bit-identical on one toolchain, so on the baseline's own build every change is
# real. The tolerances are for another compiler or libm, whose last-bit differences in
# sin/cos/sqrt/exp reach the planners' comparisons: a few per cent on the Table 3 columns,
# one per cent of coverage, and absolute floors so that a 0.3 m^3 change on a tiny volume or a
# single 2 ms step of duration does not fail. A route that diverges on another toolchain moves
# far more than this and is reported: refresh the baseline on that toolchain (README).
TOLERANCES = {
    "duration_s": (0.02, 0.5),
    "flight_length_m": (0.02, 1.0),
    "average_velocity_mps": (0.02, 0.05),
    "mapped_volume_m3": (0.02, 10.0),
    "average_rate_of_mapping_m3ps": (0.03, 1.0),
    "mapping_efficiency_m3pm": (0.03, 0.5),
    "mapped_volume_at_reference_time_m3": (0.02, 10.0),
    "coverage": (0.0, 0.01),
}
TABLE3 = [
    "duration_s",
    "flight_length_m",
    "average_velocity_mps",
    "mapped_volume_m3",
    "average_rate_of_mapping_m3ps",
    "mapping_efficiency_m3pm",
]


class InputError(Exception):
    """Bad input: the message names the file; the command exits 2."""


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: no such file")
    except IsADirectoryError:
        raise InputError(f"{path}: is a folder, expected a JSON file")
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}: malformed or truncated JSON: {e.msg}")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: cannot read: {e}")


def field(doc, path, keys, kind):
    """doc[keys[0]][keys[1]]..., checked to be of kind (None allowed for 'number?')."""
    value = doc
    for k in keys:
        if not isinstance(value, dict) or k not in value:
            raise InputError(f"{path}: field '{'.'.join(keys)}' is missing")
        value = value[k]
    if kind == "string" and not isinstance(value, str):
        raise InputError(f"{path}: field '{'.'.join(keys)}': expected a string")
    if kind in ("number", "number?"):
        if value is None and kind == "number?":
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{path}: field '{'.'.join(keys)}': expected a number")
    return value


def episode_summary(path):
    """The compared facts of one episode.json."""
    doc = read_json(path)
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected a JSON object")
    metrics = {k: field(doc, path, ["table3", k], "number") for k in TABLE3}
    # null when the episode ended before the reference time
    metrics["mapped_volume_at_reference_time_m3"] = field(
        doc, path, ["extras", "mapped_volume_at_reference_time_m3"], "number?")
    metrics["coverage"] = field(doc, path, ["extras", "coverage"], "number")
    return {
        "planner": field(doc, path, ["planner", "name"], "string"),
        "mode": field(doc, path, ["mode"], "string"),
        "seed": field(doc, path, ["seed"], "number"),
        "status": field(doc, path, ["status"], "string"),
        "metrics": metrics,
        "map_hash": field(doc, path, ["extras", "map_hash"], "number"),
        "build": doc.get("build", {}),
    }


def collect(results_dir):
    """{relative folder: summary} for every episode.json under results_dir."""
    if not os.path.isdir(results_dir):
        raise InputError(f"{results_dir}: no such results folder")
    episodes = {}
    for root, dirs, files in os.walk(results_dir):
        # temporary folders of episodes still being written are not results
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not d.endswith(".tmp"))
        if "episode.json" in files:
            key = os.path.relpath(root, results_dir).replace(os.sep, "/")
            episodes[key] = episode_summary(os.path.join(root, "episode.json"))
    if not episodes:
        raise InputError(f"{results_dir}: holds no episode.json (not a suite's output folder?)")
    return episodes


def load_baseline(path):
    doc = read_json(path)
    if not isinstance(doc, dict) or doc.get("schema") != SCHEMA:
        raise InputError(f"{path}: field 'schema': expected \"{SCHEMA}\"")
    episodes = doc.get("episodes")
    if not isinstance(episodes, dict) or not episodes:
        raise InputError(f"{path}: field 'episodes': expected a non-empty object")
    for key, e in episodes.items():
        for name in ("status", "metrics", "map_hash"):
            if not isinstance(e, dict) or name not in e:
                raise InputError(f"{path}: episode '{key}': field '{name}' is missing")
        for metric in TOLERANCES:
            if metric not in e["metrics"]:
                raise InputError(f"{path}: episode '{key}': field 'metrics.{metric}' is missing")
    return doc


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=os.path.basename(path) + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def snapshot(results_dir, out_path):
    episodes = collect(results_dir)
    doc = {"schema": SCHEMA, "episodes": episodes}
    write_atomically(out_path, json.dumps(doc, indent=1, sort_keys=True) + "\n")
    print(f"regression_check: wrote {len(episodes)} episodes to {out_path}")
    return 0


def within(metric, old, new):
    rel, absolute = TOLERANCES[metric]
    change = abs(new - old)
    return change <= absolute or change <= rel * abs(old)


def fmt(value):
    return "null" if value is None else f"{value:.6g}"


def compare(results_dir, baseline_path):
    baseline = load_baseline(baseline_path)
    base = baseline["episodes"]
    new = collect(results_dir)
    failures = []
    moved = []  # (episode, metric, old, new, relative change, verdict)

    for key in sorted(set(base) - set(new)):
        failures.append(f"episode '{key}' is in the baseline but not in {results_dir}")
    for key in sorted(set(new) - set(base)):
        failures.append(f"episode '{key}' is new: not in the baseline")

    hashes_equal = 0
    common = sorted(set(base) & set(new))
    for key in common:
        b, n = base[key], new[key]
        if b["status"] != n["status"]:
            failures.append(f"episode '{key}': status {b['status']} -> {n['status']}")
            moved.append((key, "status", b["status"], n["status"], "", "REGRESSION"))
        hashes_equal += b["map_hash"] == n["map_hash"]
        for metric in TOLERANCES:
            old, cur = b["metrics"][metric], n["metrics"][metric]
            if old == cur:
                continue
            if old is None or cur is None:
                verdict = "REGRESSION"
                relative = ""
                failures.append(f"episode '{key}': {metric} {fmt(old)} -> {fmt(cur)}")
            else:
                relative = f"{(cur - old) / abs(old) * 100:+.2f}%" if old != 0 else "n/a"
                ok = within(metric, old, cur)
                verdict = "within tolerance" if ok else "REGRESSION"
                if not ok:
                    failures.append(
                        f"episode '{key}': {metric} {fmt(old)} -> {fmt(cur)} ({relative})")
            moved.append((key, metric, fmt(old), fmt(cur), relative, verdict))

    if moved:
        print("| episode | metric | baseline | now | change | verdict |")
        print("|---|---|---:|---:|---:|---|")
        for row in moved:
            print("| " + " | ".join(str(c) for c in row) + " |")
    else:
        print("regression_check: no episode or metric moved")
    print(f"regression_check: {len(common)} episodes compared; map hashes identical in "
          f"{hashes_equal} of {len(common)} (information only: equal on the baseline's toolchain)")
    compilers = {e.get("build", {}).get("compiler") for e in base.values()}
    now_compilers = {e.get("build", {}).get("compiler") for e in new.values()}
    if compilers != now_compilers:
        print(f"regression_check: note: baseline built with {sorted(map(str, compilers))}, "
              f"these results with {sorted(map(str, now_compilers))}")
    if failures:
        print(f"regression_check: FAILED, {len(failures)} regression(s):")
        for f in failures:
            print(f"  - {f}")
        return 1
    print("regression_check: passed")
    return 0


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    snap = sub.add_parser("snapshot", help="record a suite's results as the baseline")
    snap.add_argument("results_dir")
    snap.add_argument("--out", required=True)
    comp = sub.add_parser("compare", help="compare a suite's results with the baseline")
    comp.add_argument("results_dir")
    comp.add_argument("baseline")
    args = parser.parse_args(argv)
    try:
        if args.command == "snapshot":
            return snapshot(args.results_dir, args.out)
        return compare(args.results_dir, args.baseline)
    except InputError as e:
        print(f"regression_check: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
