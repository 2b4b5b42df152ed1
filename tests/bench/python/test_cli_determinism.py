"""The same seed gives the same episode record from Python as from `peacock-bench run`
(run by peacock_module_test.cpp, which sets PEACOCK_BENCH_EXE)."""

import json
import os
import shutil
import subprocess
import unittest

import tempfile

import peacock_bench as pb
from wall_scenario import SOURCE

# Peacock reaches the goal bay here in about 16 s; 10 s of it exercise every part of a cycle.
SCENARIO = os.path.join(SOURCE, "env/scenarios/l_corridor.yaml")


class SameRecordAsTheCli(unittest.TestCase):
    def test_peacock_from_python_writes_the_record_the_cli_writes(self):
        folder, path = tempfile.mkdtemp(prefix="peacock_python_test_"), SCENARIO
        try:
            for mode in ("kinematic", "dynamic"):
                cli_out = os.path.join(folder, "cli_" + mode)
                py_out = os.path.join(folder, "py_" + mode)
                subprocess.run([os.environ["PEACOCK_BENCH_EXE"], "run", "--planner", "peacock",
                                "--scenario", path, "--mode", mode, "--seed", "5",
                                "--time-limit", "10", "--out", cli_out],
                               check=True, stdout=subprocess.DEVNULL)
                world = pb.load_world(path, {"time_limit": 10})
                pb.run_episode(world, "peacock", mode=mode, seed=5, out_dir=py_out)
                with open(os.path.join(cli_out, "episode.json")) as f:
                    from_cli = json.load(f)
                with open(os.path.join(py_out, "episode.json")) as f:
                    from_python = json.load(f)
                self.assertGreater(from_cli["table3"]["flight_length_m"], 0.0)
                self.assertEqual(from_python, from_cli, mode)
                with open(os.path.join(cli_out, "volume.csv")) as a, \
                        open(os.path.join(py_out, "volume.csv")) as b:
                    self.assertEqual(a.read(), b.read())
        finally:
            shutil.rmtree(folder)


if __name__ == "__main__":
    unittest.main()
