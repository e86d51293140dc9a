"""Does the residual policy beat its base when it sees what the base plans from?  A short trial.

The residual policy observes the latest propagated object reading; its base, the scripted
interceptor, replans on the least-squares launch fit of every reading so far.  So the policy
knows less about the object than the part it corrects.  ``train.residual_fit_obs`` appends
the fit to the policy's observation: the fitted object state now minus the reading, and the
fit's closest approach relative to the palm with its time to go
(:data:`kinocatch.learn.actions.N_FIT_FEATURES` more entries).  This trial trains PPO for a
short budget (paper-profile settings otherwise), with and without the features, and compares
each best-by-validation policy with the zero-action base on validation throws with their own
seed (never the test throws).  Usage: ``python studies/fit_features.py [steps [n_throws]]``;
writes ``studies/results/fit_features.json``.
"""

from __future__ import annotations

import sys

import harness
import torch

from kinocatch.methods.policy import ZeroActionMethod
from kinocatch.params import load_params, policy_params

RESIDUAL = {"train.action_mode": "residual", "train.fit_obs": False}


def main(steps: int = 200_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    seeds = harness.validation_seeds(n)
    out = {"steps": steps, "n_throws": n, "seed": harness.VALIDATION_SEED, "variants": {}}
    p = policy_params(load_params(profile="paper"), "residual")
    out["zero_action"] = harness.run(p, ZeroActionMethod(p), seeds, progress=False)
    for name, fit_obs in (("readings", False), ("readings_and_fit", True)):
        res = harness.short_trial(RESIDUAL | {"train.residual_fit_obs": fit_obs}, steps, seeds)
        out["variants"][name] = res
        print(name, res, flush=True)
    print(f"{'':<24} success  peak force (N)  ({n} validation throws, {steps} steps)")
    for name, r in ({"zero-action base": out["zero_action"]} | out["variants"]).items():
        print(f"{name:<24} {100 * r['success_rate']:6.1f}  {r['peak_contact_force_n']:6.2f}")
    harness.write_results("fit_features", out, {"train.residual_fit_obs": True})
    return out


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
