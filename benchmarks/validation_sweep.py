"""Choose each planning method's launch-state estimate window on validation throws.

The planning methods plan from a least-squares fit of the first ``estimate_steps`` + 1 object
observations: more observations give a better launch-state estimate but a later start, which
the controller then has to make up.  This sweeps the window for every planning method on
validation throws with their own seed (never the test throws); ``evaluate.estimate_steps`` and
``evaluate.estimate_steps_per_method`` hold the chosen values (the best window per method,
the earliest on ties).  Usage: ``python benchmarks/validation_sweep.py [n_throws [methods]]``
(``methods`` comma-separated: sweep only those and merge them into the existing results, so
two processes can share the work); writes ``benchmarks/results/validation_sweep.json``.
Uses the committed paper-profile artifacts.
"""

from __future__ import annotations

import json
import sys

import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.episodes import episode_seeds, run_episodes

SEED = VALIDATION_SEED
STEPS = [0, 3, 5, 8, 12]
METHODS = ["ours", "ours_replan", "nearest", "promp", "online_opt"]


def best_windows(out: dict) -> dict[str, int]:
    """Per method, the window with the highest validation success (the earliest on ties)."""
    steps = out["estimate_steps"]
    return {
        m: steps[max(range(len(r)), key=lambda i: (r[i], -i))]
        for m, r in out["success_rate"].items()
    }


def main(n: int = 100, methods: list[str] | None = None) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    path = REPO_ROOT / "benchmarks" / "results" / "validation_sweep.json"
    out = {"n_throws": n, "seed": SEED, "estimate_steps": STEPS, "success_rate": {}}
    for name in methods or METHODS:
        out["success_rate"][name] = []
        for k in STEPS:
            meth = build_methods(p, REPO_ROOT, ds, [name])[name]
            meth.estimate_steps = k
            df = run_episodes(p, meth, seeds, desc=f"{name} estimate_steps={k}")
            out["success_rate"][name].append(float(df["success"].mean()))
    if methods is not None and path.is_file():  # merge with the other methods' rows
        old = json.loads(path.read_text())
        if old.get("n_throws") == n and old.get("estimate_steps") == STEPS:
            for k, v in old["success_rate"].items():
                if k in METHODS and k not in out["success_rate"]:
                    out["success_rate"][k] = v
    out["success_rate"] = {k: out["success_rate"][k] for k in METHODS if k in out["success_rate"]}
    out["best_estimate_steps"] = best_windows(out)
    print(f"estimate_steps: {STEPS} ({n} validation throws)")
    for name, r in out["success_rate"].items():
        print(f"{name:<12}", " ".join(f"{100 * v:5.1f}" for v in r))
    print("best window per method:", out["best_estimate_steps"])
    write_json(path, out)
    return out


if __name__ == "__main__":
    n_arg = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    main(n_arg, sys.argv[2].split(",") if len(sys.argv) > 2 else None)
