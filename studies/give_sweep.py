"""How much should the palm give?  Palm speed at contact against capture, on validation throws.

Runs the scripted catcher (true launch state, randomization on) with the palm moving along the
object's direction at t_c at several speeds (``scripted.contact_palm_speed_m_s``): 0 is the
interceptor that meets the object with the palm at rest.  Then replays the default catcher's
own joint reference through the compliant controller, with the pre-contact softening of the
controller at several strengths (``control.soft_scale``; 1 = no softening before contact) and
with stiff tracking, to see what the schedule does to the give.  Usage:
``python studies/give_sweep.py [n_throws]``; writes ``studies/results/give_sweep.json``.
"""

from __future__ import annotations

import sys

import harness
import numpy as np
from harness import VALIDATION_SEED

from kinocatch.control.impedance import CompliantController
from kinocatch.control.interceptor import ScriptedCatcher
from kinocatch.params import load_params
from kinocatch.runtime.episodes import episode_seeds
from kinocatch.world.env import CatchEnv

SPEEDS = [0.0, 1.0, 1.5, 1.75, 2.0, 2.5]
SOFT_SCALES = [0.35, 0.7, 1.0]


def scripted_run(env, params, seeds, speed: float, record: bool = False):
    rows, refs = [], []
    for s in seeds:
        _, info0 = env.reset(seed=int(s))
        c = ScriptedCatcher(params.scripted)
        plan = c.reset(env, info0["x0"])
        c.speed = speed
        ts, qs, qds, done = [0.0], [env.q_target.copy()], [np.zeros(7)], False
        while not done:
            q, syn, qd = c.command(env)
            _, _, term, trunc, info = env.step_command(q, syn, qd)
            ts.append(env.command_time)
            qs.append(env.q_target.copy())
            qds.append(env.qd_ref.copy())
            done = term or trunc
        rows.append({**info["metrics"], "success": bool(info["is_success"])})
        refs.append((np.asarray(ts), np.asarray(qs), np.asarray(qds), plan["t_c"]))
    return rows, refs


def replay(env, params, seeds, refs, soft_scale: float | None):
    cfg = (
        params.control
        if soft_scale is None
        else params.control.model_copy(update={"soft_scale": soft_scale})
    )
    rows = []
    for s, (t, q, qd, t_c) in zip(seeds, refs, strict=True):
        obs, _ = env.reset(seed=int(s))
        ctrl = CompliantController(cfg, stiff=soft_scale is None)
        ctrl.reset(env, t, q, qd, t_c)
        done = False
        while not done:
            obs, _, term, trunc, info = ctrl.step(env, obs[:6])
            done = term or trunc
        rows.append({**info["metrics"], "success": bool(info["is_success"])})
    return rows


def main(n: int = 80) -> dict:
    params = load_params(profile="paper")
    env = CatchEnv(params, randomize=True)
    seeds = episode_seeds(n, VALIDATION_SEED)
    out = {"n_throws": n, "seed": VALIDATION_SEED, "speeds": [], "controller": []}
    refs = None
    for v in SPEEDS:
        rows, r = scripted_run(env, params, seeds, v)
        if v == params.scripted.contact_palm_speed_m_s:
            refs = r
        out["speeds"].append({"palm_speed_m_s": v, **harness.table1_metrics(rows)})
        print(out["speeds"][-1])
    if refs is None:
        _, refs = scripted_run(env, params, seeds, params.scripted.contact_palm_speed_m_s)
    for k in SOFT_SCALES + [None]:
        row = {"soft_scale": "stiff" if k is None else k}
        out["controller"].append(
            {**row, **harness.table1_metrics(replay(env, params, seeds, refs, k))}
        )
        print(out["controller"][-1])
    env.close()
    chose = {
        "scripted.contact_palm_speed_m_s": params.scripted.contact_palm_speed_m_s,
        "control.soft_scale": params.control.soft_scale,
    }
    harness.write_results("give_sweep", out, chose)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 80)
