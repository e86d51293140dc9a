"""How strong must the give term be for a direct policy to meet the object at <= 0.8 of its speed?

The frontier's giving teacher (``direct_give``) is a direct policy trained from scratch with the
give term (:mod:`kinocatch.learn.give`) in its reward.  This study trains it under other
settings of the term (``teachers.give``), each the whole training budget, validated every
``teachers.give.val_every`` steps on the validation throws that pick its snapshot
(``train.val_seed``), and records each snapshot's success and median contact ratio (relative
contact speed over incoming speed).  A setting is adopted when its picked snapshot meets the
object at <= ``teachers.give.max_ratio`` of its speed and catches >= 80 % of those throws;
among such settings the most successful.  The pipeline's own run of the committed setting is
``metrics/teacher_policies.json``.

Usage: ``python studies/teacher_give.py VARIANT``; writes
``studies/results/teacher_give_<VARIANT>.json`` and keeps the snapshots in
``checkpoints/teachers/give_<VARIANT>_snapshots/`` (git-ignored).
"""

from __future__ import annotations

import sys

import harness

from kinocatch.learn import snapshots as sn
from kinocatch.learn.give import give_wrapper, run_tag
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params

VARIANTS = {
    "committed": {},
    # more than twice the pay, from 0.2 s before contact, full only near the arm's cap
    "strong": {
        "teachers.give.weight": 8.0,
        "teachers.give.window_s": 0.2,
        "teachers.give.speed_m_s": 1.1,
    },
}
MIN_SUCCESS = 0.8


def main(variant: str) -> None:
    P = load_params(overrides=VARIANTS[variant])
    G = P.teachers.give
    run = sn.snapshot_train(
        P,
        REPO_ROOT / "checkpoints" / "teachers" / f"give_{variant}_snapshots",
        stop_step=P.train.total_timesteps,
        val_every=G.val_every,
        policy_method=PolicyMethod,
        wrap=give_wrapper(G),
        tag=run_tag(G),
    )
    pick = sn.pick_best(run["rows"], G.max_ratio)
    meets = pick["val_rel_contact_ratio"] <= G.max_ratio and pick["val_success_rate"] >= MIN_SUCCESS
    harness.write_results(
        f"teacher_give_{variant}",
        {
            "variant": variant,
            "give": G.model_dump(),
            "rows": run["rows"],
            "pick": pick,
            "meets_target": bool(meets),
            "train_wall_s": run["wall_s"],
        },
        {f"teachers.give.{k}": v for k, v in G.model_dump().items()} if meets else {},
    )
    print(
        f"{variant}: picked step {pick['step']}: success {pick['val_success_rate']:.3f}, "
        f"contact ratio {pick['val_rel_contact_ratio']:.2f}, meets the target: {meets}"
    )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "strong")
