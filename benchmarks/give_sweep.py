"""How much should the palm give?  Palm speed at contact against capture, on validation throws.

Runs the scripted catcher (true launch state, randomization on) with the palm moving along the
object's direction at t_c at several speeds (``scripted.contact_palm_speed_m_s``): 0 is the
interceptor that meets the object with the palm at rest.  Then replays the default catcher's
own joint reference through the compliant controller, with the pre-contact softening of the
controller at several strengths (``control.soft_scale``; 1 = no softening before contact) and
with stiff tracking, to see what the schedule does to the give.  Usage:
``python benchmarks/give_sweep.py [n_throws]``; writes ``benchmarks/results/give_sweep.json``.
"""

from __future__ import annotations

import sys

import numpy as np
import pandas as pd
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold.impact_filter import contact_ratio
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds
from kinocatch.world.control import CompliantController
from kinocatch.world.env import CatchEnv
from kinocatch.world.scripted import ScriptedCatcher

SPEEDS = [0.0, 1.0, 1.5, 1.75, 2.0, 2.5]
SOFT_SCALES = [0.35, 0.7, 1.0]


def summarize(rows: list[dict]) -> dict:
    df = pd.DataFrame(rows)
    return {
        "success_rate": float(df["success"].mean()),
        "peak_contact_force_n_mean": float(np.nanmean(df["peak_contact_force_n"])),
        "rel_contact_speed_m_s_median": float(np.nanmedian(df["rel_contact_speed_m_s"])),
        "rel_over_incoming_median": float(np.nanmedian(contact_ratio(df))),
        "floor_rate": float(df["floor_contact"].mean()),
    }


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
        out["speeds"].append({"palm_speed_m_s": v, **summarize(rows)})
        print(out["speeds"][-1])
    if refs is None:
        _, refs = scripted_run(env, params, seeds, params.scripted.contact_palm_speed_m_s)
    for k in SOFT_SCALES + [None]:
        row = {"soft_scale": "stiff" if k is None else k}
        out["controller"].append({**row, **summarize(replay(env, params, seeds, refs, k))})
        print(out["controller"][-1])
    env.close()
    write_json(REPO_ROOT / "benchmarks" / "results" / "give_sweep.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 80)
