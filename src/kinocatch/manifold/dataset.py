"""The dataset of successful catching trajectories.

Each successful policy rollout is aligned at its interception instant ``t_c`` (first robot-object
contact) and resampled to a fixed horizon: ``horizon_pre`` samples over ``[0, t_c]`` (both ends
included) and ``horizon_post`` over ``(t_c, t_c + post_window_s]``.  ``interpolation`` is either
``hermite`` (cubic Hermite splines through ``q`` and ``qdot``) or ``linear`` (each linear: a
resampled reference keeps the velocity and acceleration bounds of the recorded one), and the
same interpolation re-times a stored trajectory onto any clock, e.g. back onto the 50 Hz control
grid (:func:`retime`); the round trip is tested.

A sample is ``xi = [q_1..q_H, qdot_1..qdot_H]`` (``D = 14 H``, each ``q_h`` a 7-vector), the
condition ``x_o0`` (6), ``t_c``, variant id, mass and the episode seed.

Times are on the env's control clock (:attr:`kinocatch.world.env.CatchEnv.command_time`: one control
period per step), the clock on which the joint-target limiter, and so the recorded reference,
advances; the physics time of a step varies with the timing jitter.  ``t_c`` (first contact, a
physics time) is mapped onto the control clock by interpolating the step times.
"""

from __future__ import annotations

import hashlib
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.interpolate import CubicHermiteSpline

from kinocatch.io import atomic_file
from kinocatch.params import DatasetFilterParams, DatasetParams
from kinocatch.runtime.fanout import Recipe

N_JOINTS = 7
DATASET_VERSION = 2  # 2: times on the control clock (1: physics time)


def grid_params(
    horizon_pre: int, horizon_post: int, post_window_s: float, interpolation: str = "hermite"
) -> DatasetParams:
    """The part of DatasetParams that :func:`time_grid`, :func:`resample` and :func:`retime`
    use, for code holding only a horizon (and, for the last two, an interpolation)."""
    return DatasetParams(
        n_throws=1,
        seed=0,
        horizon_pre=horizon_pre,
        horizon_post=horizon_post,
        post_window_s=post_window_s,
        interpolation=interpolation,
        # unused by the grid functions; the filter that keeps every success
        filter=DatasetFilterParams(
            max_rel_contact_ratio=None, max_peak_force_n=None, min_trajectories=0
        ),
    )


def time_grid(t_c: float, cfg: DatasetParams) -> np.ndarray:
    """The ``H = horizon_pre + horizon_post`` sample times of a trajectory intercepting at t_c."""
    pre = np.linspace(0.0, t_c, cfg.horizon_pre)
    post = t_c + np.linspace(0.0, cfg.post_window_s, cfg.horizon_post + 1)[1:]
    return np.concatenate([pre, post])


def _interp(t: np.ndarray, q: np.ndarray, qd: np.ndarray, t_new: np.ndarray, method: str):
    """``hermite``: cubic Hermite spline through (q, qd); ``linear``: q and qd each linear."""
    t = np.asarray(t, dtype=float)
    keep = np.concatenate([[True], np.diff(t) > 1e-12])  # drop repeated time stamps
    t, q, qd = t[keep], np.asarray(q)[keep], np.asarray(qd)[keep]
    tn = np.clip(t_new, t[0], t[-1])
    if method == "linear":
        lin = lambda y: np.stack([np.interp(tn, t, y[:, j]) for j in range(y.shape[1])], 1)  # noqa: E731
        return lin(q), lin(qd)
    if method != "hermite":
        raise ValueError(f"unknown interpolation '{method}' (hermite or linear)")
    spl = CubicHermiteSpline(t, q, qd, axis=0, extrapolate=False)
    return spl(tn), spl(tn, 1)


