"""Figures of the evaluate stage: catch-sequence filmstrips and impact profiles.

(Apart from :mod:`kinocatch.report.plotting` so that DVC's per-file dependencies keep the earlier
stages independent of these figures.)
"""

from __future__ import annotations

import warnings

import matplotlib.pyplot as plt
import numpy as np

from kinocatch.runtime.episodes import run_episodes
from kinocatch.world.metrics import contact_approach, pulse_width

METHOD_COLORS = {"baseline": "tab:red", "ours": "tab:blue"}


def record_episode(
    method,
    env,
    seed: int,
    cameras: tuple[str, ...] = (),
    n_frames: int = 0,
    window: tuple[float, float] = (-0.25, 0.45),
):
    """Run one episode through ``run_episodes``, optionally filming it with ``cameras``.

    Returns (its metrics row, the substep record arrays, frames): ``frames`` maps each camera
    to ``(image, time)`` pairs inside ``window`` around first contact (around the object's
    closest approach to the palm without contact), ``n_frames`` evenly spaced ones, or every
    control step when 0.  Filmed, the episode runs twice: once to find the control steps to
    film (first contact is known only afterwards), then again with the same seed, rendering
    only those steps (a frame costs far more than a control step in software rendering).
    """
    base = env.unwrapped
    times: list[float] = []

    def clock(_k, e) -> None:
        times.append(e.unwrapped.data.time)

    df = run_episodes(
        base.params, method, [seed], env=env, progress=False, on_step=clock if cameras else None
    )
    rec = base.rec.arrays()
    rec["first_contact_t"] = base.rec.first_contact_t
    if not cameras:
        return df.iloc[0].to_dict(), rec, {}
    t = np.asarray(times)
    t_c = base.rec.first_contact_t
    if t_c is None:  # a miss without contact: around the object's closest approach
        t_c = float(rec["t"][np.argmin(rec["palm_dist"])]) if rec["t"].size else t[len(t) // 2]
    if n_frames:
        want = np.linspace(t_c + window[0], t_c + window[1], n_frames)
        pick = [int(np.argmin(np.abs(t - w))) for w in want]
    else:
        pick = np.nonzero((t >= t_c + window[0]) & (t <= t_c + window[1]))[0].tolist()

    shots: dict[int, dict[str, np.ndarray]] = {}
    replay: list[float] = []

    def grab(_k, e) -> None:
        u = e.unwrapped
        if len(replay) in pick:
            shots[len(replay)] = {}
            for c in cameras:
                u.camera = c
                shots[len(replay)][c] = e.render()
        replay.append(u.data.time)

    camera = base.camera
    run_episodes(base.params, method, [seed], env=env, progress=False, on_step=grab)
    base.camera = camera
    if replay != times:
        raise RuntimeError(
            f"record_episode: the replay of throw {seed} diverged from its first run "
            "(the episode is not deterministic given its seed); cannot film it"
        )
    frames = {c: [(shots[k][c], float(t[k])) for k in pick] for c in cameras}
    return df.iloc[0].to_dict(), rec, frames


def first_catch(method, env, seeds, max_tries: int) -> int | None:
    """The first of ``seeds`` (at most ``max_tries``) that ``method`` catches, or None."""
    for s in list(seeds)[:max_tries]:
        df = run_episodes(env.unwrapped.params, method, [int(s)], env=env, progress=False)
        if bool(df["success"].iloc[0]):
            return int(s)
    return None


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

    Top: contact force on the object aligned at its peak; bottom: the object's speed relative
    to the palm aligned at first contact.  Each panel shows the median over the episodes with
    contact and the interquartile band (both >= 0 by construction), with the median peak,
    force-pulse width and relative contact speed in the titles.  A catch that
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
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # a time with no episode
                lo, med, hi = np.nanpercentile(Y, [25, 50, 75], axis=0)
            a = ax[r, c]
            a.plot(g, med, color=col, label="median")
            a.fill_between(g, lo, hi, color=col, alpha=0.2, label="interquartile range")
            a.grid(alpha=0.3)
            a.legend(loc="upper right", fontsize=8)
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
        ax[0, c].set_ylim(bottom=0.0)
        ax[1, c].set_ylim(bottom=0.0)
        ax[0, c].set_xlabel("time from force peak (s)")
        ax[1, c].set_xlabel("time from first contact (s)")
    ax[0, 0].set_ylabel("contact force on object (N)")
    ax[1, 0].set_ylabel("object speed relative to palm (m/s)")
    fig.tight_layout()
    return fig


def catch_sequences_figure(sequences: list[tuple[str, int, list, bool]]):
    """Rows of filmstrips: (label, seed, [(frame, t), ...], success) per row.

    The evaluate stage gives two rows per method and throw: the scene camera and a close-up
    of the hand around first contact.
    """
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
    fig.text(
        0.5,
        0.0,
        "Green dot: the palm site (the palm's centre, where a catch is aimed).  Close-up rows: "
        "the same episode around first contact, or around the object's closest approach when "
        "it never touched the hand.",
        ha="center",
        va="top",
        fontsize=8,
    )
    return fig
