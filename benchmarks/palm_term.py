"""Choose the manifold's palm-position term (``manifold.w_palm``, ``manifold.palm_window``).

The joint-space reconstruction loss treats every joint alike, so the decoded catch pose can
sit a few centimetres from where the data put the palm, which is as much as the launch-state
estimate's error.  The palm term adds, at the samples of ``palm_window`` around the catch
sample, the squared distance between the decoded palm and the data's palm (differentiable
kinematics, :class:`kinocatch.manifold.fk_torch.ArmFK`).  For each candidate setting this fits
the ``ours`` manifold on the committed dataset (same split and seed as the fit_manifold stage),
reports its held-out palm error at the catch, and runs ``ours`` (its committed query schedule)
on validation throws (their own seed, never the test throws).  Usage:
``python benchmarks/palm_term.py [n_throws]``; writes ``benchmarks/results/palm_term.json``.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import fit, heldout_metrics, split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.model import Limits
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.env import CatchEnv

SEED = VALIDATION_SEED
# (w_palm, palm_window): off, then the catch neighbourhood growing towards the approach
SETTINGS = [
    (0.0, (0, 0)),
    (0.05, (-4, 3)),
    (0.2, (-4, 3)),
    (0.05, (-10, 3)),
    (0.1, (-10, 3)),
    (0.2, (-10, 3)),
    (0.1, (-16, 3)),
    (0.05, (-20, 5)),
]


def palm_and_limits(p) -> tuple[ArmFK, Limits]:
    """The palm kinematics and joint limits the fit_manifold stage fits with."""
    ix = CatchEnv(p, variants=None).scene.ix
    return ArmFK.palm(ix), Limits.of_arm(ix, p)


def best_setting(rows: list[dict]) -> dict:
    """The setting with the highest validation success (the earliest listed on ties)."""
    row = max(rows, key=lambda r: (r["success_rate"], -rows.index(r)))
    return {"w_palm": row["w_palm"], "palm_window": row["palm_window"]}


def main(n: int = 200) -> dict:
    p = load_params(profile="paper")
    torch.set_num_threads(p.manifold.torch_threads)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    fk, lim = palm_and_limits(p)
    m = p.manifold
    tr, va, te = split_indices(len(ds), m.val_fraction, m.test_fraction, m.split_seed)
    seeds = episode_seeds(n, SEED)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (w, window) in enumerate(SETTINGS):
            cfg = m.model_copy(update={"w_palm": w, "palm_window": window})
            model, _ = fit(ds, cfg, lim, tr, va, use_geo=True, seed=p.seed, fk=fk)
            root = Path(tmp) / f"setting_{k}"  # `ours` needs only its manifold from the root
            model.save(root / "models" / "manifold" / "ours")
            held = heldout_metrics(model, ds, te, fk=fk)
            torch.set_num_threads(1)
            meth = build_methods(p, root, ds, ["ours"])["ours"]
            df = run_episodes(p, meth, seeds, desc=f"ours w_palm={w} window={list(window)}")
            torch.set_num_threads(m.torch_threads)
            touched = df["first_contact_time_s"].notna()
            row = {
                "w_palm": w,
                "palm_window": list(window),
                "gen_palm_error_tc_m": held["gen_palm_error_tc_m"],
                "rec_palm_error_tc_m": held["rec_palm_error_tc_m"],
                "gen_rmse_q_rad": held["gen_rmse_q_rad"],
                "success_rate": float(df["success"].mean()),
                "peak_contact_force_n": float(df.loc[touched, "peak_contact_force_n"].mean()),
            }
            print(row, flush=True)
            rows.append(row)
    out = {"n_throws": n, "seed": SEED, "method": "ours", "settings": rows}
    out["best"] = best_setting(rows)
    write_json(REPO_ROOT / "benchmarks" / "results" / "palm_term.json", out)
    return out


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:2]))
