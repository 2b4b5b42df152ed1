"""A Gymnasium-shaped exploration environment over a stepped peacock-bench episode.

    env = ExplorationEnv("env/scenarios/l_corridor.yaml", overrides={"time_limit": 30})
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

It follows Gymnasium's Env API (reset(seed=, options=) -> (obs, info); step(action) ->
(obs, reward, terminated, truncated, info); action_space, observation_space, metadata,
render_mode, close()) without importing Gymnasium, which Debian 12 does not package.

Action: a direction in [-1, 1]^3, scaled by step_length (m): the vehicle flies a min-snap leg
from where it is to position + step_length * action, at `speed`, for replan_after seconds of
sim time (one planning cycle). A zero action hovers.

Observation: float64 [x, y, z, vx, vy, vz, yaw, mapped volume m^3].

Reward (the `reward` option): "new_volume" (default), the m^3 newly mapped inside the map
bounds during the step; "coverage", the same as a fraction of the world's observable volume;
or a callable(info_before, info_after) -> float.

terminated: the episode ended for any reason but its time limit (goal_reached, crashed,
exploration_complete, no_feasible_move, planner_failed, diverged); truncated: time_limit.
"""

import numpy as np

from . import _peacock
from .spaces import Box


class ExplorationEnv:
    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, mode="kinematic", overrides=None, reward="new_volume",
                 step_length=2.0, replan_after=1.0, speed=None, world=None):
        self.world = world if world is not None else _peacock.load_world(scenario, overrides or {})
        self.mode = mode
        self.step_length = float(step_length)
        self.replan_after = float(replan_after)
        # The legs' peak speed (env/trajectory/waypoint_path); 0.8 of the limit keeps a 2 m leg's
        # acceleration within a 10 m/s^2 limit at 5 m/s.
        self.speed = float(speed) if speed is not None else 0.8 * self.world.max_speed
        if not (reward in ("new_volume", "coverage") or callable(reward)):
            raise ValueError("reward: expected 'new_volume', 'coverage' or a callable, got "
                             + repr(reward))
        self.reward = reward
        self.action_space = Box(-1.0, 1.0, (3,), np.float64)
        lo, hi = self.world.map_bounds
        inf = np.inf
        self.observation_space = Box(
            np.concatenate([lo, [-inf] * 3, [-np.pi, 0.0]]),
            np.concatenate([hi, [inf] * 3, [np.pi, inf]]), (8,), np.float64)
        self.episode = None

    def _observation(self):
        e = self.episode
        yaw = float(np.arctan2(np.sin(e.yaw), np.cos(e.yaw)))
        return np.concatenate([e.position, e.velocity, [yaw, e.mapped_volume_m3]])

    def _info(self):
        e = self.episode
        return {"status": e.status, "status_detail": e.status_detail, "time": e.time,
                "cycles": e.cycles, "mapped_volume_m3": e.mapped_volume_m3}

    def reset(self, *, seed=None, options=None):
        """Starts an episode (seed: the episode seed; None keeps the last, first 0)."""
        if self.episode is None:
            self.episode = _peacock.Episode(self.world, self.mode, 0 if seed is None else seed)
        self.episode.reset(seed)
        if seed is not None:
            self.action_space.seed(seed)
        return self._observation(), self._info()

    def step(self, action):
        if self.episode is None or not self.episode.running:
            raise RuntimeError("step() before reset() or after the episode ended")
        action = np.clip(np.asarray(action, dtype=np.float64).reshape(3), -1.0, 1.0)
        before = self._info()
        if np.linalg.norm(action) * self.step_length < 1e-3:
            hover = np.zeros((3, 8))
            hover[:, 0] = self.episode.position
            self.episode.step_segments([(self.replan_after, hover)], self.replan_after)
        else:
            target = self.episode.position + self.step_length * action
            self.episode.step_waypoints(target.reshape(1, 3), self.speed, self.replan_after)
        info = self._info()
        if callable(self.reward):
            reward = float(self.reward(before, info))
        else:
            reward = info["mapped_volume_m3"] - before["mapped_volume_m3"]
            if self.reward == "coverage":
                reward /= self.world.observable_volume_m3
        status = info["status"]
        truncated = status == "time_limit"
        terminated = status != "" and not truncated
        return self._observation(), float(reward), bool(terminated), bool(truncated), info

    def close(self):
        self.episode = None
