"""Choose each planning method's query schedule (``evaluate.plan_steps``) on validation throws.

A planning method queries its planner at a list of control steps, each time on the
least-squares launch-state fit of every object observation so far.  A late first query leaves
the arm too little time; an early one plans from a noisy estimate, which later queries can
refine.  This sweeps candidate schedules for every planning method on validation throws with
their own seed (never the test throws); ``evaluate.plan_steps`` and
``evaluate.plan_steps_per_method`` hold the chosen ones (the best schedule per method, the
earliest listed on ties).  Usage: ``python studies/validation_sweep.py [n_throws [methods]]``
(``methods`` comma-separated: sweep only those and merge them into the existing results, so
two processes can share the work); writes ``studies/results/validation_sweep.json``.
Uses the committed paper-profile artifacts.
"""

from __future__ import annotations

import json
import sys

import harness
import torch
from harness import SCHEDULES, VALIDATION_SEED

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds

SEED = VALIDATION_SEED
METHODS = ["ours", "ours_replan", "nearest", "promp", "online_opt"]
ONE_QUERY = {"online_opt"}  # an IPOPT solve per query: only single-query schedules are swept


def schedules_of(name: str) -> list[list[int]]:
    return [s for s in SCHEDULES if len(s) == 1] if name in ONE_QUERY else SCHEDULES


def best_schedules(out: dict) -> dict[str, list[int]]:
    """Per method, the schedule :func:`harness.best_row` keeps (the most validation catches)."""
    return {m: harness.best_row(r)["plan_steps"] for m, r in out["success_rate"].items()}


def main(n: int = 100, methods: list[str] | None = None) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    path = harness.RESULTS / "validation_sweep.json"
    out = {"n_throws": n, "seed": SEED, "schedules": SCHEDULES, "success_rate": {}}
    for name in methods or METHODS:
        out["success_rate"][name] = []
        done: dict[int, dict] = {}  # a replanning method: its result per first query step
        for steps in schedules_of(name):
            # through the params, so that a method rebuilt on a Ray worker has the schedule too
            per_method = {**p.evaluate.plan_steps_per_method, name: steps}
            ps = load_params(
                profile="paper", overrides={"evaluate.plan_steps_per_method": per_method}
            )
            meth = build_methods(ps, REPO_ROOT, ds, [name])[name]
            assert meth.plan_steps == steps
            if getattr(meth, "replan", False) and steps[0] in done:
                # it re-queries every step after the first query: only the first step matters,
                # so every schedule with this first step is the same run
                res = done[steps[0]]
            else:
                res = harness.run(ps, meth, seeds, desc=f"{name} plan_steps={steps}")
                done[steps[0]] = res
            row = {"plan_steps": steps, **res}
            out["success_rate"][name].append(row)
    if methods is not None and path.is_file():  # merge with the other methods' rows
        old = json.loads(path.read_text())
        if old.get("n_throws") == n and old.get("schedules") == SCHEDULES:
            for k, v in old["success_rate"].items():
                if k in METHODS and k not in out["success_rate"]:
                    out["success_rate"][k] = v
    out["success_rate"] = {k: out["success_rate"][k] for k in METHODS if k in out["success_rate"]}
    out["best_plan_steps"] = best_schedules(out)
    print(f"success (%) per plan_steps schedule ({n} validation throws)")
    for name, r in out["success_rate"].items():
        print(
            f"{name:<12}",
            "  ".join(f"{row['plan_steps']}: {100 * row['success_rate']:.1f}" for row in r),
        )
    print("best schedule per method:", out["best_plan_steps"])
    chose = {"evaluate.plan_steps_per_method": out["best_plan_steps"]}
    harness.write_results("validation_sweep", out, chose)
    return out


if __name__ == "__main__":
    n_arg = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    main(n_arg, sys.argv[2].split(",") if len(sys.argv) > 2 else None)
