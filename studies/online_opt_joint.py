"""``online_opt``'s query window and hand pre-shape searched together, on validation throws.

``validation_sweep.py`` chooses a method's schedule under its pre-shape, ``hand_per_method.py``
its pre-shape under its schedule. For ``online_opt`` the two, taken one at a time, cycle among
settings that tie within the noise (``docs/experiments/query_schedules.md``). This runs every
pair of a single-query window (``validation_sweep.py``'s single-query schedules) and a pre-shape
(``hand_per_method.py``'s) on the studies' validation throws (never the test throws) and keeps
the pair it catches most with, the lower mean peak force on ties, then the first listed.

    python studies/online_opt_joint.py [n_throws]

writes ``studies/results/online_opt_joint.json``. ``online_opt`` has no learned part; the
dataset is loaded only because the method registry takes one.
"""

from __future__ import annotations

import sys

import harness
import torch
from harness import PRESHAPES, SCHEDULES, best_row

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params

METHOD = "online_opt"
WINDOWS = [s for s in SCHEDULES if len(s) == 1]


def best_pair(rows: list[dict]) -> dict:
    """The rule of the module docstring (``hand_per_method.py``'s, over the pairs)."""
    r = best_row(rows)
    return {"plan_steps": r["plan_steps"], "preshape_synergy": r["preshape_synergy"]}


def main(n: int) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = harness.validation_seeds(n)
    rows = []
    for steps in WINDOWS:
        for pre in PRESHAPES:
            ps = load_params(
                profile="paper",
                overrides={
                    "evaluate.plan_steps_per_method": {
                        **p.evaluate.plan_steps_per_method,
                        METHOD: steps,
                    },
                    "control.preshape_per_method": {
                        **p.control.preshape_per_method,
                        METHOD: pre,
                    },
                },
            )
            meth = build_methods(ps, REPO_ROOT, ds, [METHOD])[METHOD]
            res = harness.run(ps, meth, seeds, desc=f"{METHOD} {steps} pre-shape {pre:g}")
            rows.append({"plan_steps": steps, "preshape_synergy": pre, **res})
            print(
                f"{METHOD} {steps}, pre-shape {pre:g}: {res['success_rate']:.1%} at "
                f"{res['peak_contact_force_n']:.1f} N",
                flush=True,
            )
    best = best_pair(rows)
    out = {
        "n_throws": n,
        "seed": harness.VALIDATION_SEED,
        "method": METHOD,
        "settings": rows,
        "best": best,
    }
    print("best:", best)
    chose = {
        f"evaluate.plan_steps_per_method.{METHOD}": best["plan_steps"],
        f"control.preshape_per_method.{METHOD}": best["preshape_synergy"],
    }
    harness.write_results("online_opt_joint", out, chose)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 150)
