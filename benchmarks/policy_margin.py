"""How far the trained policy stands above its zero-action base, on many throws.

Issue 16 asks the learned policy to beat its non-learned part (the residual's zero action: the
base planner alone) by 6 points of success or 10 % less mean peak force on the 300 test throws,
where each success rate has a 95 % interval about four points wide on each side.  This rolls
the policy and its zero-action base out on the same ``n_throws`` validation throws (seed
``VALIDATION_SEED``, never the test throws) and gives the paired differences with bootstrap
intervals over throws, so the margin the policy really has is known to a point or so.

On the throws both catch it also compares how hard they catch (``both_caught``): whether the
policy's extra force comes from the extra throws it catches or from catching the same throws
harder.

Usage: ``python benchmarks/policy_margin.py [n_throws [policy_dir [label]]]``.  With the
committed policy (``models/policy``, the default) it writes
``benchmarks/results/policy_margin.json``; for another folder (a training run that was not
kept, e.g. from ``dvc exp run -S train.select_by=success``) it writes
``benchmarks/results/policy_margin_<label>.json`` when a label is given, else prints only.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.evaluation.statistics import check_same_throws, contact_forces, paired_difference
from kinocatch.io import write_json
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.report.claims import MARGIN_FORCE_FRACTION, MARGIN_SUCCESS_POINTS
from kinocatch.runtime.episodes import episode_seeds, run_episodes

N_BOOT = 2000
BOOT_SEED = 7


def paired_margin(policy, base, n_boot: int = N_BOOT, seed: int = BOOT_SEED) -> dict:
    """Policy minus base over the same throws: success (points), mean peak force over the
    episodes with contact (N, and as a fraction of the base's), each with a 95 % bootstrap
    interval that resamples the throws (both methods' rows together)."""
    check_same_throws(policy, base)
    s_p, s_b = (d["success"].to_numpy(dtype=float) for d in (policy, base))
    f_p, f_b = contact_forces(policy), contact_forces(base)
    out = {}
    for key, a, b, rel, scale in (
        ("success_points", s_p, s_b, False, 100.0),
        ("force_n", f_p, f_b, False, 1.0),
        ("force_fraction", f_p, f_b, True, 1.0),
    ):
        d, lo, hi = paired_difference(a, b, n_boot, seed, relative=rel)
        out[key], out[f"{key}_ci95"] = d * scale, [lo * scale, hi * scale]
    return out


def both_caught(policy, base, n_boot: int = N_BOOT, seed: int = BOOT_SEED) -> dict:
    """On the throws that both catch: the policy's mean peak force and relative contact speed
    minus the base's, with paired 95 % bootstrap intervals (same catch, harder or softer?)."""
    both = policy["success"].to_numpy(dtype=bool) & base["success"].to_numpy(dtype=bool)
    out: dict = {"n_throws": int(both.sum())}
    for key in ("peak_contact_force_n", "rel_contact_speed_m_s"):
        a, b = (d[key].to_numpy(dtype=float)[both] for d in (policy, base))
        d, lo, hi = paired_difference(a, b, n_boot, seed)
        out[key] = {"policy": float(a.mean()), "base": float(b.mean()), "diff": d, "ci95": [lo, hi]}
    return out


def summary(df) -> dict:
    return {
        "success_rate": float(df["success"].mean()),
        "peak_contact_force_n": float(np.nanmean(contact_forces(df))),
    }


def main(n_throws: int, policy_dir: Path, label: str | None = None) -> dict:
    torch.set_num_threads(1)
    params = load_params(profile="paper")
    seeds = episode_seeds(n_throws, VALIDATION_SEED)
    policy = run_episodes(params, PolicyMethod.load(policy_dir, params), seeds, desc="policy")
    base = run_episodes(params, ZeroActionMethod(params), seeds, desc="zero action")
    cfg = json.loads((policy_dir / "config.json").read_text())
    res = {
        "n_throws": n_throws,
        "seed": VALIDATION_SEED,
        "policy_dir": str(policy_dir.relative_to(REPO_ROOT))
        if policy_dir.is_relative_to(REPO_ROOT)
        else str(policy_dir),
        "policy_num_timesteps": cfg.get("num_timesteps"),
        "policy_config_hash": cfg.get("config_hash"),
        "policy": summary(policy),
        "zero_action": summary(base),
        "margin": paired_margin(policy, base),
        "both_caught": both_caught(policy, base),
        "goal": {"success_points": MARGIN_SUCCESS_POINTS, "force_fraction": -MARGIN_FORCE_FRACTION},
    }
    print(json.dumps(res, indent=1))
    results = REPO_ROOT / "benchmarks" / "results"
    if policy_dir.resolve() == (REPO_ROOT / "models" / "policy").resolve():
        write_json(results / "policy_margin.json", res)
    elif label:
        write_json(results / f"policy_margin_{label}.json", {**res, "label": label})
    return res


if __name__ == "__main__":
    n_arg = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    dir_arg = Path(sys.argv[2]).resolve() if len(sys.argv) > 2 else REPO_ROOT / "models" / "policy"
    main(n_arg, dir_arg, sys.argv[3] if len(sys.argv) > 3 else None)
