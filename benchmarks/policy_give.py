"""Does the trained policy give more when asked?  Its give action offset on validation throws.

The residual policy's ninth action sets the palm speed of its base's give
(``train.residual_give_m_s`` per unit of action around ``scripted.contact_palm_speed_m_s``).
This runs the committed policy on validation throws (their own seed, never the test throws)
with that action shifted by each offset (m/s of asked palm speed, the sum clipped to the
action's range as in training), and the zero-action base on the same throws: success, mean peak
force over the episodes with contact, and the median relative contact speed over the incoming
speed.  Usage: ``python benchmarks/policy_give.py [n_throws]``; writes
``benchmarks/results/policy_give.json``.
"""

from __future__ import annotations

import multiprocessing as mp
import sys

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.methods.policy import PolicyMethod, ZeroActionMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

SEED = VALIDATION_SEED
OFFSETS_M_S = (-0.25, 0.0, 0.25, 0.5)
OUT = REPO_ROOT / "benchmarks" / "results" / "policy_give.json"


class OffsetGive(PolicyMethod):
    """The policy with its give action shifted by ``offset`` action units."""

    def __init__(self, model, vecnorm, params, offset: float):
        super().__init__(model, vecnorm, params)
        self.offset = offset
        self.give_actions: list[float] = []

    def step(self, env, obs: np.ndarray):
        a = self.act(obs)
        give = env.layout.give
        self.give_actions.append(float(a[give]))
        a[give] += self.offset
        return env.step(a)  # the action interface clips to [-1, 1]


def summary(df) -> dict:
    touched = df["first_contact_time_s"].notna()
    c = df[touched]
    return {
        "success_rate": float(df["success"].mean()),
        "peak_contact_force_n": float(c["peak_contact_force_n"].mean()),
        "rel_over_incoming_median": float(
            (c["rel_contact_speed_m_s"] / c["incoming_speed_m_s"]).median()
        ),
        "missed_rate": float(1.0 - touched.mean()),
    }


def on_validation(n: int, wrap=None):
    """The zero-action base (``wrap`` None), or ``wrap(committed policy, params)``, on ``n``
    validation throws in this process (one thread): the method and its episode rows."""
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    if wrap is None:
        meth = ZeroActionMethod(p)
    else:
        meth = wrap(PolicyMethod.load(REPO_ROOT / "models" / "policy", p), p)
    return meth, run_episodes(p, meth, episode_seeds(n, SEED), progress=False, workers=1)


def run_one(args: tuple[float | None, int]) -> dict:
    offset_m_s, n = args
    if offset_m_s is None:
        return {"zero_action": summary(on_validation(n)[1])}
    meth, df = on_validation(
        n,
        lambda pol, p: OffsetGive(
            pol.model, pol.vecnorm, p, offset_m_s / p.train.residual_give_m_s
        ),
    )
    give = np.asarray(meth.give_actions)
    row = {"offset_m_s": offset_m_s, **summary(df)}
    row["give_action_quartiles"] = np.quantile(give, [0.25, 0.5, 0.75]).tolist()
    row["clipped_fraction"] = float((np.abs(give + meth.offset) > 1.0).mean())
    return row


def main(n: int = 500) -> dict:
    p = load_params(profile="paper")
    if p.train.action_mode != "residual" or p.train.residual_give_m_s <= 0:
        raise SystemExit("the policy has no give action (train.residual_give_m_s)")
    jobs = [(None, n)] + [(o, n) for o in OFFSETS_M_S]
    with mp.get_context("fork").Pool(2) as pool:
        rows = pool.map(run_one, jobs, chunksize=1)
    out = {
        "n_throws": n,
        "seed": SEED,
        "asked_palm_speed_m_s": p.scripted.contact_palm_speed_m_s,
        "zero_action": rows[0]["zero_action"],
        "offsets": rows[1:],
    }
    for r in out["offsets"]:
        print(
            f"give {r['offset_m_s']:+.2f} m/s: success {r['success_rate']:.1%}, "
            f"force {r['peak_contact_force_n']:.1f} N, ratio {r['rel_over_incoming_median']:.3f}"
        )
    z = out["zero_action"]
    print(
        f"zero action: success {z['success_rate']:.1%}, force {z['peak_contact_force_n']:.1f} N, "
        f"ratio {z['rel_over_incoming_median']:.3f}"
    )
    write_json(OUT, out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 500)
