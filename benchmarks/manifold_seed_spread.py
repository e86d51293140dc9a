"""How much do closed-loop results depend on the manifold's training seed?

Fits the ``ours`` manifold of the paper profile again with other seeds (same data, same
hyper-parameters; only the initialization and batch order change), then runs ``ours`` and
``ours_replan`` with each fit on validation throws with their own seed (never the test throws),
next to the committed model.  Held-out RMSE barely moves between seeds; task success moves more.
Usage: ``python benchmarks/manifold_seed_spread.py [n_seeds] [n_throws]``; writes
``benchmarks/results/manifold_seed_spread.json``.  Uses the committed paper-profile artifacts
(the models are fitted into a temporary directory).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import fit, heldout_metrics, split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.model import ManifoldModel
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.env import CatchEnv

SEED = VALIDATION_SEED
METHODS = ["ours", "ours_replan"]


def evaluate(p, root: Path, ds, seeds) -> dict[str, float]:
    out = {}
    for name, meth in build_methods(p, root, ds, METHODS).items():
        out[name] = float(run_episodes(p, meth, seeds, desc=name)["success"].mean())
    return out


def main(n_seeds: int = 3, n: int = 100) -> dict:
    p = load_params(profile="paper")
    M = p.manifold
    torch.set_num_threads(M.torch_threads)
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    # the limits the committed fit used (stored with its weights)
    lim = ManifoldModel.load(REPO_ROOT / "models" / "manifold" / "ours").lim
    ix = CatchEnv(p, variants=None).scene.ix
    fk = ArmFK.palm(ix)  # the fit's palm term
    tr, va, te = split_indices(len(ds), M.val_fraction, M.test_fraction, M.split_seed)
    seeds = episode_seeds(n, SEED)
    rows = [{"fit_seed": f"{p.seed} (committed)", **evaluate(p, REPO_ROOT, ds, seeds)}]
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "models").mkdir()
        os.symlink(REPO_ROOT / "models" / "policy", root / "models" / "policy")
        for s in range(p.seed + 1, p.seed + 1 + n_seeds):
            model, _ = fit(ds, M, lim, tr, va, use_geo=True, seed=s, fk=fk)
            model.save(root / "models" / "manifold" / "ours")
            r = heldout_metrics(model, ds, te)
            rows.append(
                {
                    "fit_seed": s,
                    "rec_rmse_q_rad": r["rec_rmse_q_rad"],
                    "gen_rmse_q_rad": r["gen_rmse_q_rad"],
                    **evaluate(p, root, ds, seeds),
                }
            )
    out = {"n_throws": n, "seed": SEED, "runs": rows}
    print(f"{'fit seed':<16} {'gen RMSE':>9} " + " ".join(f"{m:>12}" for m in METHODS))
    for r in rows:
        g = f"{r['gen_rmse_q_rad']:.4f}" if "gen_rmse_q_rad" in r else "-"
        print(f"{r['fit_seed']!s:<16} {g:>9} " + " ".join(f"{100 * r[m]:11.1f}%" for m in METHODS))
    write_json(REPO_ROOT / "benchmarks" / "results" / "manifold_seed_spread.json", out)
    return out


if __name__ == "__main__":
    a = [int(x) for x in sys.argv[1:]]
    main(*a)
