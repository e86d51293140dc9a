"""The catching methods of Table I, each behind :class:`kinocatch.runtime.method.CatchMethod`:
the scripted catcher, the learned policies, the reference-tracking methods (the manifold, the
data-driven baselines, the online optimizer) and the registry that builds them from the
committed artifacts."""
