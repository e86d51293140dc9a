"""Figures: object variants, filmstrips, throw statistics (MuJoCo offscreen rendering).

Rendering needs an OpenGL backend; on headless machines set ``MUJOCO_GL=egl`` before mujoco is
imported (the notebooks do this in their first cell).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import mujoco
import numpy as np
import pandas as pd

from kinocatch.params import Params
from kinocatch.world.assets import SceneIndex, build_model
from kinocatch.world.objects import make_variants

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
        len(scales), len(shapes), figsize=(2.4 * len(shapes), 3.0 * len(scales))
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
    fig.tight_layout(h_pad=2.0)  # room for the two-line titles between the rows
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


def learning_curves_figure(curve: pd.DataFrame, val: pd.DataFrame):
    """Return, success rate, peak force and per-stage reward shares over training steps."""
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.4))
    if len(curve):
        x = curve["step"]
        ax[0].plot(x, curve["ep_return"], lw=1)
        ax[1].plot(x, curve["success_rate"], lw=1, alpha=0.6, label="training episodes")
        ax[2].plot(x, curve["peak_force_n"], lw=1)
        for k, lab in (
            ("s1", "stage 1"),
            ("s2", "stage 2"),
            ("s3", "stage 3"),
            ("pen", "penalties"),
            ("success", "success bonus"),
        ):
            col = f"reward_{k}"
            if col in curve:
                ax[3].plot(x, curve[col], lw=1, label=lab)
    if len(val):
        ax[1].plot(val["step"], val["val_success_rate"], "o-", label="validation (deterministic)")
    ax[0].set(title="episode return", xlabel="env steps")
    ax[1].set(title="strict success rate", xlabel="env steps", ylim=(0, 1))
    ax[1].legend(fontsize=7)
    ax[2].set(title="mean peak contact force (N)", xlabel="env steps")
    ax[3].set(title="reward per episode by stage", xlabel="env steps")
    ax[3].legend(fontsize=7)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def dataset_coverage_figure(ds, episodes: pd.DataFrame, keep: np.ndarray | None = None):
    """Condition-space coverage (kept vs other launches) and the distribution of t_c."""
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.6))
    x0 = episodes[[f"x0_{i}" for i in range(6)]].to_numpy()
    ok = episodes["success"].to_numpy(dtype=bool) if keep is None else np.asarray(keep, bool)
    for a, (i, j, lab) in zip(
        ax[:3],
        [
            (1, 2, ("launch y (m)", "launch z (m)")),
            (3, 5, ("v_x (m/s)", "v_z (m/s)")),
            (0, 4, ("launch x (m)", "v_y (m/s)")),
        ],
        strict=True,
    ):
        a.scatter(x0[~ok, i], x0[~ok, j], s=4, c="0.7", label="failed or filtered out")
        a.scatter(x0[ok, i], x0[ok, j], s=4, c="tab:blue", label="kept")
        a.set(xlabel=lab[0], ylabel=lab[1])
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7, markerscale=3)
    ax[3].hist(ds.t_c, bins=30, color="tab:blue")
    ax[3].set(title="interception time t_c", xlabel="s", ylabel="count")
    fig.suptitle(f"dataset: {len(ds)} kept trajectories of {len(episodes)} rollouts")
    fig.tight_layout()
    return fig


def dataset_filter_figure(episodes: pd.DataFrame, keep: np.ndarray, ratio: np.ndarray, cfg):
    """Impact measures of the successful episodes before and after the dataset filter."""
    success = episodes["success"].to_numpy(dtype=bool)
    keep = np.asarray(keep, dtype=bool)
    panels = (
        ("relative contact speed (m/s)", episodes["rel_contact_speed_m_s"].to_numpy(float), None),
        ("relative / incoming speed", np.asarray(ratio, float), cfg.max_rel_contact_ratio),
        (
            "peak contact force (N)",
            episodes["peak_contact_force_n"].to_numpy(float),
            cfg.max_peak_force_n,
        ),
    )
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.4))
    for a, (lab, x, thr) in zip(ax, panels, strict=True):
        fin = np.isfinite(x)
        bins = np.histogram_bin_edges(x[fin & success], bins=30) if (fin & success).any() else 10
        a.hist(x[fin & success], bins=bins, color="0.7", label=f"successes ({success.sum()})")
        a.hist(x[fin & keep], bins=bins, color="tab:blue", label=f"kept ({keep.sum()})")
        if thr is not None:
            a.axvline(thr, color="k", ls="--", lw=1, label="threshold")
        a.set(xlabel=lab, ylabel="episodes")
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle("dataset filter: impact measures before (grey) and after (blue)")
    fig.tight_layout()
    return fig
