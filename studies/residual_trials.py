"""Which part of the residual correction buys the policy's catches, and which its force?

Two measurements on validation throws (their own seed, never the test throws):

* ``policies``: the committed policy run with one part of its action zeroed (the joint
  corrections, the grasp-synergy correction or the give action), beside the whole policy and
  the zero-action base: success, mean peak force over the episodes with contact and the
  median relative contact speed over the incoming speed.  Each policy is kept under its label
  (joint scale and kept step), so the rows of an earlier committed policy stay.
* ``trials``: PPO trained for the same short budget (paper-profile settings otherwise) with
  the joint correction's scale ``train.residual_scale_rad`` at the committed value, smaller,
  and zero (the policy then corrects only the grasp and the give), each best-by-validation
  policy run on the same throws.  A short budget shows which way the interface moves the trade
  between capture and force, not the level a full run reaches.

Usage: ``python studies/residual_trials.py [n_throws [steps]]`` (``steps`` 0 skips the
trials); writes ``studies/results/residual_trials.json``.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import sys

import harness
import numpy as np
import torch

from kinocatch.learn.envs import CONFIG_FILE
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, load_params, policy_params

SEED = harness.VALIDATION_SEED
OUT = harness.RESULTS / "residual_trials.json"
POLICY = REPO_ROOT / "models" / "residual_policy"
# which part of the action each mask zeroes (kinocatch.learn.actions.ResidualLayout)
MASKS = {"whole": None, "joint_off": "joint", "synergy_off": "synergy", "give_off": "give"}
SCALES_RAD = (0.0, 0.03, 0.1)


class MaskedPolicy(PolicyMethod):
    """The policy with one part of its action (``part``, or none) zeroed: the base's own value."""

    def __init__(self, model, vecnorm, params, part: str | None):
        super().__init__(model, vecnorm, params)
        self.part = part

    def step(self, env, obs: np.ndarray):
        a = self.act(obs)
        if self.part is not None:
            a[getattr(env.layout, self.part)] = 0.0
        return env.step(a)


def run_masked(args: tuple[str | None, int]) -> dict:
    """The zero-action base (``mask`` None) or the masked residual policy on ``n`` validation
    throws, in this process (one thread), summarized."""
    mask, n = args
    torch.set_num_threads(1)
    p = policy_params(load_params(profile="paper"), "residual")
    if mask is None:
        meth = ZeroActionMethod(p)
    else:
        pol = PolicyMethod.load(POLICY, p)
        meth = MaskedPolicy(pol.model, pol.vecnorm, p, MASKS[mask])
    return harness.run(p, meth, harness.validation_seeds(n), progress=False, workers=1)


def policy_label(p) -> tuple[str, dict]:
    """The committed policy's label (its joint scale and kept step) and what it says."""
    cfg = json.loads((POLICY / CONFIG_FILE).read_text())
    scale = p.train.residual_scale_rad
    step = int(cfg["num_timesteps"])
    label = f"joint_{round(scale * 1000)}_mrad_step_{step}"  # no dot: doc markers' key paths
    return label, {"residual_scale_rad": scale, "num_timesteps": step}


def run_trial(scale: float, steps: int, n: int) -> dict:
    torch.set_num_threads(1)
    overrides = {"train.residual_scale_rad": scale}
    overrides |= {"train.action_mode": "residual", "train.fit_obs": False}
    res = harness.short_trial(overrides, steps, harness.validation_seeds(n))
    return res | {"residual_scale_rad": scale}


def main(n: int = 400, steps: int = 200_000) -> dict:
    """Masks on the committed policy, then the trials (``steps`` 0: none, earlier ones kept).

    Rows of other policies (the committed policy's label: its joint scale and kept step) and
    earlier trials on the same throws stay in the results file.
    """
    p = policy_params(load_params(profile="paper"), "residual")
    if p.train.residual_give_m_s <= 0:
        raise SystemExit(
            "this benchmark reads the residual with a give (train.residual_give_m_s > 0)"
        )
    old = json.loads(OUT.read_text()) if OUT.is_file() else {}
    if (old.get("n_throws"), old.get("seed")) != (n, SEED):
        old = {}
    masks = [m for m in MASKS if m != "joint_off" or p.train.residual_scale_rad > 0]
    jobs = [(None, n)] + [(m, n) for m in masks]
    with mp.get_context("fork").Pool(2) as pool:
        rows = pool.map(run_masked, jobs, chunksize=1)
    label, about = policy_label(p)
    out = {
        "n_throws": n,
        "seed": SEED,
        "steps": steps if steps > 0 else old.get("steps"),
        "zero_action": rows[0],
        "policies": old.get("policies", {})
        | {label: about | {"masked": dict(zip(masks, rows[1:], strict=True))}},
        "trials": [] if steps > 0 else old.get("trials", []),
    }
    for name, r in ({"zero-action base": rows[0]} | out["policies"][label]["masked"]).items():
        print(f"{name:<18} {r['success_rate']:6.1%} {r['peak_contact_force_n']:6.1f} N")
    harness.write_results(
        "residual_trials", out, {"train.residual_scale_rad": p.train.residual_scale_rad}
    )
    for scale in SCALES_RAD if steps > 0 else ():
        r = run_trial(scale, steps, n)
        out["trials"].append(r)
        print(f"scale {scale:<5} {r['success_rate']:6.1%} {r['peak_contact_force_n']:6.1f} N")
        harness.write_results(
            "residual_trials", out, {"train.residual_scale_rad": p.train.residual_scale_rad}
        )
    return out


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:3]]
    main(*args)
