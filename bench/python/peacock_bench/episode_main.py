"""One suite episode of a Python planner (docs/python.md "Suites"): takes `peacock-bench
run`'s arguments, with --planner python:package.module:Class and --python-path (the suite
file's folder, where the module is imported from), and writes the files `run` writes.

The suite engine runs it as build/python/peacock-python-episode in a child process, as it
runs `peacock-bench run` for a C++ planner. Exit status 2 on bad input, as the CLI's.
"""

import argparse
import importlib
import sys

import yaml

import peacock_bench as pb


def main(argv=None):
    parser = argparse.ArgumentParser(prog="peacock-python-episode")
    parser.add_argument("command", choices=["run"])
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--planner", required=True)
    parser.add_argument("--planner-params-yaml", default="{}")
    parser.add_argument("--mode", default="kinematic")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", required=True)
    parser.add_argument("--python-path", default="")
    parser.add_argument("--model-path", action="append", default=[])
    for name in ("time-limit", "start-jitter", "yaw-jitter", "camera-noise"):
        parser.add_argument("--" + name, type=float)
    args = parser.parse_args(argv)
    if not args.planner.startswith("python:") or args.planner.count(":") != 2:
        print("error: --planner: expected python:package.module:Class", file=sys.stderr)
        return 2
    module_name, class_name = args.planner[len("python:"):].split(":")
    if args.python_path:
        sys.path.insert(0, args.python_path)
    params = yaml.safe_load(args.planner_params_yaml) or {}
    planner = getattr(importlib.import_module(module_name), class_name)(**params)
    overrides = {key: getattr(args, key) for key in
                 ("time_limit", "start_jitter", "yaw_jitter", "camera_noise")
                 if getattr(args, key) is not None}
    try:
        world = pb.load_world(args.scenario, overrides, args.model_path)
        record = pb.run_episode(world, planner, params=args.planner_params_yaml, mode=args.mode,
                                seed=args.seed, out_dir=args.out, name=class_name)
    except pb.InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"status: {record['status']} ({record['status_detail'].splitlines()[0]}) at t = "
          f"{record['end_time_s']:.2f} s\nresults: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
