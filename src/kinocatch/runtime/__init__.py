"""Running catching methods: the method interface (:class:`~kinocatch.runtime.method.CatchMethod`),
the episode runner and its fan-out over Ray workers."""
