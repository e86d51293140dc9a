"""Action interfaces for the learned policy, as Gymnasium wrappers over ``CatchEnv``.

``CatchEnv`` itself takes joint-target increments plus a grasp synergy (``joint`` mode).  Two
alternatives are compared on a short training budget (docs/design.md):

* ``cartesian``: ``action[:6]`` is a palm twist (linear m/s, angular rad/s, scaled from
  [-1, 1]) mapped to joint velocities by damped least squares on MuJoCo's site Jacobian;
  ``action[6]`` is the grasp synergy.
* ``residual``: a scripted interceptor (:mod:`kinocatch.control.interceptor`) planned from a
  least-squares ballistic fit of the *observed* object states so far gives a base joint target
  and synergy;
  the policy adds a bounded correction to the joint targets (seven entries times
  ``residual_scale_rad``; none when it is 0) and one to the synergy (times
  ``residual_synergy``); with ``residual_give_m_s`` > 0 one more entry changes the palm speed
  of the base's give by that many m/s per unit around its default
  (``scripted.contact_palm_speed_m_s``), so the policy decides how much to give per throw.
  :class:`ResidualLayout` says where each part sits in the action.
  The base sees only what the policy sees (noisy, delayed object estimates), never the true
  state.  With ``residual_fit_obs`` the policy also sees what the base plans from: the
  least-squares launch fit of every reading so far, as the fitted object state now minus the
  latest reading, and the fit's closest approach relative to the palm with its time to go
  (:data:`N_FIT_FEATURES` more observation entries).

With ``fit_obs`` the direct modes (``joint``, ``cartesian``) see the same launch-fit features
(:class:`LaunchFitObservation`): a least-squares ballistic fit of the perceived object readings
is observation (the paper's interception geometry), not a planner; nothing scripted acts.

Whatever the mode, the environment records joint-space ``q`` and ``qdot``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from kinocatch.params import ScriptedParams
from kinocatch.world.assets import as_slice
from kinocatch.world.env import CatchEnv, checked_action
from kinocatch.world.throws import LaunchFit, ballistic_state

ACTION_MODES = ("joint", "cartesian", "residual")

N_FIT_FEATURES = 10  # fit now - reading (6), fitted closest approach - palm (3), time to go


def fit_features(base: CatchEnv, x0: np.ndarray, last_reading: np.ndarray) -> np.ndarray:
    """The :data:`N_FIT_FEATURES` launch-fit features: the fitted object state now minus the
    latest reading, the fit's closest approach relative to the palm, and its time to go."""
    now = ballistic_state(x0, base.data.time, base.g)
    palm, _ = base.palm_pose()
    pred, ttg = base.perception.approach(now, palm)
    return np.concatenate([now - last_reading, pred - palm, [ttg]])


def _extended_space(space: spaces.Box) -> spaces.Box:
    inf = np.full(N_FIT_FEATURES, np.inf, dtype=np.float32)
    return spaces.Box(
        np.concatenate([space.low, -inf]), np.concatenate([space.high, inf]), dtype=np.float32
    )


class LaunchFitObservation(gym.Wrapper):
    """Appends the launch-fit features of every object reading so far to the observation."""

    def __init__(self, env: gym.Env):
        super().__init__(env)
        self.observation_space = _extended_space(env.observation_space)

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        base: CatchEnv = self.env.unwrapped
        self.fit.add(base.data.time, obs[:6])
        x0 = self.fit.estimate()
        return np.concatenate([obs, fit_features(base, x0, self.fit.last)]).astype(np.float32)

    def reset(self, **kwargs) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self.fit = LaunchFit(self.env.unwrapped.g)  # every object reading of the episode
        return self._observe(obs), info

    def step(self, action):
        obs, r, term, trunc, info = self.env.step(action)
        return self._observe(obs), r, term, trunc, info


class CartesianAction(gym.ActionWrapper):
    """Palm twist + grasp (7-D) -> joint increments + grasp (8-D) by damped least squares
    (the twist is checked by :func:`~kinocatch.world.env.checked_action` first).

    ``qd = J^T (J J^T + damping^2 I)^-1 twist`` with ``J`` the palm site's 6 x 7 arm Jacobian
    (``mj_jacSite``), solved by MuJoCo's Cholesky routines on preallocated buffers (the call
    runs at every control step of training).
    """

    def __init__(self, env: gym.Env, max_lin_m_s: float, max_ang_rad_s: float, damping: float):
        super().__init__(env)
        self.max_lin, self.max_ang, self.damping = max_lin_m_s, max_ang_rad_s, damping
        self.action_space = spaces.Box(-1.0, 1.0, shape=(7,), dtype=np.float32)
        self._buffers(env.unwrapped)

    def _buffers(self, base: CatchEnv) -> None:
        self._nv = base.model.nv
        self._jac = np.zeros((6, self._nv))  # rows 0-2 translational, 3-5 rotational
        self._arm = as_slice(base.scene.ix.arm_dof)
        self._damp = self.damping**2 * np.eye(6)
        self._gram = np.empty((6, 6))
        self._twist = np.empty((6, 1))
        self._y = np.empty((6, 1))
        self._vmax = base.params.env.arm.vel_limit_rad_s
        self._lo, self._hi = np.full(7, -1.0), np.full(7, 1.0)

    def action(self, action):
        a = checked_action(action, self.action_space.shape[0])
        base: CatchEnv = self.env.unwrapped
        if self._nv != base.model.nv:  # the model was rebuilt
            self._buffers(base)
        jac = self._jac
        mujoco.mj_jacSite(base.model, base.data, jac[:3], jac[3:], base.scene.ix.palm_site)
        J = jac[:, self._arm]
        np.matmul(J, J.T, out=self._gram)
        self._gram += self._damp
        mujoco.mju_cholFactor(self._gram, 0.0)
        self._twist[:3, 0] = a[:3] * self.max_lin
        self._twist[3:, 0] = a[3:6] * self.max_ang
        mujoco.mju_cholSolve(self._y, self._gram, self._twist)
        qd = J.T @ self._y[:, 0]
        qd /= self._vmax
        out = np.empty(8, dtype=np.float32)  # float32 entries, as the astype of a concatenation
        out[:7] = np.minimum(np.maximum(qd, self._lo, out=qd), self._hi, out=qd)  # == np.clip
        out[7] = a[6]
        return out


