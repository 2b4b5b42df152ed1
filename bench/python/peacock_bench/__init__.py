"""peacock-bench from Python: scenarios, stepped episodes, planners written in Python.

    # LD_PRELOAD=build/python/libpeacock_pinned_libm.so PYTHONPATH=build/python python3
    import peacock_bench as pb
    world = pb.load_world("env/scenarios/l_corridor.yaml", overrides={"time_limit": 20})
    record = pb.run_episode(world, "peacock", seed=0)       # a registered C++ planner
    print(record["table3"])

See docs/python.md for the API, the Gymnasium-shaped environment (peacock_bench.env) and
Python planners.
"""

import hashlib as _hashlib
import inspect as _inspect
import json as _json

import os as _os
import warnings as _warnings

from ._peacock import Episode, InputError, Map, World, libm_is_pinned, load_world, planner_names
from ._peacock import run_episode as _run_episode

PINNED_LIBM = _os.path.normpath(_os.path.join(_os.path.dirname(__file__), "..",
                                              "libpeacock_pinned_libm.so"))
if not libm_is_pinned():
    # The records say so too (host.libm: glibc); docs/python.md "Determinism".
    _warnings.warn("peacock_bench: OctoMap, FCL and OMPL use glibc's CPU-dispatched libm in this "
                   "process, so results may differ in the last bits from peacock-bench's and "
                   "between hosts; start python3 with LD_PRELOAD=" + PINNED_LIBM,
                   RuntimeWarning, stacklevel=2)

__all__ = ["Episode", "InputError", "Map", "World", "libm_is_pinned", "load_world",
           "planner_names", "PINNED_LIBM",
           "run_episode", "record_of", "python_identity"]


def run_episode(world, planner, params="{}", mode="kinematic", seed=0, out_dir="", name=""):
    """One episode through the C++ episode runner; returns episode.json as a dict.

    planner: a registered planner's name (params: a YAML mapping of its parameters, as
    `peacock-bench run --planner-params-yaml`), or a Python object with setup(context) and
    plan(request) (docs/python.md "Python planners"). out_dir: also write every file
    `peacock-bench run --out` writes there.
    """
    if not isinstance(params, str):
        params = _json.dumps(params)  # JSON is YAML
    if not isinstance(planner, str):
        params = _json.dumps(python_identity(planner, params))
    return _json.loads(_run_episode(world, planner, params, mode, seed, str(out_dir), name))


def record_of(episode):
    """The episode.json dict of a stepped Episode as if it ended now."""
    return _json.loads(episode.record_json())


def python_identity(planner, params="{}"):
    """What the record names a Python planner by: module:Class, the module file's SHA-256
    (a changed planner is a different planner), and the parameters it was given."""
    cls = type(planner)
    try:
        with open(_inspect.getfile(cls), "rb") as f:
            digest = _hashlib.sha256(f.read()).hexdigest()
    except (TypeError, OSError):  # defined interactively: no file to hash
        digest = None
    return {"python": f"{cls.__module__}:{cls.__qualname__}", "module_sha256": digest,
            "params": params}
