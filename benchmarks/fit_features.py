"""Does the residual policy beat its base when it sees what the base plans from?  A short trial.

The residual policy observes the latest propagated object reading; its base, the scripted
interceptor, replans on the least-squares launch fit of every reading so far.  So the policy
knows less about the object than the part it corrects.  ``train.residual_fit_obs`` appends
the fit to the policy's observation: the fitted object state now minus the reading, and the
fit's closest approach relative to the palm with its time to go
(:data:`kinocatch.learn.actions.N_FIT_FEATURES` more entries).  This trial trains PPO for a
short budget (paper-profile settings otherwise), with and without the features, and compares
each best-by-validation policy with the zero-action base on validation throws with their own
seed (never the test throws).  Usage: ``python benchmarks/fit_features.py [steps [n_throws]]``;
writes ``benchmarks/results/fit_features.json``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import torch
from reward_trials import N_SELECT, summarize
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.learn.training import train
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes


def main(steps: int = 200_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    seeds = episode_seeds(n, VALIDATION_SEED)
    overrides = {
        "train.eval_every": 50_000,
        "train.checkpoint_every": steps,
        "train.n_val_throws": N_SELECT,
    }
    out = {"steps": steps, "n_throws": n, "seed": VALIDATION_SEED, "variants": {}}
    p = load_params(profile="paper", overrides=overrides)
    out["zero_action"] = summarize(run_episodes(p, ZeroActionMethod(p), seeds, progress=False))
    for name, fit_obs in (("readings", False), ("readings_and_fit", True)):
        p = load_params(profile="paper", overrides=overrides | {"train.residual_fit_obs": fit_obs})
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            hist, _ = train(p, Path(tmp) / "ckpt", Path(tmp) / "policy", steps, progress=False)
            policy = PolicyMethod.load(Path(tmp) / "policy", p)
            res = summarize(run_episodes(p, policy, seeds, progress=False))
        res |= {"best_step": int(hist.best_step), "wall_s": time.perf_counter() - t0}
        out["variants"][name] = res
        print(name, res, flush=True)
    print(f"{'':<24} success  peak force (N)  ({n} validation throws, {steps} steps)")
    for name, r in ({"zero-action base": out["zero_action"]} | out["variants"]).items():
        print(f"{name:<24} {100 * r['success_rate']:6.1f}  {r['peak_contact_force_n']:6.2f}")
    write_json(REPO_ROOT / "benchmarks" / "results" / "fit_features.json", out)
    return out


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
