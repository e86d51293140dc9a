"""Every catching method behind one interface, for the episode runner.

A method implements ``make_env(params, randomize, render_mode)``, ``reset(env, obs, info)``
and ``step(env, obs) -> gymnasium step tuple``.  It sees only what a real system would see:
the noisy, delayed object observations ``obs[:6]``, from which the planning methods fit the
launch state at their query steps (``evaluate.plan_steps``), and the policy its features.  To
add a method, write such a class and put it in :data:`METHOD_BUILDERS`.

* ``baseline``: the direct RL policy executed directly, the paper's baseline
  (:class:`kinocatch.methods.policy.PolicyMethod` on ``models/direct_policy``);
* ``residual_rl``: the residual policy over a scripted interceptor (``models/residual_policy``),
  this artifact's stronger baseline, not the paper's;
* ``ours``, ``ours_no_geo``, ``ours_stiff``, ``ours_refined``, ``ours_replan``,
  ``ours_corrected``, ``ours_replan_corrected``, ``nearest``, ``promp``: a reference from a
  planner + the compliant controller (:class:`kinocatch.methods.reference.ReferenceMethod`);
* ``online_opt``: the CasADi/IPOPT direct-transcription planner + the same controller.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from kinocatch.manifold.correction import InterceptionCorrection
from kinocatch.manifold.dataset import Dataset
from kinocatch.manifold.dataset import load as load_dataset
from kinocatch.manifold.fit import stage_split
from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.manifold.model import ManifoldModel
from kinocatch.manifold.synthesis import Synthesizer
from kinocatch.methods.baselines import ConditionalProMP, NearestTrajectory
from kinocatch.methods.online_opt import OnlineOptPlanner
from kinocatch.methods.policy import PolicyMethod
from kinocatch.methods.reference import (
    CorrectedPlanner,
    OnlineOptMethod,
    ReferenceMethod,
    RefinedPlanner,
    palm_object_offset,
)
from kinocatch.params import Params, policy_params
from kinocatch.runtime.fanout import Recipe, single_threaded
from kinocatch.world.assets import SceneIndex
from kinocatch.world.env import CatchEnv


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
    folder = f"{policy}_policy"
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
    # the paper's literal pipeline: one synthesis from the launch reading, never re-queried
    "ours_once": lambda ctx: ReferenceMethod("ours_once", ctx.params, ctx.synth("ours")),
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
    """Construct the named methods (:data:`METHOD_BUILDERS`) from the committed artifacts, each
    with its own controller settings (``control.preshape_per_method``)."""
    unknown = [n for n in names if n not in METHOD_BUILDERS]
    if unknown:
        raise ValueError(f"unknown method(s) {unknown}; known: {list(METHOD_BUILDERS)}")
    m = params.manifold
    env = CatchEnv(params, variants=[next(iter(ds.variants))])
    ix = env.scene.ix
    train_idx, _, _ = stage_split(len(ds), m)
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
        ctl = params.control.for_method(name)
        own = (
            ctx
            if ctl is params.control
            else replace(ctx, params=params.model_copy(update={"control": ctl}))
        )
        meth = METHOD_BUILDERS[name](own)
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
