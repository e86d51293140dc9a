"""Every catching method behind one interface (SPEC 8), for the episode runner.

A method implements ``make_env(params, randomize, render_mode)``, ``reset(env, obs, info)``
and ``step(env, obs) -> gymnasium step tuple``.  It sees only what a real system would see:
the noisy, delayed object observations ``obs[:6]``, from which the planning methods fit the
launch state at their query steps (``evaluate.plan_steps``), and the policy its features.  To
add a method, write such a class and put it in :data:`METHOD_BUILDERS`.

* ``baseline``: the direct RL policy executed directly, the paper's baseline
  (:class:`kinocatch.learn.policy.PolicyMethod` on ``models/policy``);
* ``residual_rl``: the residual policy over a scripted interceptor (``models/residual_policy``),
  this artifact's stronger baseline, not the paper's;
* ``ours``, ``ours_no_geo``, ``ours_stiff``, ``ours_refined``, ``ours_replan``,
  ``ours_corrected``, ``ours_replan_corrected``, ``nearest``, ``promp``: a reference from a
  planner + the compliant controller (:class:`ReferenceMethod`);
* ``online_opt``: the CasADi/IPOPT direct-transcription planner + the same controller.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from kinocatch.manifold.correction import InterceptionCorrection
from kinocatch.manifold.dataset import Dataset
from kinocatch.manifold.dataset import load as load_dataset
from kinocatch.manifold.fit import split_indices
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.interception import velocity_frame
from kinocatch.manifold.model import ManifoldModel
from kinocatch.manifold.synthesis import Synthesizer
from kinocatch.methods.baselines import ConditionalProMP, NearestTrajectory
from kinocatch.methods.online_opt import OnlineOptPlanner
from kinocatch.params import Params, policy_params
from kinocatch.params.stages import is_schedule
from kinocatch.world.assets import SceneIndex
from kinocatch.world.control import CompliantController
from kinocatch.world.env import CatchEnv
from kinocatch.world.fanout import Recipe, single_threaded
from kinocatch.world.throws import ballistic_state, fit_launch_state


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

    log_attrs = ("plan_ms", "replan_ms", "ood_flags")  # per-episode logs (world.fanout)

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
        return fit_launch_state(np.asarray(self._t), np.asarray(self._obs), base.g)

    def _plan(self, base, x0: np.ndarray):
        return self.planner.synthesize(x0)

    def reset(self, env, obs: np.ndarray, info: dict) -> None:
        base = env.unwrapped
        self._t, self._obs = [base.data.time], [np.asarray(obs[:6], dtype=float)]
        self._q_start = base.data.qpos[base.scene.ix.arm_qpos].copy()
        self.planned = False
        if self.plan_steps[0] == 0:
            self._start(base, self._obs[0])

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
            self._t.append(base.data.time)
            self._obs.append(np.asarray(obs[:6], dtype=float))
        k = len(self._obs) - 1  # observations after the launch one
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


@dataclass
class _BuildContext:
    """What the method builders share: params, artifacts, the torch FK and the training split."""

    params: Params
    root: Path
    ds: Dataset
    fk: ArmFK
    train_idx: np.ndarray
    ix: SceneIndex  # of a scene with the arm (its model for kinematics only)
    synths: dict = field(default_factory=dict)
    _offset: np.ndarray | None = None

    def offset(self) -> np.ndarray:
        """The dataset's mean palm-object offset at t_c (:func:`palm_object_offset`), cached."""
        if self._offset is None:
            g = np.asarray(self.params.env.gravity)
            self._offset = palm_object_offset(self.ds, self.fk, g, self.train_idx)
        return self._offset

    def synth(self, variant: str) -> Synthesizer:
        """The (cached) synthesizer of models/manifold/<variant>."""
        if variant not in self.synths:
            model = ManifoldModel.load(self.root / "models" / "manifold" / variant)
            self.synths[variant] = Synthesizer(model, self.params.manifold.ood_threshold)
        return self.synths[variant]


# name -> builder(ctx) of every method; add a method here (and, if it plans from a launch-state
# estimate, to params.PLANNING_METHODS, which a test keeps equal to this minus "baseline")
def _policy(ctx: _BuildContext, policy: str = "direct"):
    from kinocatch.learn.policy import PolicyMethod  # noqa: PLC0415

    folder = "policy" if policy == "direct" else "residual_policy"
    return PolicyMethod.load(ctx.root / "models" / folder, policy_params(ctx.params, policy))


