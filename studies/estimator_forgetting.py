"""How should the planning methods' launch-state fit let go of readings that were wrong?

The methods that re-query or re-plan (``ours``, ``ours_replan``, ``online_opt``, ...) fit the
launch state to every object reading so far.  When the first readings are wrong (the
sensitivity reading ``window_24``: the launch reading and the next 24, about half the flight),
a fit that weighs every reading alike keeps the error until contact.  With
``evaluate.fit_forgetting`` < 1 a reading of age ``a`` weighs ``forgetting^a``, so the wrong
start fades as clean readings come in, at the price of a noisier fit from fewer effective
readings; with ``evaluate.fit_reset_sigma`` the fit notices when ``fit_reset_count`` readings in
a row lie farther than that many noise levels from its prediction and restarts from them, and
is otherwise the plain fit.  This runs ``ours_replan`` and ``ours`` on the studies' validation
throws, clean (Table I's randomization) and under ``window_24`` at the largest error, for each
estimator of :data:`VARIANTS`.

The rule: keep the plain fit unless an estimator raises ``ours_replan``'s ``window_24``
success while its clean success and ``ours``' clean success each stay within
:data:`CLEAN_SLACK` of the plain fit's on these throws; among such estimators the one with the
highest ``window_24`` success (the earlier listed on ties).

Usage: ``python studies/estimator_forgetting.py [n_throws [variants]]``; writes
``studies/results/estimator_forgetting.json``.
"""

from __future__ import annotations

import functools
import sys

import harness
import torch

from kinocatch.evaluation.sensitivity import PerturbedPerception
from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import EpisodeJob, run_episode_jobs

# the estimators tried: every reading alike (the committed fit), forgetting, and the restart on
# disagreement at two thresholds (noise levels of the observation randomization)
VARIANTS = {
    "plain": {},
    "forget_0.9": {"evaluate.fit_forgetting": 0.9},
    "reset_4sigma": {"evaluate.fit_reset_sigma": 4.0},
    "reset_3sigma": {"evaluate.fit_reset_sigma": 3.0},
}
METHODS = ["ours_replan", "ours"]
CLEAN_SLACK = 0.02
READING = "window_24"


def choose(rows: list[dict]) -> dict:
    """The rule of the module docstring; ``rows[0]`` is the committed fit."""
    base = rows[0]
    r = harness.best_row(
        rows,
        score=lambda r: r["window_24"]["ours_replan"],
        force=None,  # the rows keep success rates only
        allowed=lambda r: (
            r["window_24"]["ours_replan"] > base["window_24"]["ours_replan"]
            and all(r["clean"][m] >= base["clean"][m] - CLEAN_SLACK for m in METHODS)
        ),
    )
    return (base if r is None else r)["overrides"]


def main(n: int = 150, names: list[str] | None = None) -> dict:
    torch.set_num_threads(1)
    names = names or list(VARIANTS)
    seeds = harness.validation_seeds(n)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    rows = []
    for variant in names:
        p = load_params(overrides=VARIANTS[variant])
        s = p.sensitivity
        methods = build_methods(p, REPO_ROOT, ds, METHODS)
        wrap = functools.partial(
            PerturbedPerception,
            level=1.0,
            pos_max_m=s.pos_max_m,
            vel_max_m_s=s.vel_max_m_s,
            salt=1000 + s.n_levels - 1,
            bias_steps=s.bias_steps(READING),
        )
        row = {"variant": variant, "overrides": VARIANTS[variant], "clean": {}, READING: {}}
        for name, meth in methods.items():
            clean, off = run_episode_jobs(
                p, meth, [EpisodeJob(seeds), EpisodeJob(seeds, wrap=wrap)], desc=f"{name} {variant}"
            )
            row["clean"][name] = float(clean["success"].mean())
            row[READING][name] = float(off["success"].mean())
        print(row)
        rows.append(row)
    chose = {
        "evaluate.fit_forgetting": 1.0,
        "evaluate.fit_reset_sigma": None,
        "evaluate.fit_reset_count": 3,
        **choose(rows),
    }
    harness.write_results(
        "estimator_forgetting",
        {"n_throws": n, "rows": rows, "rule_clean_slack": CLEAN_SLACK},
        chose,
    )
    print(f"chose {chose}")
    return {"rows": rows, "chose": chose}


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 150
    main(n, sys.argv[2].split(",") if len(sys.argv) > 2 else None)
