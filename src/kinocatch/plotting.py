"""Figures: object variants, filmstrips, throw statistics (MuJoCo offscreen rendering).

Rendering needs an OpenGL backend; on headless machines set ``MUJOCO_GL=egl`` before mujoco is
imported (the notebooks do this in their first cell).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import mujoco
import numpy as np
import pandas as pd

from kinocatch.assets import SceneIndex, build_model
from kinocatch.objects import make_variants
from kinocatch.params import Params

SHAPE_LABEL = {
    "box": "box",
    "sphere": "sphere",
    "ellipsoid": "ellipsoid",
    "cylinder": "cylinder",
    "capsule": "capsule",
}


def render_variant(params: Params, name: str, width: int, height: int) -> np.ndarray:
    """One object variant alone, close up, tilted so its 3-D shape shows."""
    variant = make_variants(params.objects)[name]
    model = build_model(params, variant)
    data = mujoco.MjData(model)
    ix = SceneIndex(model)
    qa = ix.object_qpos
    pos = np.array([1.5, 2.0, 0.2])
    data.qpos[qa : qa + 3] = pos
    ang = np.deg2rad(35.0)
    data.qpos[qa + 3 : qa + 7] = [np.cos(ang / 2), np.sin(ang / 2), 0.0, 0.0]
    mujoco.mj_forward(model, data)
    cam = mujoco.MjvCamera()
    cam.lookat[:] = pos
    cam.distance = 0.22
    cam.azimuth = 135.0
    cam.elevation = -25.0
    with mujoco.Renderer(model, height=height, width=width) as r:
        r.update_scene(data, cam)
        return r.render()


def object_variants_figure(params: Params, width: int, height: int):
    """Two rows like the paper's object figure: larger (top), smaller (bottom)."""
    variants = make_variants(params.objects)
    scales = sorted(params.objects.scales, key=lambda s: -params.objects.scales[s])
    shapes = list(params.objects.shapes)
    fig, axes = plt.subplots(
        len(scales), len(shapes), figsize=(2.2 * len(shapes), 2.4 * len(scales))
    )
    axes = np.atleast_2d(axes)
    for i, sc in enumerate(scales):
        for j, sh in enumerate(shapes):
            v = variants[f"{sh}_{sc}"]
            ax = axes[i, j]
            ax.imshow(render_variant(params, v.name, width, height))
            dims = " x ".join(f"{x:.1f}" for x in v.dims_mm)
            ax.set_title(
                f"({chr(97 + j)}{i + 1}) {SHAPE_LABEL[sh]}\n{sc} x{v.scale:g}: {dims} mm",
                fontsize=8,
            )
            ax.axis("off")
    fig.tight_layout()
    return fig


def filmstrip_figure(frames: list[np.ndarray], times: list[float], title: str = ""):
    """Frames side by side with their times."""
    fig, axes = plt.subplots(1, len(frames), figsize=(2.3 * len(frames), 2.6))
    for ax, f, t in zip(np.atleast_1d(axes), frames, times, strict=True):
        ax.imshow(f)
        ax.set_title(f"t = {t:.2f} s", fontsize=9)
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def throw_statistics_figure(stats: pd.DataFrame, catch_zone=None):
    """Histograms of throw speed and flight time, and target points (top view and side view)."""
    fig, axes = plt.subplots(1, 4, figsize=(15, 3.2))
    axes[0].hist(stats["speed_m_s"], bins=40, color="tab:blue")
    axes[0].set_xlabel("launch speed (m/s)")
    axes[0].set_ylabel("throws")
    axes[1].hist(stats["flight_time_s"], bins=40, color="tab:orange")
    axes[1].set_xlabel("flight time to target (s)")
    axes[2].scatter(stats["target_x"], stats["target_y"], s=3, alpha=0.5)
    axes[2].set_xlabel("target x (m)")
    axes[2].set_ylabel("target y (m)")
    axes[2].set_title("interception points, top view", fontsize=9)
    axes[3].scatter(stats["target_x"], stats["target_z"], s=3, alpha=0.5, color="tab:green")
    axes[3].set_xlabel("target x (m)")
    axes[3].set_ylabel("target z (m)")
    axes[3].set_title("interception points, side view", fontsize=9)
    for ax in axes[2:]:
        ax.set_aspect("equal")
    fig.tight_layout()
    return fig