def _online_opt(ctx: _BuildContext):
    p, s = ctx.params, ctx.params.scripted
    planner = OnlineOptPlanner(
        p.online_opt,
        ctx.fk,
        ctx.ix.arm_range,
        p.env.arm.vel_limit_rad_s,
        p.env.arm.acc_limit_rad_s2,
        p.env.gravity,
        s.nominal_catch_point,
        s.min_catch_time_s,
        p.env.max_episode_s - 0.4,
    )
    return OnlineOptMethod(p, planner)


def _refined(ctx: _BuildContext):
    p = ctx.params
    planner = RefinedPlanner(ctx.synth("ours"), p, ctx.fk, ctx.offset())
    return ReferenceMethod("ours_refined", p, planner)


def _corrected(ctx: _BuildContext, replan: bool):
    p, m = ctx.params, ctx.params.manifold
    synth = ctx.synth("ours")
    correction = InterceptionCorrection(
        ctx.ix,
        synth.model,
        ctx.offset(),
        p.env.gravity,
        m.correct_ik_iters,
        m.correct_ik_damping,
        m.correct_rest_weight,
    )
    name = "ours_replan_corrected" if replan else "ours_corrected"
    return ReferenceMethod(name, p, CorrectedPlanner(synth, correction), replan=replan)


def _promp(ctx: _BuildContext):
    ev = ctx.params.evaluate
    promp = ConditionalProMP(ctx.ds, ev.promp_basis, ev.promp_ridge, ctx.train_idx)
    return ReferenceMethod("promp", ctx.params, promp)


METHOD_BUILDERS: dict[str, Callable[[_BuildContext], object]] = {
    "baseline": _policy,  # the direct policy executed directly: the paper's baseline
    "residual_rl": lambda ctx: _policy(ctx, "residual"),  # this artifact's stronger baseline
    "ours": lambda ctx: ReferenceMethod("ours", ctx.params, ctx.synth("ours")),
    "ours_refined": _refined,
    "ours_stiff": lambda ctx: ReferenceMethod(
        "ours_stiff", ctx.params, ctx.synth("ours"), stiff=True
    ),
    "ours_no_geo": lambda ctx: ReferenceMethod("ours_no_geo", ctx.params, ctx.synth("no_geo")),
    "ours_replan": lambda ctx: ReferenceMethod(
        "ours_replan", ctx.params, ctx.synth("ours"), replan=True
    ),
    "ours_corrected": lambda ctx: _corrected(ctx, replan=False),
    "ours_replan_corrected": lambda ctx: _corrected(ctx, replan=True),
    "nearest": lambda ctx: ReferenceMethod(
        "nearest", ctx.params, NearestTrajectory(ctx.ds, ctx.train_idx)
    ),
    "promp": _promp,
    "online_opt": _online_opt,
}


@single_threaded()  # as on a Ray worker
def build_methods(params: Params, root: Path, ds: Dataset, names: list[str]) -> dict:
    """Construct the named methods (:data:`METHOD_BUILDERS`) from the committed artifacts."""
    unknown = [n for n in names if n not in METHOD_BUILDERS]
    if unknown:
        raise ValueError(f"unknown method(s) {unknown}; known: {list(METHOD_BUILDERS)}")
    m = params.manifold
    env = CatchEnv(params, variants=[next(iter(ds.variants))])
    ix = env.scene.ix
    train_idx, _, _ = split_indices(len(ds), m.val_fraction, m.test_fraction, m.split_seed)
    ctx = _BuildContext(
        params,
        Path(root),
        ds,
        ArmFK.palm(ix),
        train_idx,
        ix,
    )
    source = getattr(ds, "source", None)
    out: dict = {}
    for name in names:
        meth = METHOD_BUILDERS[name](ctx)
        meth.name = name
        if source is not None:  # a dataset read from disk: a worker can rebuild the method
            meth.recipe = Recipe(build_method, (params, str(root), source, ds.content_hash(), name))
        out[name] = meth
    env.close()
    return out


def build_method(params: Params, root: str, dataset_path: str, content_hash: str, name: str):
    """One method from the artifacts on disk (what a Ray worker runs to rebuild it)."""
    ds = load_dataset(dataset_path)
    if ds.content_hash() != content_hash:
        raise ValueError(
            f"dataset {dataset_path} changed on disk (hash {ds.content_hash()}, "
            f"expected {content_hash}); rerun the stage"
        )
    return build_methods(params, Path(root), ds, [name])[name]
