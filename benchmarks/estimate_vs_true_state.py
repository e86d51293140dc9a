"""Where `ours` loses its catches: the launch-state estimate or the open-loop reference?

Runs the manifold methods on validation throws (their own seed, never the test throws) twice:
planned from the least-squares launch-state estimate, as in Table I, and planned at launch from
the *true* launch state (an oracle no real system has).  The gap between the two is what the
estimate costs; the gap between the oracle and the RL baseline is what the open-loop reference
costs.  A third run of ``ours`` plans once from the true state, but only at its last query
step (``evaluate.plan_steps``), which is what waiting for the full estimate window would cost.
Usage: ``python benchmarks/estimate_vs_true_state.py [n_throws]``; writes
``benchmarks/results/estimate_vs_true_state.json``.  Uses the committed paper-profile artifacts.
"""

from __future__ import annotations

import sys

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.methods.reference import ReferenceMethod
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.env import CatchEnv
from kinocatch.world.throws import ballistic_state, fit_launch_state

SEED = VALIDATION_SEED


class TrueStatePlanning:
    """Wraps a ReferenceMethod so that it plans at launch from the true launch state."""

    def __init__(self, inner: ReferenceMethod):
        self.inner = inner
        self.name = f"{inner.name}_true_state"
        self.plan_ms = inner.plan_ms

    def make_env(self, params, randomize=True, render_mode=None):
        return self.inner.make_env(params, randomize, render_mode)

    def reset(self, env, obs, info):
        self.inner.plan_steps = [0]
        obs = np.array(obs, copy=True)
        obs[:6] = info["x0"]  # the oracle: plan from the exact launch state
        self.inner.reset(env, obs, info)

    def step(self, env, obs):
        return self.inner.step(env, obs)


class TrueStateLaterQueries(ReferenceMethod):
    """Every query after the one at launch (if any) plans from the true launch state.

    With the method's own schedule it starts on the first reading and is then refined from the
    truth: against :class:`TrueStatePlanning` that is what the rough start costs.  With only the
    method's last query step it plans once, late, from the truth: what waiting for the whole
    estimate window would cost.
    """

    def reset(self, env, obs, info):
        self._x0_true = np.asarray(info["x0"], dtype=float)
        super().reset(env, obs, info)

    def _estimate(self, base) -> np.ndarray:
        return self._x0_true


CATCH_T_S = 0.65  # a typical interception time, s after launch
ERROR_STEPS = [0, 8, 16, 24]


def estimate_error(p, seeds) -> dict:
    """Rms error (m, per axis) of the launch fit's predicted position at ``CATCH_T_S``.

    The fit of every reading up to step k (as the planning methods make it), on the validation
    throws with the arm holding its start pose.
    """
    env = CatchEnv(p)
    g = np.asarray(p.env.gravity)
    errs = {k: [] for k in ERROR_STEPS}
    for s in seeds:
        obs, info = env.reset(seed=int(s))
        x0 = np.asarray(info["x0"])
        q = env.data.qpos[env.scene.ix.arm_qpos].copy()
        t, readings = [env.data.time], [obs[:6].copy()]
        for k in range(max(ERROR_STEPS) + 1):
            if k in errs:
                est = fit_launch_state(np.array(t), np.array(readings), g)
                err = ballistic_state(est, CATCH_T_S, g) - ballistic_state(x0, CATCH_T_S, g)
                errs[k].append(err[:3])
            obs, *_ = env.step_command(q, p.control.preshape_synergy)
            t.append(env.data.time)
            readings.append(obs[:6].copy())
    env.close()
    return {
        "catch_time_s": CATCH_T_S,
        "rms_m": {k: np.sqrt(np.mean(np.square(e), axis=0)).tolist() for k, e in errs.items()},
        "mean_m": {k: np.mean(e, axis=0).tolist() for k, e in errs.items()},
    }


def main(n: int = 100) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    out = {"n_throws": n, "seed": SEED, "success_rate": {}}
    names = ["baseline", "ours", "ours_refined", "ours_replan"]
    methods = build_methods(p, REPO_ROOT, ds, names)
    runs = [methods[k] for k in names]
    oracle = build_methods(p, REPO_ROOT, ds, ["ours", "ours_refined"])
    runs += [TrueStatePlanning(m) for m in oracle.values()]
    refined = TrueStateLaterQueries("ours", p, methods["ours"].planner)
    refined.name = "ours_first_reading_then_true_state"
    late = TrueStateLaterQueries("ours", p, methods["ours"].planner)
    late.plan_steps = late.plan_steps[-1:]
    late.name = f"ours_true_state_at_step_{late.plan_steps[0]}"
    runs += [refined, late]
    for m in runs:
        df = run_episodes(p, m, seeds, desc=m.name)
        out["success_rate"][m.name] = float(df["success"].mean())
    print(f"{'method':<26} success ({n} validation throws)")
    for k, v in out["success_rate"].items():
        print(f"{k:<26} {100 * v:5.1f} %")
    out["estimate_error"] = estimate_error(p, seeds)
    for k, v in out["estimate_error"]["rms_m"].items():
        print(f"launch fit after {k} steps: rms error of the position at t = {CATCH_T_S} s", v)
    write_json(REPO_ROOT / "benchmarks" / "results" / "estimate_vs_true_state.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