def resample(t: np.ndarray, q: np.ndarray, qd: np.ndarray, t_c: float, cfg: DatasetParams):
    """Resample one trajectory (times ``t``, (n, 7) ``q`` and ``qd``) onto :func:`time_grid`.

    Returns ``(q_H, qd_H)``, each (H, 7).  Raises ``ValueError`` when the record does not span
    ``[0, t_c + post_window_s]``.
    """
    t = np.asarray(t, dtype=float)
    if not 0.0 < t_c:
        raise ValueError(f"interception time must be positive, got {t_c}")
    if t[0] > 1e-9 or t[-1] < t_c + cfg.post_window_s - 1e-9:
        raise ValueError(
            f"trajectory spans [{t[0]:.3f}, {t[-1]:.3f}] s, need [0, {t_c + cfg.post_window_s:.3f}]"
        )
    return _interp(t, q, qd, time_grid(t_c, cfg), cfg.interpolation)


def retime(
    q_h: np.ndarray, qd_h: np.ndarray, t_c: float, cfg: DatasetParams, t_new: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of :func:`resample`: evaluate a stored trajectory at times ``t_new``."""
    return _interp(
        time_grid(t_c, cfg), q_h, qd_h, np.asarray(t_new, dtype=float), cfg.interpolation
    )


def pack(q_h: np.ndarray, qd_h: np.ndarray) -> np.ndarray:
    """``[q_1..q_H, qdot_1..qdot_H]`` as one flat vector (D = 14 H)."""
    return np.concatenate([q_h.reshape(-1), qd_h.reshape(-1)])


def unpack(xi: np.ndarray, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    """Inverse of :func:`pack`; works on (..., D) arrays."""
    xi = np.asarray(xi)
    d = horizon * N_JOINTS
    if xi.shape[-1] != 2 * d:
        raise ValueError(f"xi has {xi.shape[-1]} entries, expected 14*H = {2 * d}")
    lead = xi.shape[:-1]
    return xi[..., :d].reshape(*lead, horizon, N_JOINTS), xi[..., d:].reshape(
        *lead, horizon, N_JOINTS
    )


@dataclass
class Dataset:
    """Arrays of the stored dataset (one row per successful episode)."""

    xi: np.ndarray  # (N, 14 H) float32
    cond: np.ndarray  # (N, 6) initial object state x_o0
    t_c: np.ndarray  # (N,)
    variant_id: np.ndarray  # (N,) int, index into ``variants``
    mass_kg: np.ndarray  # (N,)
    seed: np.ndarray  # (N,) episode seeds
    variants: list[str]
    horizon_pre: int
    horizon_post: int
    post_window_s: float
    interpolation: str = "hermite"  # how the samples were resampled / are re-timed
    source: str | None = None  # the file it was loaded from (None: built in memory)

    @property
    def horizon(self) -> int:
        return self.horizon_pre + self.horizon_post

    def __len__(self) -> int:
        return int(self.xi.shape[0])

    @property
    def grid(self) -> DatasetParams:
        """Grid and interpolation of the stored trajectories (for :func:`time_grid`,
        :func:`resample` and :func:`retime`)."""
        return grid_params(
            self.horizon_pre, self.horizon_post, self.post_window_s, self.interpolation
        )

    def q_qd(self) -> tuple[np.ndarray, np.ndarray]:
        return unpack(self.xi, self.horizon)

    def content_hash(self) -> str:
        h = hashlib.sha256()
        for a in (self.xi, self.cond, self.t_c, self.variant_id, self.mass_kg, self.seed):
            h.update(np.ascontiguousarray(a).tobytes())
        return h.hexdigest()[:16]


def build(
    episodes: pd.DataFrame,
    trajs: list[dict],
    cfg: DatasetParams,
    variants: list[str],
    keep: np.ndarray | None = None,
) -> Dataset:
    """Resample the episodes to keep: ``keep`` (bool per row), default the successes.

    The dataset filter (:func:`kinocatch.manifold.impact_filter.impact_filter`) gives
    ``keep``; a row kept must be a success.
    """
    if len(episodes) != len(trajs):
        raise ValueError(f"{len(episodes)} episode rows but {len(trajs)} trajectories")
    success = episodes["success"].to_numpy(dtype=bool)
    keep = success if keep is None else np.asarray(keep, dtype=bool)
    if keep.shape != success.shape:
        raise ValueError(f"keep must have one flag per episode ({success.size}), got {keep.shape}")
    if (keep & ~success).any():
        raise ValueError("keep selects episodes that are not successes")
    xi, cond, tc, vid, mass, seeds = [], [], [], [], [], []
    for k, ((_, row), tr) in enumerate(zip(episodes.iterrows(), trajs, strict=True)):
        if not keep[k]:
            continue
        t_c = float(row["first_contact_time_s"])
        if "t_phys" in tr:  # physics time of first contact -> the control clock of tr["t"]
            t_c = float(np.interp(t_c, tr["t_phys"], tr["t"]))
        q_h, qd_h = resample(tr["t"], tr["q"], tr["qd"], t_c, cfg)
        xi.append(pack(q_h, qd_h))
        cond.append([row[f"x0_{i}"] for i in range(6)])
        tc.append(t_c)
        vid.append(variants.index(row["variant"]))
        mass.append(row["mass_kg"])
        seeds.append(row["seed"])
    d = 2 * N_JOINTS * (cfg.horizon_pre + cfg.horizon_post)
    return Dataset(
        xi=np.asarray(xi, dtype=np.float32).reshape(-1, d),
        cond=np.asarray(cond, dtype=np.float64).reshape(-1, 6),
        t_c=np.asarray(tc, dtype=np.float64),
        variant_id=np.asarray(vid, dtype=np.int64),
        mass_kg=np.asarray(mass, dtype=np.float64),
        seed=np.asarray(seeds, dtype=np.int64),
        variants=list(variants),
        horizon_pre=cfg.horizon_pre,
        horizon_post=cfg.horizon_post,
        post_window_s=cfg.post_window_s,
        interpolation=cfg.interpolation,
    )


def save(ds: Dataset, path: str | Path) -> Path:
    """Write ``ds`` as a compressed npz, atomically (temp file + rename)."""
    path = Path(path)
    with atomic_file(path) as tmp:
        _savez(tmp, ds)
    return path


def _savez(tmp: Path, ds: Dataset) -> None:
    np.savez_compressed(
        tmp,
        version=DATASET_VERSION,
        xi=ds.xi,
        cond=ds.cond,
        t_c=ds.t_c,
        variant_id=ds.variant_id,
        mass_kg=ds.mass_kg,
        seed=ds.seed,
        variants=np.asarray(ds.variants),
        horizon=np.asarray([ds.horizon_pre, ds.horizon_post]),
        post_window_s=ds.post_window_s,
        interpolation=ds.interpolation,
    )


def validate(ds: Dataset, q_range: np.ndarray | None = None, qd_limit: float | None = None):
    """Check shapes, finiteness and (optionally) joint limits; raise ``ValueError`` naming what."""
    n, d = ds.xi.shape
    if d != 14 * ds.horizon:
        raise ValueError(f"dataset: xi has {d} columns, expected 14*H = {14 * ds.horizon}")
    for name in ("cond", "t_c", "variant_id", "mass_kg", "seed"):
        a = getattr(ds, name)
        if a.shape[0] != n:
            raise ValueError(f"dataset: '{name}' has {a.shape[0]} rows, xi has {n}")
    if ds.cond.shape[1:] != (6,):
        raise ValueError(f"dataset: 'cond' must be (N, 6), got {ds.cond.shape}")
    for name in ("xi", "cond", "t_c", "mass_kg"):
        if not np.all(np.isfinite(getattr(ds, name))):
            raise ValueError(f"dataset: '{name}' contains NaN or inf")
    if n and (ds.variant_id.min() < 0 or ds.variant_id.max() >= len(ds.variants)):
        raise ValueError("dataset: 'variant_id' out of range of 'variants'")
    if n and np.any(ds.t_c <= 0):
        raise ValueError("dataset: non-positive interception time t_c")
    q, qd = ds.q_qd()
    if q_range is not None and n:
        tol = 0.02
        if np.any(q < q_range[:, 0] - tol) or np.any(q > q_range[:, 1] + tol):
            raise ValueError("dataset: joint positions outside the joint range")
    if qd_limit is not None and n and np.abs(qd).max() > qd_limit:
        raise ValueError(
            f"dataset: joint speed {np.abs(qd).max():.2f} rad/s above the limit {qd_limit}"
        )


def load(path: str | Path) -> Dataset:
    """Load and validate a dataset file; a missing, truncated or invalid file raises clearly."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"dataset {path} not found; run the build_dataset stage")
    try:
        with np.load(path, allow_pickle=False) as z:
            if int(z["version"]) != DATASET_VERSION:
                raise ValueError(f"dataset version {int(z['version'])} != {DATASET_VERSION}")
            hp, hq = (int(v) for v in z["horizon"])
            ds = Dataset(
                xi=z["xi"],
                cond=z["cond"],
                t_c=z["t_c"],
                variant_id=z["variant_id"],
                mass_kg=z["mass_kg"],
                seed=z["seed"],
                variants=[str(v) for v in z["variants"]],
                horizon_pre=hp,
                horizon_post=hq,
                post_window_s=float(z["post_window_s"]),
                interpolation=str(z["interpolation"]) if "interpolation" in z else "hermite",
                source=str(path.resolve()),
            )
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as err:
        raise ValueError(f"cannot read dataset {path}: {err}") from err
    validate(ds)
    return ds


_FILTER_ROWS = (
    ("rel_contact_speed_m_s", "relative contact speed (m/s), median [10 %, 90 %]"),
    ("incoming_speed_m_s", "incoming speed (m/s), median [10 %, 90 %]"),
    ("rel_contact_ratio", "relative / incoming speed, median [10 %, 90 %]"),
    ("peak_contact_force_n", "peak contact force (N), median [10 %, 90 %]"),
)


def quantiles(x) -> list[float] | None:
    """[10 %, 50 %, 90 %] quantiles of the finite values of ``x`` (None if there are none)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return None
    return [float(v) for v in np.quantile(x, [0.1, 0.5, 0.9])]


def _q(v: list[float] | None) -> str:
    return "-" if v is None else f"{v[1]:.2f} [{v[0]:.2f}, {v[2]:.2f}]"


def _removed_text(metrics: dict) -> str:
    r = metrics.get("removed_by_criterion", {})
    return ", ".join(f"{k}: {v}" for k, v in r.items()) or "none"


def dataset_card(ds: Dataset, metrics: dict, per_variant: pd.DataFrame) -> str:
    """Markdown dataset card (counts, raw success, horizon, coverage, t_c), from the metrics."""
    lines = [
        "# Dataset card: successful catching trajectories",
        "",
        "Generated by the `build_dataset` stage (`notebooks/02_build_dataset.ipynb`); do not edit.",
        "",
        f"- profile: `{metrics['profile']}`; content hash `{metrics['content_hash']}`",
        f"- rollouts of the trained policy: {metrics['n_rollouts']} seeded throws, all variants, "
        "randomization on",
        f"- raw policy success rate (strict): {metrics['policy_success_rate']:.1%}",
        f"- successful episodes: {metrics['n_success']}; removed by the impact-aware filter: "
        f"{metrics['n_removed_by_filter']} ({_removed_text(metrics)}); kept trajectories: "
        f"{metrics['n_trajectories']}",
        f"- horizon H = {ds.horizon} ({ds.horizon_pre} samples over [0, t_c], {ds.horizon_post} "
        f"over (t_c, t_c + {ds.post_window_s} s]); xi = [q_1..q_H, qdot_1..qdot_H], D = "
        f"{ds.xi.shape[1]}",
        "- condition: initial object state x_o0 = [p, v] (robot base frame, m and m/s)",
        f"- re-timing round trip onto the 50 Hz grid: max |q| error "
        f"{metrics['retime_max_err_rad']} rad",
        "",
        "## Per variant",
        "",
        "| variant | rollouts | policy success | kept | peak force (N, mean) |",
        "|---|---|---|---|---|",
    ]
    for v, r in per_variant.iterrows():
        lines.append(
            f"| {v} | {int(r['n'])} | {r['success_rate']:.1%} | {int(r['kept'])} | "
            f"{r['peak_contact_force_n']:.1f} |"
        )
    lines += ["", "## Impact-aware filter (successful episodes)", ""]
    lines += ["| | before the filter | after the filter |", "|---|---|---|"]
    for key, label in _FILTER_ROWS:
        b, a = metrics["filter_before"].get(key), metrics["filter_after"].get(key)
        lines.append(f"| {label} | {_q(b)} | {_q(a)} |")
    bins = metrics.get("kept_by_launch_vz")
    if bins:
        head = "Where the kept trajectories come from (launch v_z, quartiles of the successes):"
        lines += ["", head, ""]
        lines += ["| launch v_z (m/s) | successes | kept | kept share |", "|---|---|---|---|"]
        for b in bins:
            share = b["n_kept"] / b["n_success"] if b["n_success"] else float("nan")
            span = f"{b['lo']:.2f} - {b['hi']:.2f}"
            lines.append(f"| {span} | {b['n_success']} | {b['n_kept']} | {share:.0%} |")
    lines += ["", "![filter](../figures/dataset_filter.png)"]
    lines += ["", "## Condition space coverage (kept trajectories)", ""]
    if len(ds):
        lines += ["| | min | mean | max |", "|---|---|---|---|"]
        for i, name in enumerate(["p_x", "p_y", "p_z", "v_x", "v_y", "v_z"]):
            c = ds.cond[:, i]
            lines.append(f"| {name} | {c.min():.3f} | {c.mean():.3f} | {c.max():.3f} |")
        lines.append(f"| t_c (s) | {ds.t_c.min():.3f} | {ds.t_c.mean():.3f} | {ds.t_c.max():.3f} |")
    lines += ["", "![coverage](../figures/dataset_coverage.png)", ""]
    return "\n".join(lines)


class CommandRecorder:
    """Wraps an evaluation method and records the arm's commanded reference per control step.

    The stored trajectories are the joint targets ``q_target`` and velocity references
    ``qd_ref`` the env's limiter produced (velocity <= the joint velocity limit, acceleration <=
    the acceleration limit by construction): the reference a controller tracks to reproduce the
    catch, not the measured joint motion, which overshoots the velocity limit by 5-10 % under
    the servos and is jolted at impact.  ``trajs[k]`` holds ``t`` (control clock), ``t_phys``
    (physics time), ``q``, ``qd`` of episode k.
    """

    def __init__(self, method):
        self.method = method
        self.name = getattr(method, "name", type(method).__name__)
        self.trajs: list[dict] = []
        inner = getattr(method, "recipe", None)
        self.recipe = None if inner is None else Recipe(_recorder, (inner,))
        self.log_attrs = ("trajs", *(f"method.{a}" for a in getattr(method, "log_attrs", ())))

    def make_env(self, params, randomize: bool = True, render_mode: str | None = None):
        return self.method.make_env(params, randomize=randomize, render_mode=render_mode)

    def _add(self, base) -> None:
        tr = self.trajs[-1]
        tr["t"].append(base.command_time)
        tr["t_phys"].append(base.data.time)
        tr["q"].append(base.q_target.copy())
        tr["qd"].append(base.qd_ref.copy())

    def reset(self, env, obs, info) -> None:
        self.method.reset(env, obs, info)
        self.trajs.append({"t": [], "t_phys": [], "q": [], "qd": []})
        self._add(env.unwrapped)

    def step(self, env, obs):
        out = self.method.step(env, obs)
        self._add(env.unwrapped)
        return out

    def arrays(self) -> list[dict]:
        return [{k: np.asarray(v) for k, v in tr.items()} for tr in self.trajs]


def _recorder(inner: Recipe) -> CommandRecorder:
    """A :class:`CommandRecorder` around a rebuilt method (its recipe on a worker)."""
    return CommandRecorder(inner.build())
