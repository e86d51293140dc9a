"""Methods that plan a reference trajectory and track it with the compliant controller:
the manifold methods (``ours`` and its variants), the data-driven baselines (``nearest``,
``promp``) and ``online_opt``, all behind :class:`ReferenceMethod`."""

from __future__ import annotations

import time

import numpy as np
import torch

from kinocatch.control.impedance import CompliantController
from kinocatch.manifold.correction import InterceptionCorrection
from kinocatch.manifold.dataset import Dataset
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.interception import velocity_frame
from kinocatch.manifold.synthesis import Synthesizer
from kinocatch.methods.online_opt import OnlineOptPlanner
from kinocatch.params import Params
from kinocatch.params.stages import is_schedule
from kinocatch.runtime.fanout import Recipe
from kinocatch.world.env import CatchEnv
from kinocatch.world.throws import LaunchFit, ballistic_state


class ReferenceMethod:
    """Plan a reference from the estimated launch state, track it compliantly.

    ``planner.synthesize(x0) -> Reference``.  The method queries its planner at the control
    steps ``plan_steps`` (default: :meth:`~kinocatch.params.EvaluateParams.plan_steps_of` its
    name), each time on the least-squares ballistic fit of every observation so far (step 0: the
    first observation alone, at launch).  Until the first query the arm holds its start pose;
    each later query replaces the reference (same time base: seconds since launch), and after
    the last one the reference runs open loop.  With ``replan`` the planner is re-queried at
    every control step after the first query, until first contact.
    """

    def __init__(
        self,
        name: str,
        params: Params,
        planner,
        stiff: bool = False,
        replan: bool = False,
        plan_steps: list[int] | None = None,
    ):
        self.name, self.params, self.planner = name, params, planner
        self.ctrl = CompliantController(params.control, stiff=stiff)
        self.replan = replan
        self.plan_steps = plan_steps  # validated by the setter
        self.replan_ms: list[float] = []  # every query after the first
        self.plan_ms: list[float] = []  # one per episode: the first planning query
        self.ood_flags: list[bool] = []  # per episode: the last query's state was out of dist.
        self.recipe: Recipe | None = None  # set by build_methods (rebuilds it on a worker)

    log_attrs = ("plan_ms", "replan_ms", "ood_flags")  # per-episode logs (runtime.fanout)

    @property
    def plan_steps(self) -> list[int]:
        return self._plan_steps

    @plan_steps.setter
    def plan_steps(self, steps: list[int] | None) -> None:
        if steps is None:
            steps = self.params.evaluate.plan_steps_of(self.name)
        steps = [int(k) for k in steps]
        if not is_schedule(steps):
            raise ValueError(
                f"{self.name}: plan_steps must be a non-empty, strictly increasing list of "
                f"steps >= 0, got {steps}"
            )
        self._plan_steps = steps
        self._later = set(steps[1:])  # the refining queries

    def make_env(self, params: Params, randomize: bool = True, render_mode: str | None = None):
        return CatchEnv(params, randomize=randomize, render_mode=render_mode)

    def _estimate(self, base) -> np.ndarray:
        return self.fit.estimate()

    def _plan(self, base, x0: np.ndarray):
        return self.planner.synthesize(x0)

    def reset(self, env, obs: np.ndarray, info: dict) -> None:
        base = env.unwrapped
        # the launch fit of every object reading so far (older ones fading with forgetting)
        ev = self.params.evaluate
        self.fit = LaunchFit(
            base.g,
            forgetting=ev.fit_forgetting,
            reset_sigma=ev.fit_reset_sigma,
            reset_count=ev.fit_reset_count,
        )
        self.fit.add(base.data.time, obs[:6])
        self._q_start = base.data.qpos[base.scene.ix.arm_qpos].copy()
        self.planned = False
        if self.plan_steps[0] == 0:
            self._start(base, self.fit.last)

    def _start(self, base, x0: np.ndarray) -> None:
        t0 = time.perf_counter()
        ref = self._plan(base, x0)
        self.plan_ms.append((time.perf_counter() - t0) * 1e3)
        self.ood_flags.append(bool(ref.out_of_distribution[0]))
        self.ctrl.reset(base, ref.times[0], ref.q[0], ref.qd[0], ref.t_c[0])
        self.planned = True

    def _requery(self, base) -> None:
        t0 = time.perf_counter()
        ref = self._plan(base, self._estimate(base))
        self.ctrl.set_reference(ref.times[0], ref.q[0], ref.qd[0], ref.t_c[0])
        self.replan_ms.append((time.perf_counter() - t0) * 1e3)
        self.ood_flags[-1] = bool(ref.out_of_distribution[0])  # the reference that runs

    def step(self, env, obs: np.ndarray):
        base = env.unwrapped
        if base.steps > 0:
            self.fit.add(base.data.time, obs[:6])
        k = self.fit.n - 1  # observations after the launch one
        if not self.planned:
            if k >= self.plan_steps[0]:
                self._start(base, self._estimate(base))
            else:  # still estimating the launch state: hold the start pose, hand pre-shaped
                return base.step_command(self._q_start, self.params.control.preshape_synergy)
        elif self.ctrl.sense(base) is None and (self.replan or k in self._later):
            self._requery(base)
        return self.ctrl.step(base, obs[:6])


