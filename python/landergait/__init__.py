"""LanderGait from Python: lander files, the swing-leg energy evaluator with
its exact gradient, quintic via-point foot paths, and studies (docs/python.md).

Units are SI, frames as in docs/conventions.md; legs are numbered 0..3 as in
the C++ API. Bad input raises landergait.InputError (a ValueError) with the
C++ message naming the file, key or sample time.
"""
import json
import os

from ._landergait import *  # noqa: F401,F403  (the compiled bindings)
from ._landergait import InputError, __version__  # noqa: F401


def read_runs(results_dir):
    """The records of a study's results folder (its runs.json) as a dict:
    'runs' (each with 'sweep_point', 'label' and the solver's 'record'),
    'reference_runs', 'solvers', 'sweep_points', 'interrupted', 'complete'.
    Raises InputError when the folder holds no readable runs.json."""
    path = os.path.join(results_dir, "runs.json")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot open file ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}:{e.colno}: malformed JSON ({e.msg})") from None


def best_run(records, label=None, sweep_point=1):
    """The run with the lowest best_objective among the feasible finished runs of one
    sweep point (1-based, as in runs.json), optionally of one solver label; None if none."""
    best = None
    for run in records["runs"]:
        rec = run["record"]
        if run["sweep_point"] != sweep_point or (label is not None and run["label"] != label):
            continue
        if not rec.get("feasible", False) or rec.get("best_objective") is None:
            continue
        if best is None or rec["best_objective"] < best["record"]["best_objective"]:
            best = run
    return best
