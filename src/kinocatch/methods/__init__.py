"""The catching methods of Table I behind one interface: the registry that builds them from the
committed artifacts, and the baselines (nearest neighbour, ProMP, online optimization)."""
