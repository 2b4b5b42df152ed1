"""The same seed gives the same episode record from Python as from `peacock-bench run`
(run by peacock_module_test.cpp, which sets PEACOCK_BENCH_EXE)."""

import json
import os
import shutil
import subprocess
import sys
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


class PinnedLibmInPython(unittest.TestCase):
    """The tests run python3 as docs/python.md does, with the pinned libm preloaded: OctoMap, FCL
    and OMPL then compute what they compute in peacock-bench, on any host."""

    def test_the_process_libm_is_the_pinned_one(self):
        self.assertTrue(pb.libm_is_pinned(), "python3 was not started with LD_PRELOAD=" +
                        pb.PINNED_LIBM)

    def test_an_episode_under_masked_glibc_variants_gives_the_same_record(self):
        # scripts/host_emulation.sh's mask: glibc then picks its SSE2 variants, as on an older
        # host; the records must not move (only host.glibc_tunables names the mask).
        script = ("import json, sys, peacock_bench as pb\n"
                  "w = pb.load_world(sys.argv[1], {'time_limit': 10})\n"
                  "r = pb.run_episode(w, 'peacock', mode='dynamic', seed=5)\n"
                  "r.pop('host'); print(json.dumps(r, sort_keys=True))\n")
        records = []
        for tunables in ("", "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F"):
            env = dict(os.environ, GLIBC_TUNABLES=tunables)
            out = subprocess.run([sys.executable, "-c", script, SCENARIO], env=env, check=True,
                                 capture_output=True, text=True).stdout
            records.append(json.loads(out))
        self.assertGreater(records[0]["table3"]["flight_length_m"], 0.0)
        self.assertEqual(records[1], records[0])


if __name__ == "__main__":
    unittest.main()