@dataclass(frozen=True)
class ResidualLayout:
    """Where the parts of the residual action sit: joint corrections, synergy, give."""

    joint: slice  # empty without joint corrections (residual_scale_rad 0)
    synergy: int
    give: int | None  # None without a give action (residual_give_m_s 0)

    @classmethod
    def of(cls, residual_scale_rad: float, residual_give_m_s: float) -> ResidualLayout:
        n_joint = 7 if residual_scale_rad > 0 else 0
        give = n_joint + 1 if residual_give_m_s > 0 else None
        return cls(slice(0, n_joint), n_joint, give)

    @property
    def size(self) -> int:
        return self.synergy + 1 + (self.give is not None)


class ResidualScripted(gym.Wrapper):
    """Scripted interceptor from observed states + a bounded learned correction (see the layout)."""

    def __init__(
        self,
        env: gym.Env,
        cfg: ScriptedParams,
        residual_scale_rad: float,
        residual_synergy: float,
        replan_steps: tuple[int, ...],
        residual_give_m_s: float = 0.0,
        fit_obs: bool = False,
    ):
        super().__init__(env)
        from kinocatch.control.interceptor import ScriptedCatcher  # noqa: PLC0415 (scripted imports env)

        self.catcher = ScriptedCatcher(cfg)
        self.scale = residual_scale_rad
        self.syn_scale = residual_synergy
        self.replan_steps = set(replan_steps)
        self.give_scale = residual_give_m_s
        self.layout = ResidualLayout.of(residual_scale_rad, residual_give_m_s)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(self.layout.size,), dtype=np.float32)
        self.fit_obs = fit_obs
        if fit_obs:
            self.observation_space = _extended_space(env.observation_space)

    def _fit(self) -> np.ndarray:
        """Launch-state fit of the readings so far (computed once per control step)."""
        if self._x0 is None:
            self._x0 = self.fit.estimate()
        return self._x0

    def _replan(self, warm: dict | None = None) -> None:
        self.catcher.reset(self.env.unwrapped, self._fit(), warm)
        self.catcher.t_start_cushion = None

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        if not self.fit_obs:
            return obs
        extra = fit_features(self.env.unwrapped, self._fit(), self.fit.last)
        return np.concatenate([obs, extra]).astype(np.float32)

    def reset(self, **kwargs) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self.fit = LaunchFit(self.env.unwrapped.g)  # every object reading of the episode
        self.fit.add(0.0, obs[:6])
        self._k, self._x0 = 0, None
        self.replanned = False  # whether the last step re-planned the base
        self._replan()
        return self._observe(obs), info

    def step(self, action):
        a = checked_action(action, self.action_space.shape[0])
        base: CatchEnv = self.env.unwrapped
        lay = self.layout
        if lay.give is not None:
            default = self.catcher.cfg.contact_palm_speed_m_s
            self.catcher.speed = max(0.0, default + a[lay.give] * self.give_scale)
        q, syn, qd = self.catcher.command(base, obj=self.fit.last)
        h = base.params.env.hand
        syn = syn + a[lay.synergy] * self.syn_scale
        syn = float(np.clip(syn, h.open_synergy, h.closed_synergy))
        if self.scale > 0:  # joint corrections (none in the layout at scale 0)
            q = q + a[lay.joint] * self.scale
        obs, r, term, trunc, info = base.step_command(q, syn, qd)
        self._k += 1
        self.fit.add(base.data.time, obs[:6])
        self._x0 = None
        self.replanned = self._k in self.replan_steps and base.rec.first_contact_t is None
        if self.replanned:
            cushion, speed = self.catcher.t_start_cushion, self.catcher.speed
            # cold-started IK: the same target always gives the same joint solution (no path
            # dependence through the redundant 7th DoF), so the recorded catches form one
            # consistent family for the manifold
            self._replan()
            self.catcher.t_start_cushion, self.catcher.speed = cushion, speed
        return self._observe(obs), r, term, trunc, info


def wrap_action_mode(env: CatchEnv, mode: str, cfg) -> gym.Env:
    """Wrap ``env`` for action ``mode`` (one of :data:`ACTION_MODES`); ``cfg``: TrainParams."""
    if mode == "joint":
        return LaunchFitObservation(env) if cfg.fit_obs else env
    if mode == "cartesian":
        env = LaunchFitObservation(env) if cfg.fit_obs else env
        return CartesianAction(env, cfg.cartesian_lin_m_s, cfg.cartesian_ang_rad_s, cfg.dls_damping)
    if mode == "residual":
        return ResidualScripted(
            env,
            env.params.scripted,
            cfg.residual_scale_rad,
            cfg.residual_synergy,
            tuple(cfg.replan_steps),
            cfg.residual_give_m_s,
            cfg.residual_fit_obs,
        )
    raise ValueError(f"unknown action mode '{mode}', expected one of {ACTION_MODES}")
