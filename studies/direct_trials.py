"""Trial of one direct action interface at the full training budget (issue: the direct policy).

Trains PPO with ``train.action_mode=MODE`` and the launch-fit observation, paper-profile
settings otherwise (randomization on, all variants), validating on the validation throws every
``train.eval_every`` steps, and writes the learning and validation curves to
``studies/results/direct_trials_<MODE>.json``.  Its checkpoints go to
``checkpoints/direct_<MODE>/``: the interface chosen from the trials is the pipeline's policy,
and its train_rl stage resumes from the trial's last checkpoint (the same config hash) instead
of training it again.

Usage: ``python studies/direct_trials.py joint|cartesian [--steps N]``;
``--from-checkpoint`` writes the results file from the trial's newest checkpoint without
training (a trial stopped before its budget: ``complete`` is then false).
"""

from __future__ import annotations

import argparse
import json
import time

import harness

from kinocatch.learn.training import History, train
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.fanout import machine_info


def main(mode: str, steps: int | None, from_checkpoint: bool = False) -> dict:
    overrides = {"train.action_mode": mode, "train.fit_obs": True, "compute.workers": 1}
    if steps:
        overrides["train.total_timesteps"] = steps
    p = load_params(profile="paper", overrides=overrides)
    ckpt = REPO_ROOT / "checkpoints" / f"direct_{mode}"
    t0 = time.perf_counter()
    if from_checkpoint:
        last = sorted(ckpt.glob("step_*/history.json"))[-1]
        hist = History.from_json(json.loads(last.read_text()))
        done = int(last.parent.name.split("_")[1])
        summary = {
            "total_timesteps": done,
            "train_wall_s": hist.wall_s,
            "env_steps_per_s": done / max(hist.wall_s, 1e-9),
            "best_step": hist.best_step,
            "best_val_success_rate": hist.best_val_success,
        }
    else:
        hist, summary = train(
            p, ckpt, ckpt / "policy_out", progress=True, policy_method=PolicyMethod
        )
    out = {
        "action_mode": mode,
        "budget_timesteps": p.train.total_timesteps,
        "complete": summary["total_timesteps"] >= p.train.total_timesteps,
        "total_timesteps": summary["total_timesteps"],
        "wall_s": None if from_checkpoint else time.perf_counter() - t0,
        "train_wall_s": summary["train_wall_s"],
        "env_steps_per_s": summary["env_steps_per_s"],
        "best_step": summary["best_step"],
        "best_val_success_rate": summary["best_val_success_rate"],
        "final_val_success_rate": hist.val[-1]["val_success_rate"] if hist.val else None,
        "n_val_throws": p.train.n_val_throws,
        "validation": hist.val,
        "learning_curve": [
            {k: r[k] for k in ("step", "success_rate", "peak_force_n", "ep_return")}
            for r in hist.train
        ],
        "machine": machine_info(),
    }
    # one trial per interface: the choice between them is read off both files (the page)
    harness.write_results(f"direct_trials_{mode}", out, {})
    print(f"{mode}: best val success {out['best_val_success_rate']:.3f} at {out['best_step']}")
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("joint", "cartesian"))
    ap.add_argument("--steps", type=int, default=None)
    ap.add_argument("--from-checkpoint", action="store_true")
    a = ap.parse_args()
    main(a.mode, a.steps, a.from_checkpoint)
