"""The training environments of the policy: seeded, randomized catching envs behind its
action interface, vectorized for SB3, and the two hashes that decide whether a checkpoint
may be resumed (the training config, and what the env actually does).
"""

from __future__ import annotations

import hashlib
import json

import numpy as np
import torch
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv

from kinocatch.learn.actions import wrap_action_mode
from kinocatch.learn.vec import BlockVecEnv
from kinocatch.params import Params
from kinocatch.runtime.fanout import local_cores
from kinocatch.world.env import CatchEnv

POLICY_FILE = "policy.zip"


VECNORM_FILE = "vecnormalize.pkl"


CONFIG_FILE = "config.json"


def train_config_hash(params: Params) -> str:
    """Hash of the params that shape training (a checkpoint is resumed only on a match).

    Code is not hashed: what the env, its action interface and, in residual mode, the scripted
    base *do* is :func:`behaviour_fingerprint`'s, which a checkpoint must match too.
    """
    keys = ("seed", "env", "objects", "throws", "randomization", "reward", "success", "train")
    dump = {k: params.model_dump()[k] for k in keys}
    # how the envs are spread over processes changes no number (tests/test_vec.py)
    dump["train"].pop("vec_env")
    dump["train"].pop("vec_local_envs")
    if params.train.action_mode == "residual":  # the base plans with the scripted section
        dump["scripted"] = params.scripted.model_dump()
    blob = json.dumps(dump, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def behaviour_fingerprint(params: Params, n_episodes: int = 2) -> str:
    """Hash of a short seeded rollout of the training env (random actions, randomization on).

    The config hash covers the params; this covers what the code does: the env, its action
    interface (the scripted base too, in residual mode), reward, randomization and kinematics.
    A checkpoint is resumed only if the fingerprint it was written with matches, so a change
    that alters the training env retrains, while a refactor that keeps every number resumes.
    """
    env = make_env(params)
    rng = np.random.default_rng(0)
    h = hashlib.sha256()
    for ep in range(n_episodes):
        obs, _ = env.reset(seed=ep)
        h.update(obs.tobytes())
        done = False
        while not done:
            a = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32)
            obs, r, term, trunc, _ = env.step(a)
            h.update(obs.tobytes())
            h.update(np.float64(r).tobytes())
            done = term or trunc
    env.close()
    return h.hexdigest()[:16]


def make_env(params: Params, randomize: bool = True, render_mode: str | None = None):
    """One catching env wrapped for the configured action mode."""
    env = CatchEnv(params, randomize=randomize, render_mode=render_mode)
    return wrap_action_mode(env, params.train.action_mode, params.train)


def _env_factory(params: Params, rank: int):
    def _init():
        torch.set_num_threads(1)  # simulation workers: one thread each
        return Monitor(make_env(params, randomize=True), info_keywords=("is_success",))

    return _init


def make_vec_env(params: Params, seed: int, n_envs: int | None = None) -> VecEnv:
    """``n_envs`` seeded training envs (all randomization on), not yet normalized."""
    cfg = params.train
    n = n_envs or cfg.n_envs
    fns = [_env_factory(params, i) for i in range(n)]
    if cfg.vec_env == "subproc" and n > 1:
        venv = SubprocVecEnv(fns, start_method="fork")
    elif cfg.vec_env == "block" and n > 1 and local_cores() > 1:
        # the trainer's process steps a block of its own when asked: one worker fewer (an
        # n_envs below the params' keeps at least one env for the workers)
        local = min(cfg.vec_local_envs, n - 1)
        venv = BlockVecEnv(fns, n_workers=local_cores() - (local > 0), local_envs=local)
    else:
        venv = DummyVecEnv(fns)
    venv.seed(seed)
    return venv
