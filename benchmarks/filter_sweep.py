"""How strict should the dataset's impact-aware filter be?  Chosen by what `ours` does with it.

``benchmarks/dataset_filter.py`` turns a pair of quantiles into the filter's thresholds: among
the policy's successful catches on validation throws, the contact-speed ratio's and the peak
force's quantiles.  This sweeps that pair.  For each, it filters the build_dataset stage's own
rollouts (the committed policy on ``dataset.n_throws`` throws of ``dataset.seed``, rolled out
again here), fits the ``ours`` manifold on what is kept (the fit_manifold stage's settings,
split and seed), and runs ``ours`` (its committed query schedule) on validation throws (their
own seed, never the test throws).  A pair that keeps fewer than
``dataset.filter.min_trajectories`` is measured but not chosen.  The choice: the highest
validation success, the earliest listed on ties.  Usage:
``python benchmarks/filter_sweep.py [n_throws]``; writes ``benchmarks/results/filter_sweep.json``.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import torch
from dataset_filter import thresholds
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.learn.policy import PolicyMethod
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.fit import fit, heldout_metrics, split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.impact_filter import contact_ratio, impact_filter
from kinocatch.manifold.model import Limits
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.env import CatchEnv
from kinocatch.world.episodes import episode_seeds, run_episodes
from kinocatch.world.objects import make_variants

SEED = VALIDATION_SEED
# (ratio quantile, force quantile), None: that criterion left out; no filter, then stricter
SETTINGS = [(None, None), (0.9, 0.9), (0.75, 0.9), (None, 0.75), (0.75, 0.75)]


def best_setting(rows: list[dict]) -> dict | None:
    """The allowed pair with the highest validation success (the earliest listed on ties)."""
    allowed = [r for r in rows if r["enough"]]
    if not allowed:
        return None
    row = max(allowed, key=lambda r: (r["success_rate"], -rows.index(r)))
    return {"ratio_quantile": row["ratio_quantile"], "force_quantile": row["force_quantile"]}


def main(n: int = 200) -> dict:
    p = load_params(profile="paper")
    D, m = p.dataset, p.manifold
    torch.set_num_threads(1)
    policy = PolicyMethod.load(REPO_ROOT / "models" / "policy", p)
    val = run_episodes(p, policy, episode_seeds(300, SEED), desc="validation (thresholds)")
    ok = val["success"].to_numpy(dtype=bool)
    ratio_ok = contact_ratio(val)[ok]
    force_ok = val["peak_contact_force_n"].to_numpy(dtype=float)[ok]
    rec = kd.CommandRecorder(policy)
    episodes = run_episodes(p, rec, episode_seeds(D.n_throws, D.seed), desc="dataset rollouts")
    trajs = rec.arrays()
    variants = list(make_variants(p.objects))
    ix = CatchEnv(p, variants=None).scene.ix
    fk = ArmFK.palm(ix)
    lim = Limits(
        ix.arm_range[:, 0].copy(),
        ix.arm_range[:, 1].copy(),
        p.env.arm.vel_limit_rad_s,
        m.acc_limit_rad_s2,
    )
    seeds = episode_seeds(n, SEED)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (rq, fq) in enumerate(SETTINGS):
            chosen = thresholds(ratio_ok, force_ok, rq, fq)
            flt = impact_filter(episodes, D.filter.model_copy(update=chosen))
            ds = kd.build(episodes, trajs, D, variants, keep=flt.keep)
            tr, va, te = split_indices(len(ds), m.val_fraction, m.test_fraction, m.split_seed)
            torch.set_num_threads(m.torch_threads)
            model, _ = fit(ds, m, lim, tr, va, use_geo=True, seed=p.seed, fk=fk)
            held = heldout_metrics(model, ds, te, fk=fk)
            root = Path(tmp) / f"setting_{k}"  # `ours` needs only its manifold from the root
            model.save(root / "models" / "manifold" / "ours")
            torch.set_num_threads(1)
            meth = build_methods(p, root, ds, ["ours"])["ours"]
            df = run_episodes(p, meth, seeds, desc=f"ours, filter quantiles {rq}/{fq}")
            touched = df["first_contact_time_s"].notna()
            kept = episodes[flt.keep]
            row = {
                "ratio_quantile": rq,
                "force_quantile": fq,
                "thresholds": chosen,
                "n_trajectories": flt.n_kept,
                "enough": flt.n_kept >= D.filter.min_trajectories,
                "dataset_median_rel_contact_speed_m_s": float(
                    np.nanmedian(kept["rel_contact_speed_m_s"])
                ),
                "dataset_median_peak_force_n": float(np.nanmedian(kept["peak_contact_force_n"])),
                "gen_rmse_q_rad": held["gen_rmse_q_rad"],
                "gen_palm_error_tc_m": held["gen_palm_error_tc_m"],
                "success_rate": float(df["success"].mean()),
                "peak_contact_force_n": float(df.loc[touched, "peak_contact_force_n"].mean()),
                "peak_contact_force_n_successes": float(
                    df.loc[df["success"].astype(bool), "peak_contact_force_n"].mean()
                ),
            }
            print(row, flush=True)
            rows.append(row)
    out = {"n_throws": n, "seed": SEED, "method": "ours", "settings": rows}
    out["best"] = best_setting(rows)
    print("best:", out["best"])
    write_json(REPO_ROOT / "benchmarks" / "results" / "filter_sweep.json", out)
    return out


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:2]))
