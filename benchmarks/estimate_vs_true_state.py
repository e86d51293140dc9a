"""Where `ours` loses its catches: the launch-state estimate or the open-loop reference?

Runs the manifold methods on validation throws (their own seed, never the test throws) twice:
planned from the least-squares launch-state estimate, as in Table I, and planned at launch from
the *true* launch state (an oracle no real system has).  The gap between the two is what the
estimate costs; the gap between the oracle and the RL baseline is what the open-loop reference
costs.  A third run of ``ours`` plans from the true state but only when the estimate would
(after its window), splitting the estimate's cost into its error and its wait.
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
from kinocatch.methods.registry import ReferenceMethod, build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.episodes import episode_seeds, run_episodes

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
        self.inner.estimate_steps = 0
        obs = np.array(obs, copy=True)
        obs[:6] = info["x0"]  # the oracle: plan from the exact launch state
        self.inner.reset(env, obs, info)

    def step(self, env, obs):
        return self.inner.step(env, obs)


class TrueStateLatePlanning(ReferenceMethod):
    """Plans from the true launch state, but when the estimate would (after its window).

    Against :class:`TrueStatePlanning` this isolates what waiting for the estimate costs;
    against the method itself, what the estimate's error costs.
    """

    def reset(self, env, obs, info):
        self._x0_true = np.asarray(info["x0"], dtype=float)
        super().reset(env, obs, info)

    def _estimate(self, base) -> np.ndarray:
        return self._x0_true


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
    late = TrueStateLatePlanning("ours", p, methods["ours"].planner)
    late.name = f"ours_true_state_after_{late.estimate_steps}_steps"
    runs.append(late)
    for m in runs:
        df = run_episodes(p, m, seeds, desc=m.name)
        out["success_rate"][m.name] = float(df["success"].mean())
    print(f"{'method':<26} success ({n} validation throws)")
    for k, v in out["success_rate"].items():
        print(f"{k:<26} {100 * v:5.1f} %")
    write_json(REPO_ROOT / "benchmarks" / "results" / "estimate_vs_true_state.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
