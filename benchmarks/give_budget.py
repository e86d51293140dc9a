"""Where the give's palm speed goes: planned, commanded, limited and tracked, at first contact.

Runs the scripted catcher (true launch state, randomization on) on validation throws at several
asked palm speeds (``scripted.contact_palm_speed_m_s``) and, on the last control step before
first contact, reads the palm's speed along the object's direction four ways: from the plan's
joint velocity at the catch pose, from the joint reference the catcher commands, from the joint
target after the env's velocity/acceleration limiter, and from the arm's actual joint motion.
Each gap is one loss between the asked-for give and the one the object meets.  It also reports
the palm's speed across the object's direction, how early contact comes before the planned
t_c, success and peak force.  Usage: ``python benchmarks/give_budget.py [n_throws]``; writes
``benchmarks/results/give_budget.json``.
"""

from __future__ import annotations

import sys

import mujoco
import numpy as np
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds
from kinocatch.world.env import CatchEnv
from kinocatch.world.scripted import ScriptedCatcher

SPEEDS = [1.0, 1.75, 2.5, 3.0]
COLUMNS = [
    "planned_m_s",
    "commanded_m_s",
    "limited_target_m_s",
    "actual_m_s",
    "actual_across_m_s",
    "contact_before_t_c_s",
]


class PalmVelocity:
    """Palm velocity ``J(q) qd`` of any arm state, on a scratch copy of the env's data."""

    def __init__(self, env: CatchEnv):
        self.env, self.d = env, mujoco.MjData(env.model)
        self.jac = np.zeros((3, env.model.nv))

    def __call__(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        env, d, ix = self.env, self.d, self.env.scene.ix
        d.qpos[:] = env.data.qpos
        d.qpos[ix.arm_qpos] = q
        mujoco.mj_kinematics(env.model, d)
        mujoco.mj_comPos(env.model, d)
        mujoco.mj_jacSite(env.model, d, self.jac, None, ix.palm_site)
        return self.jac[:, ix.arm_dof] @ qd


def episode(env: CatchEnv, catcher: ScriptedCatcher, seed: int, palm_vel: PalmVelocity):
    """One scripted episode; the palm-speed readings of the step before first contact."""
    ix = env.scene.ix
    _, info = env.reset(seed=seed)
    plan = catcher.reset(env, info["x0"])
    done, before = False, None
    while not done:
        q_cmd, syn, qd_cmd = catcher.command(env)
        snap = (
            env.command_time,
            env.object_state()[3:].copy(),
            env.data.qpos[ix.arm_qpos].copy(),
            env.data.qvel[ix.arm_dof].copy(),
            q_cmd.copy(),
            np.asarray(qd_cmd, dtype=float).copy(),
        )
        _, _, term, trunc, info = env.step_command(q_cmd, syn, qd_cmd)
        if before is None and env.rec.first_contact_t is not None:
            # the limiter's output for that step is what the servos were given during it
            before = (*snap, env.q_target.copy(), env.qd_ref.copy())
        done = term or trunc
    row = {"success": bool(info["is_success"]), **info["metrics"]}
    if before is None:
        return row
    t, v_obj, q, qd, q_cmd, qd_cmd, q_t, qd_t = before
    v_hat = v_obj / np.linalg.norm(v_obj)
    actual = palm_vel(q, qd)
    along = actual @ v_hat
    row |= {
        "planned_m_s": float(palm_vel(plan["q_c"], plan["qd_c"]) @ v_hat),
        "commanded_m_s": float(palm_vel(q_cmd, qd_cmd) @ v_hat),
        "limited_target_m_s": float(palm_vel(q_t, qd_t) @ v_hat),
        "actual_m_s": float(along),
        "actual_across_m_s": float(np.linalg.norm(actual - along * v_hat)),
        "contact_before_t_c_s": float(plan["t_c"] - t),
    }
    return row


def main(n: int = 80) -> dict:
    p = load_params(profile="paper")
    env = CatchEnv(p)
    palm_vel = PalmVelocity(env)
    seeds = episode_seeds(n, VALIDATION_SEED)
    out = {"n_throws": n, "seed": VALIDATION_SEED, "speeds": []}
    print(f"{'asked':>6} " + " ".join(f"{c:>20}" for c in COLUMNS) + "  success  force")
    for speed in SPEEDS:
        cfg = p.scripted.model_copy(update={"contact_palm_speed_m_s": speed})
        rows = [episode(env, ScriptedCatcher(cfg), int(s), palm_vel) for s in seeds]
        touched = [r for r in rows if "actual_m_s" in r]
        res = {"asked_m_s": speed, "n_contact": len(touched)}
        res |= {c: float(np.median([r[c] for r in touched])) for c in COLUMNS}
        res["success_rate"] = float(np.mean([r["success"] for r in rows]))
        res["peak_contact_force_n_mean"] = float(
            np.mean([r["peak_contact_force_n"] for r in touched])
        )
        out["speeds"].append(res)
        print(
            f"{speed:6.2f} "
            + " ".join(f"{res[c]:20.3f}" for c in COLUMNS)
            + f"  {100 * res['success_rate']:6.1f}  {res['peak_contact_force_n_mean']:5.1f}"
        )
    env.close()
    write_json(REPO_ROOT / "benchmarks" / "results" / "give_budget.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 80)
