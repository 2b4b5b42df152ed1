"""Python planners through the C++ episode runner (run by python_planner_test.cpp)."""

import json
import os
import shutil
import sys
import unittest

import peacock_bench as pb
from wall_scenario import SOURCE, wall_scenario

sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))
import greedy_frontier  # noqa: E402


class Raising:
    def setup(self, context):
        self.context = context

    def plan(self, request):
        raise ZeroDivisionError("the planner divided by zero on purpose")


class TooFast:
    def setup(self, context):
        self.limit = context["max_speed"]

    def effective_limits(self):
        return (2.0 * self.limit, 1.0)

    def plan(self, request):
        return ([request["position"]], "ok")


class Straight:
    """Toward the goal along +y, 2 m per cycle, slower than the scenario's limits."""

    def setup(self, context):
        self.context = context

    def effective_limits(self):
        return (3.0, 8.0)

    def plan(self, request):
        p = request["position"]
        return ([[p[0], p[1] + 2.0, p[2]]], "ok")


class WrongShape:
    def setup(self, context):
        pass

    def plan(self, request):
        return 42


class PythonPlanners(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder, path = wall_scenario()
        cls.world = pb.load_world(path, {"time_limit": 30})

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder)

    def test_a_raising_planner_is_recorded_planner_failed_with_its_traceback(self):
        record = pb.run_episode(self.world, Raising(), seed=1)
        self.assertEqual(record["status"], "planner_failed")
        detail = record["status_detail"]
        self.assertIn("Traceback (most recent call last)", detail)
        self.assertIn("ZeroDivisionError: the planner divided by zero on purpose", detail)
        self.assertIn("test_planners.py", detail)
        self.assertEqual(record["planner"]["name"], "Raising")
        identity = json.loads(record["planner"]["parameters_yaml"])
        self.assertEqual(identity["python"], "test_planners:Raising")
        self.assertEqual(len(identity["module_sha256"]), 64)

    def test_a_return_of_the_wrong_shape_is_planner_failed(self):
        record = pb.run_episode(self.world, WrongShape())
        self.assertEqual(record["status"], "planner_failed")
        self.assertIn("neither a (waypoints, status) tuple nor a dict", record["status_detail"])

    def test_limits_above_the_scenarios_are_refused(self):
        with self.assertRaises(pb.InputError) as caught:
            pb.run_episode(self.world, TooFast())
        self.assertIn("max_speed", str(caught.exception))

    def test_the_effective_limits_are_recorded_and_the_flight_reaches_the_goal(self):
        record = pb.run_episode(self.world, Straight(), name="straight")
        self.assertEqual(record["status"], "goal_reached")
        self.assertEqual(record["planner"]["name"], "straight")
        limits = record["planner"]["effective_limits"]
        self.assertEqual(limits["max_speed_mps"], 3.0)
        self.assertEqual(limits["max_acceleration_mps2"], 8.0)

    def test_the_example_flies_and_repeats_itself(self):
        first = pb.run_episode(self.world, greedy_frontier.GreedyFrontier(), seed=2)
        again = pb.run_episode(self.world, greedy_frontier.GreedyFrontier(), seed=2)
        self.assertGreater(first["table3"]["flight_length_m"], 1.0)
        self.assertNotIn(first["status"], ("crashed", "planner_failed", "diverged"))
        self.assertEqual(first, again)


if __name__ == "__main__":
    unittest.main()
