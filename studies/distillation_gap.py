"""Where the manifold loses the catches its teacher makes.

``ours`` is distilled from the direct policy (``baseline``); with the controller's first hand
pre-shape (``control.preshape_synergy`` 1.2) it caught far fewer of the throws.  This study
walks the chain from the teacher to ``ours`` on the same validation throws (never the test
throws) and measures each link on the throws the teacher caught:

1. ``teacher``: the direct policy, closed loop (every throw).
2. ``replay_exact``: the teacher's recorded per-step commands (joint-target velocity and grasp
   synergy) played back open loop on the same throw: the world is deterministic given the seed
   and the commands, so this catches every one (a check of the chain's footing).
3. ``replay_exact_arm``: the same arm commands, with the compliant controller of the manifold
   methods scheduling the servo gains and closing the hand (sensed contact, distance, t_c);
   ``replay_exact_gains`` and ``replay_exact_hand`` take only the one or the other from it.
4. ``replay``: the teacher's commanded joint reference on that throw, stored as the dataset
   stores it (``dataset.horizon_pre + horizon_post`` samples aligned at its t_c), tracked open
   loop by that controller from launch: what a manifold that reproduced its data exactly
   would catch.  ``replay_stiff``: the same with the controller's stiff schedule.
5. ``reconstruction``: that trajectory encoded and decoded by the fitted manifold,
   ``G(E(xi, c), c)`` with the true launch state as ``c``, tracked the same way.
6. ``generation_true_state``: the manifold's own trajectory for the true launch state,
   ``G(M(c), c)``: no estimation error.
7. ``ours``: the method of Table I (the launch state estimated from the perceived readings,
   its query schedule).

The drop from one link to the next is what that step of the pipeline costs: 2 -> 3 the
controller's gains and hand, 3 -> 4 the stored reference in place of the step commands,
4 -> 5 the autoencoder, 5 -> 6 the condition map, 6 -> 7 the launch-state estimate.
Explains a REPORT row; decides no params value.
Usage: ``python studies/distillation_gap.py [n_throws]``; writes
``studies/results/distillation_gap.json``.
"""

from __future__ import annotations

import sys

import harness
import numpy as np
import pandas as pd
import torch
from harness import VALIDATION_SEED, ExactReplay, StepRecorder, key_of, stored_references

from kinocatch.manifold import dataset as kd
from kinocatch.methods.reference import ReferenceMethod
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import run_episodes

LINKS = [
    "teacher",
    "replay_exact",
    "replay_exact_gains",
    "replay_exact_hand",
    "replay_exact_arm",
    "replay",
    "replay_stiff",
    "reconstruction",
    "generation_true_state",
    "ours",
]


class TrueStateReference(ReferenceMethod):
    """A :class:`ReferenceMethod` that plans once at launch from the *true* launch state
    (``info["x0"]`` of the reset), with ``plan(x0_true) -> Reference``."""

    def __init__(self, name, params, plan, stiff: bool = False):
        super().__init__(name, params, planner=None, stiff=stiff, plan_steps=[0])
        self.plan = plan

    def reset(self, env, obs, info) -> None:
        self._x0_true = np.asarray(info["x0"], dtype=float)
        super().reset(env, obs, info)

    def _plan(self, base, x0):
        return self.plan(self._x0_true)


def _lookup(refs: dict):
    """``plan`` of a table of references keyed by the true launch state."""

    def plan(x0_true):
        try:
            return refs[key_of(x0_true)]
        except KeyError:
            raise KeyError(f"no stored reference for launch state {x0_true}") from None

    return plan


