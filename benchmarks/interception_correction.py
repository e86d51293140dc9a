"""Does `ours` lose its catches at the interception point?  A joint-space correction test.

The manifold's trajectories reach the catch pose only to within its reconstruction error
(about 0.08 rad per joint, several cm at the palm).  This benchmark measures what
``synthesis.InterceptionCorrection`` (the ``*_corrected`` methods) changes: IK moves the decoded
catch pose so that the palm sits at the ballistic prediction of the object at the decoded t_c
plus the dataset's mean palm-object offset (the target of ``ours_refined``), blended in over
[0, t_c].

Runs on the validation throws (never the test throws), each method with and without the
correction, plus ``ours`` with and without it planned at launch from the *true* launch state
(as in ``replay_policy_commands.py``).  Reports the success rate, the palm's distance from the
interception target at t_c, object-arm contacts, the closest palm-object distance, and how far
the measured joints (and the commanded target) are from the reference at t_c.
Usage: ``python benchmarks/interception_correction.py [n_throws]``; writes
``benchmarks/results/interception_correction.json``.
"""

from __future__ import annotations

import sys
import time

import mujoco
import numpy as np
import torch
from estimate_vs_true_state import TrueStatePlanning
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.correction import InterceptionCorrection
from kinocatch.manifold.fit import split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.interception import interception_target
from kinocatch.manifold.model import ManifoldModel
from kinocatch.manifold.synthesis import Reference, Synthesizer
from kinocatch.methods.reference import ReferenceMethod, palm_object_offset
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.env import CatchEnv


class MeasuredPlanner:
    """Synthesis, corrected or not, logging the palm's distance from the interception target."""

    def __init__(self, synth: Synthesizer, correction: InterceptionCorrection, correct: bool):
        self.synth, self.correction, self.correct = synth, correction, correct
        c = correction
        self.data = mujoco.MjData(c.mj_model)
        self.palm_err: list[tuple[float, float]] = []  # (before, after) per query, m
        self.ms: list[float] = []

    def _dist(self, ref: Reference, x0: np.ndarray) -> float:
        c = self.correction
        self.data.qpos[c.qpos_adr] = ref.q[0, c.k_c]
        mujoco.mj_kinematics(c.mj_model, self.data)
        target = interception_target(x0, float(ref.t_c[0]), c.g, c.offset)
        return float(np.linalg.norm(self.data.site_xpos[c.site] - target))

    def synthesize(self, x0) -> Reference:
        x0 = np.asarray(x0, dtype=float).reshape(6)
        ref = self.synth.synthesize(x0)
        before = self._dist(ref, x0)
        if self.correct:
            t0 = time.perf_counter()
            ref = self.correction(ref, x0)
            self.ms.append((time.perf_counter() - t0) * 1e3)
        self.palm_err.append((before, self._dist(ref, x0)))
        return ref


def tracked(cls):
    """``cls`` logging, once per episode at the first control step at or after t_c, how far the
    measured joints and the commanded joint target are from the reference (max over joints)."""

    class Tracked(cls):
        def reset(self, env, obs, info):
            super().reset(env, obs, info)
            self.track = getattr(self, "track", [])
            self._logged = False

        def step(self, env, obs):
            b = env.unwrapped
            if self.planned and not self._logged and b.command_time >= self.ctrl.t_c:
                q_ref, _ = self.ctrl.reference_at(b.command_time)
                q = b.data.qpos[b.scene.ix.arm_qpos]
                self.track.append((np.abs(q - q_ref).max(), np.abs(b.q_target - q_ref).max()))
                self._logged = True
            return super().step(env, obs)

    return Tracked


def main(n: int = 100) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    m = p.manifold
    train_idx, _, _ = split_indices(len(ds), m.val_fraction, m.test_fraction, m.split_seed)
    env = CatchEnv(p, variants=[next(iter(ds.variants))])
    ix = env.scene.ix
    fk = ArmFK.palm(ix)
    offset = palm_object_offset(ds, fk, np.asarray(p.env.gravity), train_idx)
    synth = Synthesizer(ManifoldModel.load(REPO_ROOT / "models" / "manifold" / "ours"), 4.5)
    correction = InterceptionCorrection(
        ix, synth.model, offset, p.env.gravity,
        m.correct_ik_iters, m.correct_ik_damping, m.correct_rest_weight,
    )  # fmt: skip
    seeds = episode_seeds(n, VALIDATION_SEED)
    out: dict = {"n_throws": n, "seed": VALIDATION_SEED, "offset_m": offset.tolist(), "runs": {}}
    runs = [("true_state", {}), ("ours", {}), ("ours_replan", {"replan": True})]
    for label, kw in runs:
        for correct in (False, True):
            planner = MeasuredPlanner(synth, correction, correct)
            name = label if label != "true_state" else "ours"
            meth = tracked(ReferenceMethod)(name, p, planner, **kw)
            key = f"{label}{'_corrected' if correct else ''}"
            run = TrueStatePlanning(meth) if label == "true_state" else meth
            df = run_episodes(p, run, seeds, desc=key)
            err = np.asarray(planner.palm_err)
            first = [e[0] for e in err]  # includes every re-plan for ours_replan
            out["runs"][key] = {
                "success_rate": float(df["success"].mean()),
                "palm_target_dist_m_median": float(np.median(first)),
                "palm_target_dist_after_m_median": float(np.median(err[:, 1])),
                "correction_ms_median": float(np.median(planner.ms)) if planner.ms else None,
                "n_queries": int(len(err)),
                "contact_rate": float(df["first_contact_time_s"].notna().mean()),
                "arm_contact_rate": float(df["arm_contact"].mean()),
                "interception_error_m_median": float(df["interception_error_m"].median()),
                "joint_lag_at_t_c_rad_median": float(np.median([t[0] for t in meth.track])),
                "target_lag_at_t_c_rad_median": float(np.median([t[1] for t in meth.track])),
            }
            r = out["runs"][key]
            print(
                f"{key:<26} {100 * r['success_rate']:5.1f} %   palm-target "
                f"{100 * r['palm_target_dist_m_median']:.1f} -> "
                f"{100 * r['palm_target_dist_after_m_median']:.1f} cm, arm contact "
                f"{100 * r['arm_contact_rate']:.0f} %, interception error "
                f"{100 * r['interception_error_m_median']:.1f} cm, |q - q_ref| at t_c "
                f"{r['joint_lag_at_t_c_rad_median']:.3f} rad"
            )
    env.close()
    write_json(REPO_ROOT / "benchmarks" / "results" / "interception_correction.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