class RefinedPlanner:
    """Manifold synthesis + natural-gradient latent refinement (``ours_refined``)."""

    def __init__(self, synth: Synthesizer, params: Params, fk: ArmFK, target_offset: np.ndarray):
        self.synth, self.params, self.fk, self.offset = synth, params, fk, target_offset

    def synthesize(self, x0):
        m = self.params.manifold
        return self.synth.refine(
            x0,
            self.fk,
            np.asarray(self.params.env.gravity),
            self.offset,
            m.refine_steps,
            m.refine_rho,
            m.refine_lambda,
            m.refine_beta,
            m.refine_fd_eps,
            m.refine_impact_weight,
            m.refine_halvings,
        )


class CorrectedPlanner:
    """Manifold synthesis + :class:`~kinocatch.manifold.correction.InterceptionCorrection`."""

    def __init__(self, synth: Synthesizer, correction: InterceptionCorrection):
        self.synth, self.correction = synth, correction

    def synthesize(self, x0):
        return self.correction(self.synth.synthesize(x0), x0)


class OnlineOptMethod(ReferenceMethod):
    """``online_opt``: plan with IPOPT from the estimated launch state, then track compliantly."""

    log_attrs = (*ReferenceMethod.log_attrs, "planner.solve_times_ms")

    def __init__(self, params: Params, planner: OnlineOptPlanner):
        super().__init__("online_opt", params, planner)

    def reset(self, env, obs: np.ndarray, info: dict) -> None:
        self.planner.reset()  # every episode plans from scratch (independent of the last)
        super().reset(env, obs, info)

    def _plan(self, base, x0: np.ndarray):
        q0 = base.data.qpos[base.scene.ix.arm_qpos].copy()
        ref, _ = self.planner.plan(x0, q0, base.scene.variant.bounding_radius, base.command_time)
        return ref


def palm_object_offset(ds: Dataset, fk: ArmFK, g, idx: np.ndarray) -> np.ndarray:
    """Mean palm offset from the object at t_c in the dataset, in the object's velocity frame."""
    q, _ = ds.q_qd()
    qc = q[idx, ds.horizon_pre - 1].astype(np.float64)
    with torch.no_grad():
        palm = fk(torch.as_tensor(qc))[0].numpy()
    offs = []
    for k, i in enumerate(idx):
        xs = ballistic_state(ds.cond[i], ds.t_c[i], g)
        offs.append(velocity_frame(xs[3:]).T @ (palm[k] - xs[:3]))
    return np.mean(offs, axis=0)
