"""Can a softer reward make the residual policy beat its base on force?  Short-budget trials.

Trains PPO (paper-profile settings otherwise) for the same short budget under reward variants
that make a soft catch worth more, and compares each best-by-validation policy with the
zero-action base (the giving scripted planner alone) on validation throws with their own seed
(never the test throws): success and mean peak force of the episodes with contact.  A short
budget shows which way a reward moves the trade between capture and force, not the level the
full run reaches (its best checkpoint: ``metrics/train.json``, ``best_step``).  Usage:
``python studies/reward_trials.py [steps [n_throws]]``;
writes ``studies/results/reward_trials.json``.
"""

from __future__ import annotations

import sys

import harness
import torch

from kinocatch.methods.policy import ZeroActionMethod
from kinocatch.params import load_params, policy_params

# the reward as it stood when the study ran (params now hold the give-paying reward that
# direct_give.md chose); every variant starts from it, so a rerun measures what the page says
EARLIER = {
    "reward.success_impact_share": 0.5,
    "reward.gentle_force_n": [25.0, 50.0],
    "reward.weights.contact_speed": 2.0,
    "reward.weights.vel": 0.5,
}

VARIANTS = {
    "committed": {},  # the reward of the time, unchanged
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


# the trials train the residual policy, as when the reward was chosen (the direct policy
# trains with the same reward)
RESIDUAL = {"train.action_mode": "residual", "train.fit_obs": False}


def main(steps: int = 200_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    seeds = harness.validation_seeds(n)
    p0 = policy_params(load_params(profile="paper"), "residual")
    out = {"steps": steps, "n_throws": n, "seed": harness.VALIDATION_SEED, "variants": {}}
    out["zero_action"] = harness.run(p0, ZeroActionMethod(p0), seeds, progress=False)
    for name, overrides in VARIANTS.items():
        res = harness.short_trial(RESIDUAL | EARLIER | overrides, steps, seeds)
        out["variants"][name] = res | {"overrides": overrides}
    print(f"{'':<30} success  peak force (N)  ({n} validation throws, {steps} steps)")
    rows = {"zero-action base": out["zero_action"]} | out["variants"]
    for name, r in rows.items():
        print(f"{name:<30} {100 * r['success_rate']:6.1f}  {r['peak_contact_force_n']:6.2f}")
    # what params hold now for the keys the variants change (direct_give.md decided them)
    r = p0.reward
    kept = {
        "reward.success_impact_share": r.success_impact_share,
        "reward.gentle_force_n": list(r.gentle_force_n),
        "reward.weights.contact_speed": r.weights.contact_speed,
    }
    harness.write_results("reward_trials", out, kept)
    return out


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:3]]
    main(*args)
