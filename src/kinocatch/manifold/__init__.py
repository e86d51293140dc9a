"""From catches to a trajectory manifold: the dataset and its impact-aware filter, the
conditional autoencoder and its geometry, and online synthesis of reference trajectories."""
