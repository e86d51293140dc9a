"""Evaluate and sensitivity episodes on 1 and 2 Ray workers: wall time and identical rows.

Runs the episode work of the evaluate stage (every method of ``evaluate.methods`` on the test
throws) and of the sensitivity stage (both error modes) with ``compute.workers`` 1 (in process,
no Ray) and 2, each in a fresh process, so a 2-worker time includes starting Ray and building
the methods on the workers, as a stage run does.  The episode rows of the two runs are
compared (every column but the planning latency).  Usage:
``python benchmarks/parallel_episodes.py [n_test_throws [sensitivity_n_throws]]`` (default: the
paper profile's sizes); writes ``benchmarks/results/parallel_episodes.json``.  This machine's
timings drift by up to a half between runs of the same code, so the 1- and 2-worker runs
alternate ``REPEATS`` times and the medians are reported (every run is kept in ``runs_s``).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT
from kinocatch.runtime.fanout import machine_info

GOAL_RATIO = 0.6
REPEATS = 2


def _part(part: str, workers: int, n_test: int, n_sens: int, out: Path) -> None:
    """One timed run in this process; writes its rows to ``out`` (csv) and the time to stdout."""
    from kinocatch.evaluation import sensitivity  # noqa: PLC0415
    from kinocatch.manifold import dataset as kd  # noqa: PLC0415
    from kinocatch.methods.registry import build_methods  # noqa: PLC0415
    from kinocatch.notebook import setup  # noqa: PLC0415
    from kinocatch.runtime.episodes import episode_seeds, run_episodes  # noqa: PLC0415

    P, root = setup("paper", torch_threads=1)
    P = P.model_copy(
        update={
            "compute": P.compute.model_copy(update={"workers": workers}),
            "sensitivity": P.sensitivity.model_copy(update={"n_throws": n_sens}),
        }
    )
    t0 = time.perf_counter()
    ds = kd.load(root / "data" / "dataset.npz")
    if part == "evaluate":
        methods = build_methods(P, root, ds, list(P.evaluate.methods))
        seeds = episode_seeds(P.evaluate.n_test_throws, P.evaluate.test_seed)[:n_test]
        df = pd.concat([run_episodes(P, m, seeds, desc=n) for n, m in methods.items()])
        df = df.drop(columns="plan_latency_ms")
    else:
        methods = build_methods(P, root, ds, list(P.sensitivity.methods))
        k = sensitivity.transient_steps(P)
        df = pd.concat(
            [
                sensitivity.run_sensitivity(P, methods),
                sensitivity.run_sensitivity(P, methods, bias_steps=k),
            ]
        )
    wall = time.perf_counter() - t0
    df.to_csv(out, index=False)
    print(json.dumps({"wall_s": wall, "n_rows": len(df)}))


def main(n_test: int | None = None, n_sens: int | None = None) -> dict:
    from kinocatch.params import load_params  # noqa: PLC0415

    P = load_params(profile="paper")
    n_test = n_test or P.evaluate.n_test_throws
    n_sens = n_sens or P.sensitivity.n_throws
    runs: dict[str, list[float]] = {}
    same = {"evaluate": True, "sensitivity": True}
    env = dict(os.environ, MUJOCO_GL="egl")
    with tempfile.TemporaryDirectory() as tmp:
        for part in ("evaluate", "sensitivity"):
            for rep in range(REPEATS):
                rows = {}
                for w in (1, 2):
                    out = Path(tmp) / f"{part}_{w}.csv"
                    args = [sys.executable, __file__, "--part", part]
                    args += [str(w), str(n_test), str(n_sens), str(out)]
                    res = subprocess.run(args, check=True, capture_output=True, text=True, env=env)
                    wall = json.loads(res.stdout.strip().splitlines()[-1])["wall_s"]
                    runs.setdefault(f"{part}_s_{w}", []).append(round(wall, 2))
                    rows[w] = pd.read_csv(out)
                    print(f"{part}, run {rep + 1}, {w} worker(s): {wall:.1f} s", flush=True)
                same[part] &= bool(rows[1].equals(rows[2]))
    times = {k: float(np.median(v)) for k, v in runs.items()}
    n_methods_e, n_methods_s = len(P.evaluate.methods), len(P.sensitivity.methods)
    s = P.sensitivity
    result = {
        **{k: round(v, 2) for k, v in times.items()},
        "evaluate_ratio_2_over_1": times["evaluate_s_2"] / times["evaluate_s_1"],
        "sensitivity_ratio_2_over_1": times["sensitivity_s_2"] / times["sensitivity_s_1"],
        "goal_ratio": GOAL_RATIO,
        "repeats": REPEATS,
        "runs_s": runs,
        "rows_identical": bool(all(same.values())),
        "rows_identical_by_part": same,
        "n_episodes": {
            "evaluate": n_methods_e * n_test,
            "sensitivity": 2 * n_methods_s * s.n_levels * s.n_eval_seeds * n_sens,
        },
        "machine": machine_info(),
    }
    print(json.dumps(result, indent=2))
    write_json(REPO_ROOT / "benchmarks" / "results" / "parallel_episodes.json", result)
    return result


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--part":
        part, w, n_test, n_sens = sys.argv[2], *map(int, sys.argv[3:6])
        _part(part, w, n_test, n_sens, Path(sys.argv[6]))
    else:
        main(*(int(a) for a in sys.argv[1:3]))
