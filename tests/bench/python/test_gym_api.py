"""ExplorationEnv against Gymnasium's documented Env API (gymnasium.Env, 0.29/1.0):
reset(*, seed=None, options=None) -> (ObsType, dict); step(action) -> (ObsType, SupportsFloat,
bool, bool, dict); action_space / observation_space with shape, dtype, low, high, sample(),
contains(); metadata a dict with "render_modes"; render_mode; close(). Gymnasium itself is
not installed (not packaged in Debian 12), so this checks the shapes it documents."""

import inspect
import shutil
import unittest

import numpy as np

from peacock_bench.env import ExplorationEnv
from wall_scenario import wall_scenario


class GymnasiumShape(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder, path = wall_scenario()
        cls.env = ExplorationEnv(path, overrides={"time_limit": 4})

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.folder)

    def test_reset_takes_keyword_only_seed_and_options(self):
        parameters = inspect.signature(self.env.reset).parameters
        for name in ("seed", "options"):
            self.assertIn(name, parameters)
            self.assertEqual(parameters[name].kind, inspect.Parameter.KEYWORD_ONLY)
            self.assertIsNone(parameters[name].default)
        obs, info = self.env.reset(seed=1)
        self.assertIsInstance(info, dict)
        self.assertTrue(self.env.observation_space.contains(obs))

    def test_step_returns_obs_reward_terminated_truncated_info(self):
        self.env.reset(seed=2)
        result = self.env.step(np.array([0.0, 1.0, 0.0]))
        self.assertEqual(len(result), 5)
        obs, reward, terminated, truncated, info = result
        self.assertTrue(self.env.observation_space.contains(obs))
        self.assertIsInstance(reward, float)
        self.assertGreater(reward, 0.0)  # flying toward unseen space maps new volume
        self.assertIs(type(terminated), bool)
        self.assertIs(type(truncated), bool)
        self.assertIsInstance(info, dict)

    def test_spaces_are_boxes_in_numpy_terms(self):
        for space in (self.env.action_space, self.env.observation_space):
            self.assertIsInstance(space.shape, tuple)
            self.assertIsInstance(space.dtype, np.dtype)
            self.assertEqual(space.low.shape, space.shape)
            self.assertEqual(space.high.shape, space.shape)
            self.assertTrue(space.contains(space.sample()))
        self.assertEqual(self.env.action_space.shape, (3,))
        self.assertFalse(self.env.action_space.contains(np.array([2.0, 0.0, 0.0])))
        self.assertIsInstance(self.env.metadata, dict)
        self.assertIn("render_modes", self.env.metadata)
        self.assertIsNone(self.env.render_mode)

    def test_the_time_limit_truncates_and_the_same_seed_repeats(self):
        def fly(seed):
            obs, _ = self.env.reset(seed=seed)
            trace, done = [obs], False
            while not done:
                obs, reward, terminated, truncated, _ = self.env.step(np.array([0.3, 0.5, 0.0]))
                trace.append(obs)
                done = terminated or truncated
            return np.array(trace), terminated, truncated

        first, terminated, truncated = fly(3)
        self.assertTrue(truncated)
        self.assertFalse(terminated)
        again, _, _ = fly(3)
        np.testing.assert_array_equal(first, again)

    def test_a_callable_reward(self):
        env = ExplorationEnv(None, world=self.env.world, reward=lambda a, b: b["time"] - a["time"])
        env.reset(seed=0)
        _, reward, _, _, _ = env.step(np.zeros(3))
        self.assertAlmostEqual(reward, 1.0, places=9)  # one planning cycle of 1 s


if __name__ == "__main__":
    unittest.main()
