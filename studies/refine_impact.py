"""Impact-aware latent refinement: does asking the manifold for a gentler catch lower the force?

The paper's online search minimizes, over the latent, a cost that "measures interception and
impact quality". ``ours_refined`` minimizes the interception error (and the velocity-limit
excess); ``manifold.refine_impact_weight`` adds the squared speed of the predicted object
relative to the reference's palm at t_c, so the natural-gradient steps move the latent towards
catches of the learned family that meet the object with a palm already moving along it.

This runs ``ours_refined`` on validation throws (never the test throws) for several weights
(and refinement step counts), with the committed paper-profile artifacts, and reports success,
the mean peak contact force (over episodes with contact, as Table I), the median relative
contact speed and its ratio to the incoming speed, beside ``ours`` (no refinement), and the
setting that :func:`best_setting` keeps (the lowest force that catches at least as often as
``ours``); ``params.yaml`` holds it (a test checks).
Usage: ``python studies/refine_impact.py [n_throws [weights [steps]]]`` (comma-separated
lists); writes ``studies/results/refine_impact.json``.
"""

from __future__ import annotations

import sys

import harness
import torch
from harness import VALIDATION_SEED

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds

WEIGHTS = [0.0, 1e-3, 3e-3, 5e-3, 1e-2]
STEPS = [3, 6]


def best_setting(out: dict) -> dict:
    """The rule: the lowest mean peak force among the settings that catch at least as often
    as ``ours`` on these throws; the first listed on ties."""
    floor = out["ours"]["success_rate"]
    r = harness.best_row(  # :func:`harness.best_row`, scoring the gentlest
        out["settings"],
        score=lambda row: -row["peak_contact_force_n"],
        allowed=lambda row: row["success_rate"] >= floor,
    )
    if r is None:
        return {}
    return {"refine_impact_weight": r["refine_impact_weight"], "refine_steps": r["refine_steps"]}


def _row(out: dict, weight: float, steps: int) -> dict | None:
    return next(
        (
            r
            for r in out["settings"]
            if (r["refine_impact_weight"], r["refine_steps"]) == (weight, steps)
        ),
        None,
    )


def run(name: str, seeds, overrides: dict) -> dict:
    p = load_params(profile="paper", overrides=overrides)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    meth = build_methods(p, REPO_ROOT, ds, [name])[name]
    return harness.run(p, meth, seeds, desc=f"{name} {overrides}")


def main(n: int, weights: list[float], steps: list[int]) -> dict:
    torch.set_num_threads(1)
    seeds = episode_seeds(n, VALIDATION_SEED)
    committed = load_params(profile="paper").manifold
    out = {
        "n_throws": n,
        "seed": VALIDATION_SEED,
        "committed": {
            "refine_impact_weight": committed.refine_impact_weight,
            "refine_steps": committed.refine_steps,
        },
        "ours": run("ours", seeds, {}),
        "settings": [],
    }
    for k in steps:
        for w in weights:
            ov = {"manifold.refine_impact_weight": w, "manifold.refine_steps": k}
            row = {"refine_impact_weight": w, "refine_steps": k, **run("ours_refined", seeds, ov)}
            out["settings"].append(row)
            print(
                f"steps {k} weight {w:g}: success {row['success_rate']:.1%}, force "
                f"{row['peak_contact_force_n']:.1f} N, rel. speed "
                f"{row['rel_contact_speed_m_s_median']:.2f} m/s"
            )
    out["best"] = best_setting(out)
    if out["best"]:  # the give the impact term adds: against the same steps without it
        kept = _row(out, out["best"]["refine_impact_weight"], out["best"]["refine_steps"])
        plain = _row(out, 0.0, out["best"]["refine_steps"])
        if plain is not None:
            out["refine_give_m_s"] = (
                plain["rel_contact_speed_m_s_median"] - kept["rel_contact_speed_m_s_median"]
            )
    print("best (lowest force catching at least as often as ours):", out["best"])
    o = out["ours"]
    print(f"ours: success {o['success_rate']:.1%}, force {o['peak_contact_force_n']:.1f} N")
    chose = {f"manifold.{k}": v for k, v in out["best"].items()}
    harness.write_results("refine_impact", out, chose)
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    main(
        int(a[0]) if a else 200,
        harness.floats(a[1]) if len(a) > 1 else WEIGHTS,
        [int(v) for v in a[2].split(",")] if len(a) > 2 else STEPS,
    )
