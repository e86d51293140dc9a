"""Figures of the evaluate stage: catch-sequence filmstrips and impact profiles (SPEC 8).

(Apart from :mod:`kinocatch.report.plotting` so that DVC's per-file dependencies keep the earlier
stages independent of these figures.)
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from kinocatch.world.episodes import run_episodes
from kinocatch.world.metrics import contact_approach, pulse_width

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
    """Impact profiles, one column per method side by side on shared axes.

    Top: contact force on the object aligned at its peak (mean and one standard deviation,
    with the median peak and median force-pulse width); bottom: the object's speed relative to
    the palm aligned at first contact, with the median relative contact speed.  A catch that
    gives shows as a lower, wider pulse and a smaller speed at contact.
    """
    names = list(records)
    fig, ax = plt.subplots(
        2,
        max(1, len(names)),
        figsize=(5.0 * max(1, len(names)), 6.2),
        squeeze=False,
        sharex="row",
        sharey="row",
    )
    for c, name in enumerate(names):
        recs = records[name]
        col = METHOD_COLORS.get(name)
        for r, (key, anchor, win) in enumerate(
            (("force_n", "peak", (-0.02, 0.06)), ("rel_speed", "contact", (-0.05, 0.3)))
        ):
            g, Y = _aligned(recs, key, anchor, win)
            with np.errstate(all="ignore"):
                mu, sd = np.nanmean(Y, axis=0), np.nanstd(Y, axis=0)
            a = ax[r, c]
            a.plot(g, mu, color=col)
            a.fill_between(g, mu - sd, mu + sd, color=col, alpha=0.2)
            a.grid(alpha=0.3)
        touched = [x for x in recs if x["first_contact_t"] is not None and x["t"].size > 1]
        peak = np.median([x["force_n"].max() for x in touched]) if touched else np.nan
        width = (
            np.median([pulse_width(x["t"], x["force_n"]) for x in touched]) if touched else np.nan
        )
        v_rel = [
            contact_approach(x, x["first_contact_t"])["rel_contact_speed_m_s"] for x in touched
        ]
        v_rel = np.nanmedian(v_rel) if touched else np.nan
        ax[0, c].set_title(
            f"{name} (n={len(touched)}): peak {peak:.1f} N, pulse {width * 1e3:.0f} ms (medians)",
            fontsize=9,
        )
        ax[1, c].set_title(f"{name}: relative contact speed {v_rel:.2f} m/s (median)", fontsize=9)
        ax[0, c].set_xlabel("time from force peak (s)")
        ax[1, c].set_xlabel("time from first contact (s)")
    ax[0, 0].set_ylabel("contact force on object (N)")
    ax[1, 0].set_ylabel("object speed relative to palm (m/s)")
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
