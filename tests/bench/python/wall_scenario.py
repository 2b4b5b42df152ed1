"""The one-wall test world of tests/bench/data as a scenario in a fresh folder (the Python twin
of tests/bench/test_scenarios.hpp's TempScenario)."""

import os
import tempfile

SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))


def wall_scenario(extra=""):
    folder = tempfile.mkdtemp(prefix="peacock_python_test_")
    path = os.path.join(folder, "scenario.yaml")
    with open(path, "w") as f:
        f.write("name: wall_test\n"
                f"world: {os.path.join(SOURCE, 'tests/bench/data/wall.world')}\n"
                "map_bounds: {min: [-5, -10, 0], max: [15, 10, 8]}\n"
                "goal_region: {min: [-5, 8, 0], max: [15, 10, 8]}\n"
                "start: {position: [0, 0, 0.5], yaw_deg: 0}\n" + extra)
    return folder, path
