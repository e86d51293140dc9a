"""Figures of the evaluate stage: catch-sequence filmstrips and impact profiles (SPEC 8).

(Apart from :mod:`kinocatch.plotting` so that DVC's per-file dependencies keep the earlier
stages independent of these figures.)
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from kinocatch.evaluation import run_episodes

METHOD_COLORS = {"baseline": "tab:red", "ours": "tab:blue"}


def record_episode(method, env, seed: int, render: bool = False, n_frames: int = 0):
    """Run one episode through ``run_episodes``.

    Returns (its metrics row, the substep record arrays, frames at evenly spaced times).
    """
    base = env.unwrapped
    frames, times = [], []

    def grab(_k, e) -> None:
        frames.append(e.render())
        times.append(base.data.time)

    df = run_episodes(
        base.params, method, [seed], env=env, progress=False, on_step=grab if render else None
    )
    rec = base.rec.arrays()
    rec["first_contact_t"] = base.rec.first_contact_t
    if render and n_frames:
        t_c = base.rec.first_contact_t or times[len(times) // 2]
        want = np.linspace(t_c - 0.25, t_c + 0.45, n_frames)
        pick = [int(np.argmin(np.abs(np.asarray(times) - w))) for w in want]
        frames = [(frames[k], times[k]) for k in pick]
    return df.iloc[0].to_dict(), rec, frames


def _aligned(records: list[dict], key: str, anchor: str, window: tuple[float, float], n=200):
    grid = np.linspace(window[0], window[1], n)
    rows = []
    for r in records:
        t = r["t"]
        if t.size < 2 or r["first_contact_t"] is None:
            continue
        t0 = t[int(np.argmax(r["force_n"]))] if anchor == "peak" else r["first_contact_t"]
        rel = t - t0
        ok = (grid >= rel[0]) & (grid <= rel[-1])
        y = np.full(n, np.nan)
        y[ok] = np.interp(grid[ok], rel, r[key])
        rows.append(y)
    return grid, (np.asarray(rows) if rows else np.full((1, n), np.nan))


def impact_profiles_figure(records: dict[str, list[dict]]):
    """Contact force aligned at its peak, object vertical velocity aligned at first contact."""
    fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
    for name, recs in records.items():
        col = METHOD_COLORS.get(name)
        for a, key, anchor, win, lab in (
            (ax[0], "force_n", "peak", (-0.03, 0.12), "time from force peak (s)"),
            (ax[1], "obj_vz", "contact", (-0.1, 0.4), "time from first contact (s)"),
        ):
            g, Y = _aligned(recs, key, anchor, win)
            with np.errstate(all="ignore"):
                mu, sd = np.nanmean(Y, axis=0), np.nanstd(Y, axis=0)
            a.plot(g, mu, color=col, label=f"{name} (n={len(Y)})")
            a.fill_between(g, mu - sd, mu + sd, color=col, alpha=0.2)
            a.set_xlabel(lab)
    ax[0].set(ylabel="contact force on object (N)", title="impact force, peak-aligned")
    ax[1].set(ylabel="object v_z (m/s)", title="object vertical velocity")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    return fig


def catch_sequences_figure(sequences: list[tuple[str, int, list, bool]]):
    """Rows of filmstrips: (method, seed, [(frame, t), ...], success) per row."""
    n_rows = len(sequences)
    n_cols = max((len(s[2]) for s in sequences), default=1)
    fig, ax = plt.subplots(n_rows, n_cols, figsize=(2.2 * n_cols, 2.3 * n_rows), squeeze=False)
    for r, (name, seed, frames, ok) in enumerate(sequences):
        for c in range(n_cols):
            a = ax[r, c]
            a.axis("off")
            if c < len(frames):
                img, t = frames[c]
                a.imshow(img)
                a.set_title(f"t = {t:.2f} s", fontsize=7)
        ax[r, 0].text(
            -0.08,
            0.5,
            f"{name}\nthrow {seed}\n{'caught' if ok else 'missed'}",
            transform=ax[r, 0].transAxes,
            ha="right",
            va="center",
            fontsize=8,
        )
    fig.tight_layout()
    return fig
