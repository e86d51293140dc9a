"""Does the residual policy beat its base when it sees what the base plans from?  A short trial.

The residual policy observes the latest propagated object reading; its base, the scripted
interceptor, replans on the least-squares launch fit of every reading so far.  So the policy
knows less about the object than the part it corrects.  This trial appends the fit to the
policy's observation: the fitted object state now minus the reading, and the fit's closest
approach relative to the palm with its time to go (10 more features).  It trains PPO for a
short budget (paper-profile settings otherwise), with and without the features, and compares
each best-by-validation policy with the zero-action base on validation throws with their own
seed (never the test throws).  Episodes run in this process, since the wrapper is installed by
patching the env factory.  Usage: ``python benchmarks/fit_features.py [steps [n_throws]]``;
writes ``benchmarks/results/fit_features.json``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from gymnasium import spaces
from reward_trials import summarize
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.learn import envs
from kinocatch.learn.policy import PolicyMethod, ZeroActionMethod
from kinocatch.learn.training import train
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.episodes import episode_seeds, run_episodes
from kinocatch.world.throws import ballistic_state, fit_launch_state

N_EXTRA = 10


class FitFeatures(gym.Wrapper):
    """Appends the launch fit of the readings so far to the residual env's observation."""

    def __init__(self, env: gym.Env):
        super().__init__(env)
        lo = np.concatenate([env.observation_space.low, np.full(N_EXTRA, -np.inf)])
        hi = np.concatenate([env.observation_space.high, np.full(N_EXTRA, np.inf)])
        self.observation_space = spaces.Box(lo.astype(np.float32), hi.astype(np.float32))

    def _extra(self, obs: np.ndarray) -> np.ndarray:
        res, base = self.env, self.env.unwrapped  # ResidualScripted keeps the readings
        x0 = fit_launch_state(np.asarray(res._t), np.asarray(res._obs), base.g)
        now = ballistic_state(x0, base.data.time, base.g)
        palm, _ = base.palm_pose()
        pred, ttg = base.perception.approach(now, palm)
        return np.concatenate([now - obs[:6], pred - palm, [ttg]]).astype(np.float32)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        return np.concatenate([obs, self._extra(obs)]), info

    def step(self, action):
        obs, r, term, trunc, info = self.env.step(action)
        return np.concatenate([obs, self._extra(obs)]), r, term, trunc, info


def main(steps: int = 200_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    seeds = episode_seeds(n, VALIDATION_SEED)
    overrides = {
        "train.eval_every": 50_000,
        "train.checkpoint_every": steps,
        "compute.min_episodes": 10**6,  # in this process: the patched env factory is here only
    }
    p = load_params(profile="paper", overrides=overrides)
    out = {"steps": steps, "n_throws": n, "seed": VALIDATION_SEED, "variants": {}}
    out["zero_action"] = summarize(run_episodes(p, ZeroActionMethod(p), seeds, progress=False))
    plain = envs.wrap_action_mode
    for name, wrap in (
        ("readings", plain),
        ("readings_and_fit", lambda env, mode, cfg: FitFeatures(plain(env, mode, cfg))),
    ):
        envs.wrap_action_mode = wrap
        try:
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                hist, _ = train(p, Path(tmp) / "ckpt", Path(tmp) / "policy", steps, progress=False)
                policy = PolicyMethod.load(Path(tmp) / "policy", p)
                res = summarize(run_episodes(p, policy, seeds, progress=False))
        finally:
            envs.wrap_action_mode = plain
        res |= {"best_step": int(hist.best_step), "wall_s": time.perf_counter() - t0}
        out["variants"][name] = res
        print(name, res, flush=True)
    print(f"{'':<24} success  peak force (N)  ({n} validation throws, {steps} steps)")
    for name, r in ({"zero-action base": out["zero_action"]} | out["variants"]).items():
        print(f"{name:<24} {100 * r['success_rate']:6.1f}  {r['peak_contact_force_n']:6.2f}")
    write_json(REPO_ROOT / "benchmarks" / "results" / "fit_features.json", out)
    return out


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