def teacher_synergy(df: pd.DataFrame, trajs: list[dict], steps: dict, window: int) -> dict:
    """Median synergy command of the teacher's catches over the ``window`` control steps
    before and after first contact (the hand the stored trajectories leave out)."""
    before, after = [], []
    for (_, row), tr in zip(df.iterrows(), trajs, strict=True):
        if not row["success"]:
            continue
        syn = np.array([np.mean(s) for _, s in steps[key_of([row[f"x0_{i}"] for i in range(6)])]])
        k = int(np.searchsorted(np.asarray(tr["t_phys"])[1:], row["first_contact_time_s"]))
        before.append(syn[max(0, k - window) : k])
        after.append(syn[k : k + window])
    return {
        "window_steps": window,
        "before_contact_median": float(np.median(np.concatenate(before))),
        "after_contact_median": float(np.median(np.concatenate(after))),
    }


def _on(df: pd.DataFrame, caught: set) -> pd.DataFrame:
    x0 = df[[f"x0_{i}" for i in range(6)]].to_numpy()
    return df[[key_of(r) in caught for r in x0]]


def main(n: int) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    seeds = harness.validation_seeds(n)
    ds_committed = kd.load(REPO_ROOT / "data" / "dataset.npz")
    meths = build_methods(p, REPO_ROOT, ds_committed, ["baseline", "ours"])
    ours = meths["ours"]
    synth = ours.planner  # the Synthesizer of models/manifold/ours

    rec = StepRecorder(meths["baseline"])
    df_t = run_episodes(p, rec, seeds, desc="teacher")
    variants = sorted(df_t["variant"].unique())
    ds = kd.build(df_t, rec.arrays(), p.dataset, variants)  # the teacher's successes
    caught = {key_of(c) for c in ds.cond}
    seeds_caught = df_t.loc[df_t["success"].astype(bool), "seed"].to_numpy()
    print(f"teacher caught {len(ds)} of {len(df_t)}")

    q, qd = kd.unpack(ds.xi, ds.horizon)
    replay = stored_references(ds, q, qd, ds.t_c)
    z = synth.model.encode(ds.xi.astype(np.float64), ds.cond)
    rec_ref = synth.synthesize(ds.cond, z=z)
    recon = {key_of(ds.cond[k]): rec_ref[k] for k in range(len(ds))}

    runs = {
        "replay_exact": ExactReplay("replay_exact", p, rec.steps),
        "replay_exact_gains": ExactReplay("replay_exact_gains", p, rec.steps, replay, hand=False),
        "replay_exact_hand": ExactReplay("replay_exact_hand", p, rec.steps, replay, gains=False),
        "replay_exact_arm": ExactReplay("replay_exact_arm", p, rec.steps, replay),
        "replay": TrueStateReference("replay", p, _lookup(replay)),
        "replay_stiff": TrueStateReference("replay_stiff", p, _lookup(replay), stiff=True),
        "reconstruction": TrueStateReference("reconstruction", p, _lookup(recon)),
        "generation_true_state": TrueStateReference(
            "generation_true_state", p, lambda x0: synth.synthesize(x0)
        ),
    }
    frames = {"teacher": df_t}
    for name, meth in runs.items():
        frames[name] = run_episodes(p, meth, seeds_caught, desc=name)
    frames["ours"] = run_episodes(p, ours, seeds, desc="ours")

    out = {
        "n_throws": n,
        "seed": VALIDATION_SEED,
        "n_teacher_caught": len(ds),
        "control": {  # the controller's hand rule the links ran with
            "preshape_synergy": p.control.preshape_synergy,
            "close_distance_m": p.control.close_distance_m,
        },
        "teacher_synergy": teacher_synergy(df_t, rec.arrays(), rec.steps, 10),
        "links": {},
    }
    for name in LINKS:
        df = frames[name]
        row = {"on_teacher_caught": harness.table1_metrics(_on(df, caught), n_boot=1000)}
        if name in ("teacher", "ours"):
            row["all"] = harness.table1_metrics(df, n_boot=1000)
        out["links"][name] = row
        r = row["on_teacher_caught"]
        print(
            f"{name:>22}: {r['success_rate']:.1%} of the teacher's catches, "
            f"{r['peak_contact_force_n']:.1f} N"
        )
    harness.write_results("distillation_gap", out, {})
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 300)
