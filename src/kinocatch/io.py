"""Atomic artifact writes: write to a temporary file (or folder) beside the target, then rename.

Every writer of an artifact goes through :func:`atomic_file` or :func:`atomic_dir`: the target
is either the old one or the whole new one, never half written, and a new file gets an ordinary
mode (the umask's), not ``mkstemp``'s 0600.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np


def file_mode() -> int:
    """The mode a new file gets from ``open()``: 0o666 less the process's umask (0o644 at the
    usual umask 022)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def _tmp_path(path: Path) -> Path:
    """A fresh temporary file beside ``path``, with an ordinary file's mode (``mkstemp``
    creates it 0600, which the rename would carry over to the artifact)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
    os.fchmod(fd, file_mode())
    os.close(fd)
    return Path(tmp)


@contextlib.contextmanager
def atomic_file(path: str | Path) -> Iterator[Path]:
    """``with atomic_file(p) as tmp:`` write ``tmp`` (same suffix as ``p``); on success it
    replaces ``p``, on an error ``p`` is left as it was and ``tmp`` removed."""
    path = Path(path)
    tmp = _tmp_path(path)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


@contextlib.contextmanager
def atomic_dir(path: str | Path) -> Iterator[Path]:
    """``with atomic_dir(d) as tmp:`` fill the fresh folder ``tmp``; on success it replaces
    ``d`` whole, on an error ``d`` is left as it was and ``tmp`` removed."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        yield tmp
        if path.exists():
            shutil.rmtree(path)
        os.replace(tmp, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def put_back(target: str | Path, kept: Path | bytes | None) -> None:
    """Make ``target`` what was kept, atomically: a kept file or folder is copied into place,
    kept bytes are written, ``None`` (nothing was there) removes ``target``.  The one way
    anything is restored: a stage's outputs after a failure, a rejected ``params.yaml``."""
    target = Path(target)
    if kept is None:
        if target.is_dir() and not target.is_symlink():
            shutil.rmtree(target)
        else:
            target.unlink(missing_ok=True)
    elif isinstance(kept, bytes):
        with atomic_file(target) as tmp:
            tmp.write_bytes(kept)
    elif Path(kept).is_dir():
        if target.exists() and not target.is_dir():
            target.unlink()
        with atomic_dir(target) as tmp:
            shutil.copytree(kept, tmp, symlinks=True, dirs_exist_ok=True)
    else:
        if target.is_dir() and not target.is_symlink():
            shutil.rmtree(target)
        with atomic_file(target) as tmp:
            shutil.copy2(kept, tmp)


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x


def write_json(path: str | Path, obj: Any) -> Path:
    """Write ``obj`` as JSON (numpy scalars/arrays converted, NaN -> null) atomically."""
    with atomic_file(path) as tmp:
        tmp.write_text(json.dumps(_jsonable(obj), indent=2, sort_keys=True) + "\n")
    return Path(path)


def save_figure(fig, path_stem: str | Path, dpi: int = 150) -> list[Path]:
    """Save a matplotlib figure as PNG and PDF (atomically); returns the two paths."""
    stem = Path(path_stem)
    out = []
    for ext in (".png", ".pdf"):
        path = stem.with_suffix(ext)
        with atomic_file(path) as tmp:
            fig.savefig(tmp, dpi=dpi, bbox_inches="tight", format=ext[1:])
        out.append(path)
    return out


def write_csv(path: str | Path, df) -> Path:
    """Write a DataFrame as CSV (no index) atomically."""
    with atomic_file(path) as tmp:
        df.to_csv(tmp, index=False)
    return Path(path)


def write_text(path: str | Path, text: str) -> Path:
    """Write a text file atomically."""
    with atomic_file(path) as tmp:
        tmp.write_text(text)
    return Path(path)


VIDEO_SUFFIXES = (".gif", ".mp4")


def write_video(path, frames: list[np.ndarray], fps: int = 25) -> Path:
    """Write frames as .gif or .mp4 (imageio) atomically."""
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix not in VIDEO_SUFFIXES:
        raise ValueError(f"video must be .gif or .mp4, got {path.suffix!r}")
    with atomic_file(path) as tmp:
        if path.suffix == ".gif":
            iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=1000 / fps, loop=0)
        else:
            iio.imwrite(tmp, np.stack(frames), extension=".mp4", fps=fps)
    return path
