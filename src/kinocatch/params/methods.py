"""The method registry: every catching method's name, where its builder is, and whether it
plans from a launch-state estimate.

This table is the one place a method is named.  The params check every method name they hold
against it when they load (``evaluate.methods``, ``sensitivity.methods``, ``replay.methods``;
the keys of ``evaluate.plan_steps_per_method`` and ``control.preshape_per_method`` must be
planning methods), and :func:`kinocatch.methods.registry.build_methods` builds a method by
calling its entry point.  As in Gymnasium's env registry, an entry point is a
``"module:function"`` string (or the function itself), so that naming a method here imports
nothing of the layers that build it.  A builder is called as ``builder(ctx, name, **kwargs)``
with the build context of :mod:`kinocatch.methods.registry`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

BUILDERS = "kinocatch.methods.registry"


@dataclass(frozen=True)
class MethodSpec:
    """A registered method."""

    entry_point: str | Callable[..., Any]  # "module:function", or the function
    plans: bool  # queries a planner on the launch-state fit (evaluate.plan_steps apply)
    kwargs: Mapping[str, Any] = field(default_factory=dict)  # passed to the builder


def _at(fn: str) -> str:
    return f"{BUILDERS}:{fn}"


METHODS: dict[str, MethodSpec] = {
    # the direct policy executed directly: the paper's baseline
    "baseline": MethodSpec(_at("policy"), plans=False, kwargs={"policy": "direct"}),
    # the residual policy over the scripted interceptor: this artifact's stronger baseline
    "residual_rl": MethodSpec(_at("policy"), plans=False, kwargs={"policy": "residual"}),
    # a manifold reference tracked by the compliant controller
    "ours": MethodSpec(_at("reference"), plans=True),
    # the paper's literal pipeline: one synthesis from the launch reading, never re-queried
    "ours_once": MethodSpec(_at("reference"), plans=True),
    "ours_refined": MethodSpec(_at("refined"), plans=True),
    "ours_stiff": MethodSpec(_at("reference"), plans=True, kwargs={"stiff": True}),
    "ours_no_geo": MethodSpec(_at("reference"), plans=True, kwargs={"manifold": "no_geo"}),
    "ours_replan": MethodSpec(_at("reference"), plans=True, kwargs={"replan": True}),
    "ours_corrected": MethodSpec(_at("corrected"), plans=True, kwargs={"replan": False}),
    "ours_replan_corrected": MethodSpec(_at("corrected"), plans=True, kwargs={"replan": True}),
    "nearest": MethodSpec(_at("nearest"), plans=True),
    "promp": MethodSpec(_at("promp"), plans=True),
    "online_opt": MethodSpec(_at("online_opt"), plans=True),
}


def planning_methods() -> list[str]:
    """The registered methods that plan from a launch-state estimate, in registry order."""
    return [name for name, spec in METHODS.items() if spec.plans]


def check_methods(key: str, names, planning: bool = False) -> None:
    """Raise naming ``key`` if ``names`` holds a name the registry does not (or, with
    ``planning``, one that is not a planning method)."""
    known = planning_methods() if planning else list(METHODS)
    bad = [n for n in names if n not in known]
    if bad:
        what = "planning method" if planning else "method"
        raise ValueError(f"{key}: unknown {what}(s) {bad}; known: {known}")
