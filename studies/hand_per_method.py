"""How far should the compliant controller pre-shape the hand for each reference method?

``control.preshape_synergy`` was chosen for ``ours`` (``hand_closure.py``), and every reference
method's fingers are that controller's. The other planners (``nearest``, ``promp``,
``online_opt``) approach the object along other paths, and ``online_opt`` caught less under the
pre-shape chosen for ``ours``. This runs each of them, on validation throws (never the test
throws), under each pre-shape of :data:`PRESHAPES` (the closing rule unchanged) and keeps per
method the rule of ``hand_closure.py``: the setting it catches most with, the lower mean peak
force on ties, then the first listed. ``params.yaml`` holds the choices in
``control.preshape_per_method`` (a test checks); ``ours`` and its variants keep
``control.preshape_synergy``.

    python studies/hand_per_method.py [n_throws [methods [preshapes]]]

(comma-separated lists); writes ``studies/results/hand_per_method.json``.
"""

from __future__ import annotations

import sys

import harness
import torch
from harness import PRESHAPES, VALIDATION_SEED, best_row

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params

METHODS = ["nearest", "promp", "online_opt"]


def best_preshape(rows: list[dict]) -> float:
    """The rule of the module docstring over one method's rows."""
    return best_row(rows)["preshape_synergy"]


def main(n: int, methods: list[str], preshapes: list[float]) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = harness.validation_seeds(n)
    out = {
        "n_throws": n,
        "seed": VALIDATION_SEED,
        "dataset_hash": ds.content_hash(),
        "preshapes": preshapes,
        "methods": {},
    }
    for name in methods:
        rows = []
        for pre in preshapes:
            pp = p.model_copy(
                update={
                    "control": p.control.model_copy(
                        update={"preshape_synergy": pre, "preshape_per_method": {}}
                    )
                }
            )
            meth = build_methods(pp, REPO_ROOT, ds, [name])[name]
            res = harness.run(pp, meth, seeds, desc=f"{name}, pre-shape {pre:g}")
            rows.append({"preshape_synergy": pre, **res})
            print(
                f"{name}, pre-shape {pre:g}: {res['success_rate']:.1%} at "
                f"{res['peak_contact_force_n']:.1f} N",
                flush=True,
            )
        out["methods"][name] = {"settings": rows, "best": best_preshape(rows)}
    chose = {"control.preshape_per_method": {k: v["best"] for k, v in out["methods"].items()}}
    print("best:", chose)
    harness.write_results("hand_per_method", out, chose)
    return out


if __name__ == "__main__":
    a = sys.argv[1:]
    main(
        int(a[0]) if a else 300,
        a[1].split(",") if len(a) > 1 else METHODS,
        harness.floats(a[2]) if len(a) > 2 else PRESHAPES,
    )
