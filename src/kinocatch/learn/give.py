"""The give term: a training reward that pays the palm for moving with the object before contact.

The first impact's peak force is set by the object's speed relative to the palm at contact
(about 200 x mass x that speed here); the compliance of the arm acts only after the 4 ms pulse.
So a catch is softer only if the palm is already moving along the object's flight when the
object arrives.  The arm's acceleration limits cap that motion near 1.1 m/s and need about
0.1 s to reach it, so a reward paid inside the 0.3 m zone or at contact comes too late to teach
it.  :func:`give_reward` pays, before the first hand contact, while the object's time to reach
the palm is at most ``window_s``, ``weight * clip(palm velocity along the flight / speed_m_s,
0, 1)`` per control step.  :class:`GiveTerm` adds it to the training env's reward (ground
truth, as the reward's other terms); the policy's observation and action are unchanged, so the
policy it trains is a direct policy like the baseline.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

from kinocatch.params import TeacherGiveParams


def time_to_palm(rel_pos: np.ndarray, rel_vel: np.ndarray) -> float:
    """Seconds until the object reaches the palm at the current closing speed (inf if it is
    not closing).  ``rel_pos``, ``rel_vel``: the object's position and velocity minus the
    palm's."""
    dist = math.sqrt(float(rel_pos @ rel_pos))
    if dist < 1e-9:
        return 0.0
    closing = -float(rel_pos @ rel_vel) / dist
    return dist / closing if closing > 1e-9 else math.inf


def give_reward(
    palm_pos: np.ndarray,
    palm_vel: np.ndarray,
    obj_pos: np.ndarray,
    obj_vel: np.ndarray,
    touched: bool,
    cfg: TeacherGiveParams,
) -> float:
    """The give term of one control step (0 after the first hand contact)."""
    if touched:
        return 0.0
    speed = math.sqrt(float(obj_vel @ obj_vel))
    if speed < 1e-6:
        return 0.0
    if time_to_palm(obj_pos - palm_pos, obj_vel - palm_vel) > cfg.window_s:
        return 0.0
    along = float(palm_vel @ obj_vel) / speed
    return cfg.weight * min(1.0, max(0.0, along / cfg.speed_m_s))


class GiveTerm(gym.Wrapper):
    """A training env whose reward carries :func:`give_reward` (picklable for the workers)."""

    def __init__(self, env: gym.Env, cfg: TeacherGiveParams):
        super().__init__(env)
        self.cfg = cfg

    def step(self, action):
        obs, r, term, trunc, info = self.env.step(action)
        base = self.env.unwrapped
        obj = base.object_state()
        palm, _ = base.palm_pose()
        touched = base.rec.first_contact_t is not None
        r += give_reward(palm, base.palm_velocity(), obj[:3], obj[3:], touched, self.cfg)
        return obs, r, term, trunc, info


def give_wrapper(cfg: TeacherGiveParams):
    """``env -> GiveTerm(env, cfg)``, for :func:`kinocatch.learn.snapshots.snapshot_train`."""

    def wrap(env: gym.Env) -> gym.Env:
        return GiveTerm(env, cfg)

    return wrap


def run_tag(cfg: TeacherGiveParams) -> str:
    """The name of the give term's settings in a training run's hash."""
    return "give:" + cfg.model_dump_json()
