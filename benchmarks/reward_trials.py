"""Can a softer reward make the residual policy beat its base on force?  Short-budget trials.

Trains PPO (paper-profile settings otherwise) for the same short budget under reward variants
that make a soft catch worth more, and compares each best-by-validation policy with the
zero-action base (the giving scripted planner alone) on validation throws with their own seed
(never the test throws): success and mean peak force of the episodes with contact.  A short
budget shows which way a reward moves the trade between capture and force, not the level the
full run reaches (its best checkpoint: ``metrics/train.json``, ``best_step``).  Usage:
``python benchmarks/reward_trials.py [steps [n_throws]]``;
writes ``benchmarks/results/reward_trials.json``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.learn.training import train
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

VARIANTS = {
    "committed": {},
    "all_bonus_soft": {  # the whole success bonus scales with softness, full at 25 N, none at 45
        "reward.success_impact_share": 1.0,
        "reward.gentle_force_n": [25.0, 45.0],
    },
    "all_bonus_soft_contact_speed": {  # ... full at 20 N, none at 40, and 3x the contact term
        "reward.success_impact_share": 1.0,
        "reward.gentle_force_n": [20.0, 40.0],
        "reward.weights.contact_speed": 6.0,
    },
}


def summarize(df) -> dict:
    touched = df[df["peak_contact_force_n"] > 0]
    return {
        "success_rate": float(df["success"].mean()),
        "peak_contact_force_n": float(touched["peak_contact_force_n"].mean()),
        "rel_contact_speed_m_s_median": float(np.median(touched["rel_contact_speed_m_s"])),
    }


# throws of train.val_seed that pick each trial's checkpoint: fixed here, so the trials keep
# their design when the full run's train.n_val_throws changes
N_SELECT = 150


def short_trial(overrides: dict, steps: int, seeds, summarize_fn) -> dict:
    """Train PPO for ``steps`` with ``overrides`` (paper profile otherwise), checkpoint kept on
    :data:`N_SELECT` validation throws, and summarize the kept policy on ``seeds``."""
    p = load_params(
        profile="paper",
        overrides={
            **overrides,
            "train.eval_every": 50_000,
            "train.checkpoint_every": steps,
            "train.n_val_throws": N_SELECT,
        },
    )
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        hist, _ = train(p, Path(tmp) / "ckpt", Path(tmp) / "policy", steps, progress=False)
        policy = PolicyMethod.load(Path(tmp) / "policy", p)
        res = summarize_fn(run_episodes(p, policy, seeds, progress=False))
    return res | {"best_step": int(hist.best_step), "wall_s": time.perf_counter() - t0}


def main(steps: int = 200_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    seeds = episode_seeds(n, VALIDATION_SEED)
    p0 = load_params(profile="paper")
    out = {"steps": steps, "n_throws": n, "seed": VALIDATION_SEED, "variants": {}}
    out["zero_action"] = summarize(run_episodes(p0, ZeroActionMethod(p0), seeds, progress=False))
    for name, overrides in VARIANTS.items():
        res = short_trial(overrides, steps, seeds, summarize)
        out["variants"][name] = res | {"overrides": overrides}
    print(f"{'':<30} success  peak force (N)  ({n} validation throws, {steps} steps)")
    rows = {"zero-action base": out["zero_action"]} | out["variants"]
    for name, r in rows.items():
        print(f"{name:<30} {100 * r['success_rate']:6.1f}  {r['peak_contact_force_n']:6.2f}")
    write_json(REPO_ROOT / "benchmarks" / "results" / "reward_trials.json", out)
    return out


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:3]]
    main(*args)
