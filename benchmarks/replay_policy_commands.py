"""Can the compliant controller reproduce the policy's catches when given its exact commands?

Runs the RL policy on validation throws (their own seed, never the test throws) and records the
joint-target reference it commanded at every control step (``dataset.CommandRecorder``, as the
build_dataset stage does).  The same throws (same seeds, so the same randomization draws) are
then replayed open loop with that recorded reference as the timed reference of the compliant
controller, stiff and with its stiffness schedule, the hand closed by the controller's own rule.
If the replays catch about as often as the policy, the controller and the open-loop execution
are not what `ours` loses its catches to; the reference is.  Also reports how far the commanded
joint target strays from the recorded one.  Usage:
``python benchmarks/replay_policy_commands.py [n_throws]``; writes
``benchmarks/results/replay_policy_commands.json``.  Uses the committed paper-profile artifacts.
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from kinocatch import dataset as kd
from kinocatch.control import CompliantController
from kinocatch.evaluation import episode_seeds, run_episodes
from kinocatch.io import write_json
from kinocatch.methods import build_methods
from kinocatch.params import REPO_ROOT, load_params

SEED = 4242  # validation throws (the test throws use evaluate.test_seed)


class ReplayMethod:
    """Replays episode k's recorded reference through the compliant controller."""

    def __init__(self, params, trajs: list[dict], stiff: bool, make_env):
        self.params, self.trajs, self.stiff, self._make_env = params, trajs, stiff, make_env
        self.name = "replay_stiff" if stiff else "replay_compliant"
        self.k, self.dev = -1, []

    def make_env(self, params, randomize=True, render_mode=None):
        return self._make_env(params, randomize, render_mode)

    def reset(self, env, obs, info):
        self.k += 1
        tr = self.trajs[self.k]
        self.ctrl = CompliantController(self.params.control, stiff=self.stiff)
        # t_c for the hand-closing rule: the recorded first contact on the control clock
        self.ctrl.reset(env.unwrapped, tr["t"], tr["q"], tr["qd"], t_c=tr["t_c"])

    def step(self, env, obs):
        base = env.unwrapped
        out = self.ctrl.step(base, obs[:6])
        q_ref, _ = self.ctrl.reference_at(base.command_time)
        self.dev.append(float(np.abs(base.q_target - q_ref).max()))
        return out


def main(n: int = 100) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    policy = build_methods(p, REPO_ROOT, ds, ["baseline"])["baseline"]
    rec = kd.CommandRecorder(policy)
    df = run_episodes(p, rec, seeds, desc="policy (recording)")
    trajs = rec.arrays()
    for tr, t_phys in zip(trajs, df["first_contact_time_s"], strict=True):
        end = tr["t"][-1]
        tr["t_c"] = end if np.isnan(t_phys) else float(np.interp(t_phys, tr["t_phys"], tr["t"]))
    out = {"n_throws": n, "seed": SEED, "success_rate": {"baseline": float(df["success"].mean())}}
    out["max_target_deviation_rad"] = {}
    for stiff in (True, False):
        m = ReplayMethod(p, trajs, stiff, policy.make_env)
        r = run_episodes(p, m, seeds, desc=m.name)
        out["success_rate"][m.name] = float(r["success"].mean())
        out["max_target_deviation_rad"][m.name] = float(np.max(m.dev))
    print(f"{'method':<18} success ({n} validation throws)")
    for k, v in out["success_rate"].items():
        print(f"{k:<18} {100 * v:5.1f} %")
    print("max |commanded - recorded joint target| (rad):", out["max_target_deviation_rad"])
    write_json(REPO_ROOT / "benchmarks" / "results" / "replay_policy_commands.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
