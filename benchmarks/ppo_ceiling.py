"""Benchmark: how fast could PPO train here with a world that costs nothing but its physics?

    python benchmarks/ppo_ceiling.py [--steps N] [--record-steps K] [--repeats R] [--envs LIST]

A batched world (every world's physics in one ``mujoco.rollout`` call, everything else as numpy
over the batch) would leave PPO's own side of each step (the policy's forward pass,
VecNormalize, the rollout buffer, the update) and the physics. This measures that ceiling
directly, with SB3's PPO and the training settings of the ``paper`` profile (network, n_steps,
batch size, epochs, VecNormalize), on two stand-in vec envs with the training env's spaces:

* ``null``: a step costs nothing (zero observations and rewards, an episode ends every
  ``env.max_episode_s``): PPO's side alone;
* ``physics``: a step is one ``mujoco.rollout`` of ``env.frame_skip`` substeps over all the
  worlds at once, on as many threads as cores, from full physics states and controls that the
  training envs visited under random actions (recorded in an untimed pass, as
  ``batched_env.py`` records them), so the physics is that of contact-rich randomized throws.

Each runs with ``train.n_envs`` worlds (the training settings) and with more worlds per vec
step (``n_steps`` divided accordingly, so every update sees as many samples). In the same run,
alternating with them, PPO trains on the training vec env itself (``block``: ``train.vec_env``
as configured, with the training settings only), so the ceiling's ratio to today's training
speed comes from one run. Prints a table and writes ``benchmarks/results/ppo_ceiling.json``:
PPO env steps/s per world and world count, and the issue's target (three times the 913 env
steps/s it measured) beside them.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np
import psutil
import torch
from batched_env import TODAY_PPO, cpu_seconds, record_states
from mujoco import rollout
from stable_baselines3.common.vec_env import VecEnv

from kinocatch.io import write_json
from kinocatch.learn.envs import make_env, make_vec_env
from kinocatch.learn.training import build_model, normalized
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.fanout import local_cores, machine_info


class StandInVecEnv(VecEnv):
    """``n`` worlds with the training env's spaces whose step is the physics alone, or nothing.

    ``recorded``: (models, states, controls) per step from :func:`batched_env.record_states`
    (None: the ``null`` stand-in); they are cycled, and tiled when ``n`` exceeds the recorded
    worlds.
    """

    def __init__(self, n: int, obs_space, act_space, episode_steps: int, recorded, nsub: int):
        super().__init__(n, obs_space, act_space)
        self.episode_steps, self.nsub = episode_steps, nsub
        self._k = 0
        self._steps = None  # the null stand-in: no physics
        self._obs = np.zeros((n, *obs_space.shape), dtype=np.float32)
        self._t = np.zeros(n, dtype=int)
        if recorded is not None:
            cores = local_cores()
            self._rollout = rollout.Rollout(nthread=cores)
            self._datas = [mujoco.MjData(recorded[0][0][0]) for _ in range(cores)]
            reps = -(-n // len(recorded[0][0]))
            self._steps = [
                ((models * reps)[:n], np.tile(s, (reps, 1))[:n], np.tile(c, (reps, 1, 1))[:n])
                for models, s, c in recorded
            ]

    def reset(self):
        self._t[:] = 0
        return self._obs.copy()

    def step_async(self, actions) -> None:
        pass  # the stand-ins ignore the actions (the recorded controls drive the physics)

    def step_wait(self):
        if self._steps is not None:
            models, states, ctrls = self._steps[self._k % len(self._steps)]
            self._rollout.rollout(models, self._datas, states, ctrls, nstep=self.nsub)
        self._k += 1
        self._t += 1
        dones = self._t >= self.episode_steps
        self._t[dones] = 0
        infos = [
            {"terminal_observation": self._obs[i].copy(), "TimeLimit.truncated": True}
            if dones[i]
            else {}
            for i in range(self.num_envs)
        ]
        return self._obs.copy(), np.zeros(self.num_envs, dtype=np.float32), dones, infos

    def close(self) -> None:
        if self._steps is not None:
            self._rollout.close()

    def get_attr(self, attr_name, indices=None):
        return [None] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None) -> None:
        pass

    def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
        return [None] * len(self._get_indices(indices))

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))


def time_ppo(params, venv: VecEnv, n_steps: int) -> tuple[float, float]:
    """PPO ``learn`` env steps/s with the params' training settings, and CPU over wall time
    (of this process and its env workers, if any)."""
    model = build_model(params, normalized(params, venv), params.seed)
    me = psutil.Process()
    c0, t0 = cpu_seconds(me), time.perf_counter()
    model.learn(total_timesteps=n_steps, progress_bar=False)
    wall = time.perf_counter() - t0
    cpu = cpu_seconds(me) - c0
    n = model.num_timesteps
    venv.close()
    return n / wall, cpu / wall


def with_envs(params, n_envs: int):
    """The training settings with ``n_envs`` worlds and as many samples per update."""
    cfg = params.train
    n_steps = cfg.n_steps * cfg.n_envs // n_envs
    if n_steps < 1 or n_steps * n_envs != cfg.n_steps * cfg.n_envs:
        raise ValueError(f"{n_envs} envs do not divide the {cfg.n_steps * cfg.n_envs} samples")
    train = cfg.model_copy(update={"n_envs": n_envs, "n_steps": n_steps})
    return params.model_copy(update={"train": train})


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=32768, help="PPO learn steps per run")
    ap.add_argument("--record-steps", type=int, default=200, help="recorded vec steps")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--envs", default="8,32,128", help="world counts (the first: training)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    params = load_params(profile="paper")
    env = make_env(params)
    spaces = (env.observation_space, env.action_space)
    episode_steps = env.unwrapped.max_steps
    env.close()
    nsub = params.env.frame_skip
    recorded = record_states(params, args.record_steps)
    counts = [int(v) for v in args.envs.split(",")]
    if counts[0] != params.train.n_envs:
        counts = [params.train.n_envs, *counts]
    runs: dict[str, dict[str, list[float]]] = {"null": {}, "physics": {}, "block": {}}
    cpu: dict[str, dict[str, list[float]]] = {"null": {}, "physics": {}, "block": {}}
    for rep in range(args.repeats):
        for kind in runs:
            for n in counts if kind != "block" else counts[:1]:
                p = with_envs(params, n)
                if kind == "block":  # the training vec env, its workers' CPU time included
                    venv = make_vec_env(p, p.seed)
                else:
                    venv = StandInVecEnv(
                        n, *spaces, episode_steps, recorded if kind == "physics" else None, nsub
                    )
                sps, cw = time_ppo(p, venv, args.steps)
                runs[kind].setdefault(str(n), []).append(sps)
                cpu[kind].setdefault(str(n), []).append(cw)
                print(
                    f"run {rep + 1}, {kind}, {n} worlds: {sps:.0f} env steps/s, cpu/wall {cw:.2f}"
                )
    med = {k: {n: float(np.median(v)) for n, v in d.items()} for k, d in runs.items()}
    n_train = str(params.train.n_envs)
    result = {
        "n_envs": params.train.n_envs,
        "target_ppo_env_steps_per_s": 3 * TODAY_PPO,
        "ppo_env_steps_per_s": med,
        "cpu_over_wall": {
            k: {n: float(np.median(v)) for n, v in d.items()} for k, d in cpu.items()
        },
        "ceiling_training_settings": med["physics"][n_train],
        "null_training_settings": med["null"][n_train],
        "block_training_settings": med["block"][n_train],
        "ceiling_over_block": med["physics"][n_train] / med["block"][n_train],
        "runs": runs,
        "steps_per_run": args.steps,
        "machine": machine_info(),
    }
    print(
        f"PPO with the training settings ({n_train} worlds): physics-only world "
        f"{result['ceiling_training_settings']:.0f}, null world "
        f"{result['null_training_settings']:.0f}, the training vec env "
        f"{result['block_training_settings']:.0f} env steps/s; the target "
        f"{result['target_ppo_env_steps_per_s']:.0f}"
    )
    write_json(REPO_ROOT / "benchmarks" / "results" / "ppo_ceiling.json", result)


if __name__ == "__main__":
    main()
