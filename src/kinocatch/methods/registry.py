"""Building the catching methods of the method registry (:data:`kinocatch.params.METHODS`).

A method implements ``make_env(params, randomize, render_mode)``, ``reset(env, obs, info)``
and ``step(env, obs) -> gymnasium step tuple``.  It sees only what a real system would see:
the noisy, delayed object observations ``obs[:6]``, from which the planning methods fit the
launch state at their query steps (``evaluate.plan_steps``), and the policy its features.  The
registry names each method and its builder here; a builder is called as
``builder(ctx, name, **kwargs)`` with the :class:`BuildContext` (params, artifacts, FK).

* ``baseline``: the direct RL policy executed directly, the paper's baseline
  (:class:`kinocatch.methods.policy.PolicyMethod` on ``models/direct_policy``);
* ``residual_rl``: the residual policy over a scripted interceptor (``models/residual_policy``),
  this artifact's stronger baseline, not the paper's;
* ``ours``, ``ours_once``, ``ours_no_geo``, ``ours_stiff``, ``ours_refined``, ``ours_replan``,
  ``ours_corrected``, ``ours_replan_corrected``, ``nearest``, ``promp``: a reference from a
  planner + the compliant controller (:class:`kinocatch.methods.reference.ReferenceMethod`);
* ``online_opt``: the CasADi/IPOPT direct-transcription planner + the same controller.
"""

from __future__ import annotations

import importlib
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
from kinocatch.params import METHODS, MethodSpec, Params, policy_params
from kinocatch.params.methods import check_methods
from kinocatch.runtime.fanout import Recipe, single_threaded
from kinocatch.world.assets import SceneIndex
from kinocatch.world.env import CatchEnv


@dataclass
class BuildContext:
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


def policy(ctx: BuildContext, name: str, policy: str):
    """A trained policy executed directly (``models/<policy>_policy``)."""
    folder = f"{policy}_policy"
    return PolicyMethod.load(ctx.root / "models" / folder, policy_params(ctx.params, policy))


def reference(ctx: BuildContext, name: str, manifold: str = "ours", **kw):
    """The compliant controller tracking a reference of ``models/manifold/<manifold>``."""
    return ReferenceMethod(name, ctx.params, ctx.synth(manifold), **kw)


def nearest(ctx: BuildContext, name: str):
    return ReferenceMethod(name, ctx.params, NearestTrajectory(ctx.ds, ctx.train_idx))


def online_opt(ctx: BuildContext, name: str):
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


def refined(ctx: BuildContext, name: str):
    p = ctx.params
    planner = RefinedPlanner(ctx.synth("ours"), p, ctx.fk, ctx.offset())
    return ReferenceMethod(name, p, planner)


def corrected(ctx: BuildContext, name: str, replan: bool):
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
    return ReferenceMethod(name, p, CorrectedPlanner(synth, correction), replan=replan)


def promp(ctx: BuildContext, name: str):
    ev = ctx.params.evaluate
    model = ConditionalProMP(ctx.ds, ev.promp_basis, ev.promp_ridge, ctx.train_idx)
    return ReferenceMethod(name, ctx.params, model)


def builder_of(spec: MethodSpec):
    """The builder a registry entry names (its ``"module:function"`` imported)."""
    if callable(spec.entry_point):
        return spec.entry_point
    module, _, fn = spec.entry_point.partition(":")
    return getattr(importlib.import_module(module), fn)


@single_threaded()  # as on a Ray worker
def build_methods(params: Params, root: Path, ds: Dataset, names: list[str]) -> dict:
    """Construct the named methods (:data:`kinocatch.params.METHODS`) from the committed
    artifacts, each with its own controller settings (``control.preshape_per_method``)."""
    check_methods("build_methods", names)
    m = params.manifold
    env = CatchEnv(params, variants=[next(iter(ds.variants))])
    ix = env.scene.ix
    train_idx, _, _ = stage_split(len(ds), m)
    ctx = BuildContext(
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
        spec = METHODS[name]
        meth = builder_of(spec)(own, name, **spec.kwargs)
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
