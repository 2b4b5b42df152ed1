"""A greedy frontier planner in Python: fly toward the nearest frontier cell that the known
free space reaches in a straight line.

It is an example of the Python planner interface (docs/python.md "Python planners"), not a
tuned baseline: a leg of at most `leg` metres toward the target each cycle, checked against the
map (every sample along it known free, and no occupied cell at the vehicle sphere's six
extremes around it).

    LD_PRELOAD=build/python/libpeacock_pinned_libm.so PYTHONPATH=build/python:examples/python python3 -c "
    import peacock_bench as pb, greedy_frontier as g
    w = pb.load_world('env/scenarios/l_corridor.yaml', {'time_limit': 30})
    print(pb.run_episode(w, g.GreedyFrontier(), seed=0)['table3'])"
"""

import numpy as np

FREE = 1
OCCUPIED = 2


class GreedyFrontier:
    def __init__(self, leg=3.0, candidates=256, min_distance=1.0, strict=False, **_):
        self.strict = bool(strict)  # the sphere's extremes known free, not only not occupied
        self.leg = float(leg)
        self.candidates = int(candidates)
        self.min_distance = float(min_distance)

    def setup(self, context):
        self.bounds = context["map_bounds"]
        self.flight_volume = context["flight_volume"]
        self.radius = context["vehicle_radius"]
        self.step = 0.5 * context["map_resolution"]
        self.max_speed = context["max_speed"]
        self.max_acceleration = context["max_acceleration"]
        # The sphere's six extremes, and twice as far out: a margin for walls seen edge-on.
        extremes = np.vstack([np.eye(3), -np.eye(3)]) * self.radius
        self.offsets = np.vstack([np.zeros(3), extremes, 2.0 * extremes])

    def _clear(self, world_map, start, end):
        """Every sample of the segment known free, no occupied cell at the sphere's extremes."""
        n = max(2, int(np.ceil(np.linalg.norm(end - start) / self.step)) + 1)
        samples = start + np.linspace(0.0, 1.0, n)[:, None] * (end - start)
        if not np.all(world_map.occupancy(samples) == FREE):
            return False
        points = (samples[:, None, :] + self.offsets[None, :, :]).reshape(-1, 3)
        states = world_map.occupancy(points)
        return bool(np.all(states == FREE) if self.strict else np.all(states != OCCUPIED))

    def plan(self, request):
        world_map = request["map"]
        position = request["position"]
        cells = world_map.frontier_cells(self.bounds[0], self.bounds[1], self.flight_volume)
        if len(cells) == 0:
            return {"status": "no_informative_move", "message": "no frontier cell left"}
        distances = np.linalg.norm(cells - position, axis=1)
        order = np.argsort(distances, kind="stable")
        order = order[distances[order] >= self.min_distance][: self.candidates]
        for index in order:
            direction = cells[index] - position
            length = min(self.leg, float(np.linalg.norm(direction)))
            end = position + direction / np.linalg.norm(direction) * length
            # Stop a radius short: the frontier cell borders unknown space.
            end = end - direction / np.linalg.norm(direction) * min(self.radius, 0.5 * length)
            if self._clear(world_map, position, end):
                # A rest-to-rest min-snap leg of length L at peak speed v peaks at about
                # 1.57 v^2 / L of acceleration: short legs fly slower to keep the limit.
                leg = float(np.linalg.norm(end - position))
                speed = min(0.8 * self.max_speed,
                            np.sqrt(0.9 * self.max_acceleration * leg / 1.57))
                return {"waypoints": [end], "speed": float(speed), "replan_after": 1.0,
                        "counters": {"frontier_cells": float(len(cells))}}
        return {"status": "no_feasible_move",
                "message": f"none of the {len(order)} nearest frontier cells is in free sight"}
