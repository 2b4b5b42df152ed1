#!/usr/bin/env python3
"""Tests of scripts/regression_check.py on real short episodes of the l_corridor scenario
(flown by the peacock-bench binary named in PEACOCK_BENCH_EXE) and on hand-edited copies."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "regression_check.py")
SCENARIO = os.path.join(ROOT, "env", "scenarios", "l_corridor.yaml")
BENCH = os.environ.get("PEACOCK_BENCH_EXE", os.path.join(ROOT, "build", "peacock-bench"))
KEY = "l_corridor/peacock/kinematic/seed_0"


def check(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def fly_episode(out, params=None, waypoints=None):
    if waypoints:
        command = [BENCH, "fly", "--scenario", SCENARIO, "--waypoints", waypoints,
                   "--speed", "3", "--mode", "kinematic", "--out", out]
    else:
        command = [BENCH, "run", "--scenario", SCENARIO, "--planner", "peacock",
                   "--mode", "kinematic", "--out", out]
        if params:
            command += ["--planner-params", params]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{command} failed: {done.stderr}")


class RegressionCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="regression_check_test.")
        cls.good = os.path.join(cls.tmp, "good")
        fly_episode(os.path.join(cls.good, KEY))
        cls.baseline = os.path.join(cls.tmp, "baseline.json")
        done = check("snapshot", cls.good, "--out", cls.baseline)
        assert done.returncode == 0, done.stdout + done.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def results_copy(self, name):
        folder = os.path.join(self.tmp, name)
        shutil.copytree(self.good, folder)
        return folder

    def edit_episode(self, folder, edit):
        path = os.path.join(folder, KEY, "episode.json")
        with open(path) as f:
            doc = json.load(f)
        edit(doc)
        with open(path, "w") as f:
            json.dump(doc, f)

    def test_an_unchanged_rerun_passes_with_identical_hashes(self):
        rerun = os.path.join(self.tmp, "rerun")
        fly_episode(os.path.join(rerun, KEY))
        done = check("compare", rerun, self.baseline)
        self.assertEqual(done.returncode, 0, done.stdout)
        self.assertIn("no episode or metric moved", done.stdout)
        self.assertIn("map hashes identical in 1 of 1", done.stdout)

    def test_a_peacock_variant_with_its_safety_checks_off_fails(self):
        params = os.path.join(self.tmp, "unsafe.yaml")
        with open(params, "w") as f:
            f.write("safety_check: false\nunknown_first_step_blocks: false\n"
                    "unknown_in_safety_ball_blocks: false\nstopping_path_check: false\n")
        broken = os.path.join(self.tmp, "unsafe")
        fly_episode(os.path.join(broken, KEY), params=params)
        done = check("compare", broken, self.baseline)
        self.assertEqual(done.returncode, 1, done.stdout)
        self.assertIn("REGRESSION", done.stdout)
        self.assertIn("duration_s", done.stdout)

    def test_a_flight_into_the_pillar_fails_on_its_status(self):
        waypoints = os.path.join(self.tmp, "into_pillar.csv")
        with open(waypoints, "w") as f:
            f.write("x,y,z\n0,0,2\n20,2,2\n")  # the pillar stands at (20, 2)
        crashed = os.path.join(self.tmp, "crashed")
        fly_episode(os.path.join(crashed, KEY), waypoints=waypoints)
        done = check("compare", crashed, self.baseline)
        self.assertEqual(done.returncode, 1, done.stdout)
        self.assertIn("status goal_reached -> crashed", done.stdout)

    def test_a_change_within_tolerance_is_shown_and_passes(self):
        folder = self.results_copy("nudged")
        self.edit_episode(folder, lambda d: d["table3"].update(
            duration_s=d["table3"]["duration_s"] * 1.001))
        done = check("compare", folder, self.baseline)
        self.assertEqual(done.returncode, 0, done.stdout)
        self.assertIn("within tolerance", done.stdout)

    def test_a_drift_beyond_tolerance_fails(self):
        folder = self.results_copy("halved")
        self.edit_episode(folder, lambda d: d["table3"].update(
            mapped_volume_m3=d["table3"]["mapped_volume_m3"] / 2))
        done = check("compare", folder, self.baseline)
        self.assertEqual(done.returncode, 1, done.stdout)
        self.assertIn("mapped_volume_m3", done.stdout)
        self.assertIn("-50.00%", done.stdout)

    def test_a_vanished_or_new_episode_fails(self):
        folder = self.results_copy("renamed")
        os.rename(os.path.join(folder, KEY), os.path.join(folder, KEY + "_other"))
        done = check("compare", folder, self.baseline)
        self.assertEqual(done.returncode, 1, done.stdout)
        self.assertIn("in the baseline but not in", done.stdout)
        self.assertIn("is new: not in the baseline", done.stdout)

    def test_bad_input_names_the_file_and_exits_2(self):
        truncated = self.results_copy("truncated")
        path = os.path.join(truncated, KEY, "episode.json")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text[: len(text) // 2])
        bad_baseline = os.path.join(self.tmp, "bad_baseline.json")
        with open(bad_baseline, "w") as f:
            f.write('{"schema": "something else", "episodes": {}}')
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty, exist_ok=True)
        cases = [
            (("compare", truncated, self.baseline), "malformed or truncated JSON"),
            (("compare", self.good, bad_baseline), "field 'schema'"),
            (("compare", self.good, os.path.join(self.tmp, "missing.json")), "no such file"),
            (("compare", os.path.join(self.tmp, "nowhere"), self.baseline), "no such results"),
            (("compare", empty, self.baseline), "holds no episode.json"),
        ]
        for args, message in cases:
            done = check(*args)
            self.assertEqual(done.returncode, 2, (args, done.stdout, done.stderr))
            self.assertIn(message, done.stderr, args)
            self.assertEqual(done.stdout, "", args)  # nothing reported as compared

    def test_snapshot_of_bad_results_writes_nothing(self):
        out = os.path.join(self.tmp, "never.json")
        done = check("snapshot", os.path.join(self.tmp, "nowhere"), "--out", out)
        self.assertEqual(done.returncode, 2)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
