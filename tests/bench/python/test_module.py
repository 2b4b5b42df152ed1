"""The module's stepped episode and its observations (run by peacock_module_test.cpp)."""

import shutil
import unittest

import numpy as np

import peacock_bench as pb
from wall_scenario import wall_scenario


class SteppedEpisode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder, path = wall_scenario()
        cls.world = pb.load_world(path, {"time_limit": 5})

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder)

    def test_reset_and_step_waypoints_fly_to_the_next_planning_time(self):
        e = pb.Episode(self.world, "kinematic", 0)
        e.reset()
        self.assertTrue(e.running)
        self.assertEqual(e.time, 0.0)
        start = e.position.copy()
        e.step_waypoints(np.array([[start[0], start[1] + 2.0, start[2]]]), 1.0, 0.5)
        self.assertAlmostEqual(e.time, 0.5, places=9)
        self.assertGreater(e.position[1], start[1])
        self.assertEqual(e.cycles, 1)
        row = e.table3()
        self.assertEqual(set(row), {"duration_s", "flight_length_m", "average_velocity_mps",
                                    "mapped_volume_m3", "average_rate_of_mapping_m3ps",
                                    "mapping_efficiency_m3pm"})
        self.assertGreater(row["mapped_volume_m3"], 0.0)
        self.assertEqual(pb.record_of(e)["planner"]["name"], "python")

    def test_the_depth_image_is_a_view_of_the_last_frame(self):
        e = pb.Episode(self.world)
        e.reset()
        depth = e.depth_image()
        self.assertEqual(depth.dtype, np.float32)
        self.assertEqual(depth.ndim, 2)
        self.assertFalse(depth.flags.owndata)  # no copy
        self.assertTrue(np.any(np.isfinite(depth)))  # the wall 9.6 m ahead is in range

    def test_map_queries(self):
        e = pb.Episode(self.world)
        e.reset()
        here = e.position.reshape(1, 3)
        states = e.map.occupancy(np.vstack([here, [[0.0, 0.0, 100.0]]]))
        self.assertEqual(list(states), [1, 0])  # free where the vehicle is, unknown far above
        counts = e.map.count_cells([-1, -1, 1], [1, 1, 3])
        self.assertEqual(sum(counts.values()), 4 * 4 * 4)
        lo, hi = self.world.map_bounds
        cells = e.map.frontier_cells(lo, hi)
        self.assertEqual(cells.shape[1], 3)
        self.assertGreater(len(cells), 0)
        self.assertTrue(np.all(e.map.occupancy(cells) == 1))

    def test_the_episode_ends_at_its_time_limit_and_refuses_more(self):
        e = pb.Episode(self.world)
        e.reset(seed=4)
        hover = np.zeros((3, 8))
        hover[:, 0] = e.position
        while e.running:
            e.step_segments([(10.0, hover)], 1.0)
        self.assertEqual(e.status, "time_limit")
        with self.assertRaises(RuntimeError):
            e.step_segments([(10.0, hover)], 1.0)
        record = pb.record_of(e)
        self.assertEqual(record["seed"], 4)
        self.assertEqual(record["status"], "time_limit")

    def test_a_bad_override_is_an_input_error(self):
        with self.assertRaises(pb.InputError) as caught:
            pb.load_world("nowhere.yaml", {"speed": 3})
        self.assertIn("speed", str(caught.exception))
        self.assertTrue(issubclass(pb.InputError, ValueError))


if __name__ == "__main__":
    unittest.main()
