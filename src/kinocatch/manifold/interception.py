"""Where the palm should meet a thrown object: the object's velocity frame and the palm target
at an interception time, given the dataset's mean palm offset from the object in that frame.

Shared by the latent search (:meth:`kinocatch.manifold.synthesis.Synthesizer.refine`), the
interception correction and the dataset's offset itself
(:func:`kinocatch.methods.reference.palm_object_offset`).  The batched and the single-state forms
do the same arithmetic row for row, so they give the same bits.
"""

from __future__ import annotations

import numpy as np

from kinocatch.world.throws import ballistic_states


def velocity_frame(v: np.ndarray) -> np.ndarray:
    """Columns: incoming direction, horizontal normal, 'up' orthogonal to the direction."""
    return velocity_frames(np.asarray(v, dtype=float)[None])[0]


def velocity_frames(v: np.ndarray) -> np.ndarray:
    """:func:`velocity_frame` of each row of ``v`` (B, 3): (B, 3, 3)."""
    v = np.asarray(v, dtype=float)
    e1 = v / (np.sqrt(np.sum(v * v, axis=1)) + 1e-12)[:, None]
    e3 = np.array([0.0, 0.0, 1.0]) - e1 * e1[:, 2:3]
    e3 /= (np.sqrt(np.sum(e3 * e3, axis=1)) + 1e-12)[:, None]
    return np.stack([e1, np.cross(e3, e1), e3], axis=2)


def interception_target(x0: np.ndarray, t_c: float, g, offset: np.ndarray) -> np.ndarray:
    """Palm target at ``t_c``: the ballistic object position plus ``offset`` in its velocity frame.

    ``offset`` is the dataset's mean palm-object offset at t_c in the frame of
    :func:`velocity_frame` (:func:`kinocatch.methods.reference.palm_object_offset`).
    """
    pos, vel = ballistic_states(x0, np.array([t_c]), g)
    return pos[0] + velocity_frame(vel[0]) @ offset
