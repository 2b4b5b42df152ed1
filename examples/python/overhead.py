"""Times the Python paths of docs/python.md "Overhead" on open_field (kinematic):

1. step(): Episode.step_segments with a hover reference for one physics step (2 ms) per cycle;
2. a Python planner's cycle: run_episode with a planner returning that reference;
3. N kinematic episodes per second from a Python loop (ExplorationEnv, random actions,
   time_limit 20 s, 1 s cycles).

The C++ side of 1 and 2 is peacock_microbench --benchmark_filter=BM_SessionHoverCycle.
Run: LD_PRELOAD=build/python/libpeacock_pinned_libm.so PYTHONPATH=build/python python3 examples/python/overhead.py
"""

import os
import time

import numpy as np

import peacock_bench as pb
from peacock_bench.env import ExplorationEnv

SCENARIO = os.path.join(os.path.dirname(__file__), "..", "..", "env/scenarios/open_field.yaml")
CYCLES = 20000


def hover_at(position):
    coefficients = np.zeros((3, 8))
    coefficients[:, 0] = position
    return [(10.0, coefficients)]


class Hover:
    def setup(self, context):
        pass

    def plan(self, request):
        return {"segments": hover_at(request["position"]), "replan_after": 0.002}


def main():
    world = pb.load_world(SCENARIO, {"time_limit": CYCLES * 0.002})
    episode = pb.Episode(world)
    episode.reset()
    start = time.perf_counter()
    cycles = 0
    while episode.running:
        episode.step_segments(hover_at(episode.position), 0.002)
        cycles += 1
    step_us = (time.perf_counter() - start) / cycles * 1e6
    print(f"step_segments, one 2 ms physics step per cycle: {step_us:.1f} us per cycle "
          f"({cycles} cycles)")

    start = time.perf_counter()
    record = pb.run_episode(world, Hover())
    elapsed = time.perf_counter() - start
    print(f"Python planner, one 2 ms physics step per cycle: "
          f"{elapsed / record['extras']['cycles'] * 1e6:.1f} us per cycle ({record['extras']['cycles']} cycles, "
          f"take-off included)")

    env = ExplorationEnv(None, world=pb.load_world(SCENARIO, {"time_limit": 20}))
    episodes = 20
    start = time.perf_counter()
    for seed in range(episodes):
        env.reset(seed=seed)
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
    elapsed = time.perf_counter() - start
    print(f"ExplorationEnv, {episodes} kinematic episodes of 20 s (1 s cycles): "
          f"{episodes / elapsed:.2f} episodes/s")


if __name__ == "__main__":
    main()
