"""Atomic artifact writes: write to a temporary file beside the target, then rename."""

from __future__ import annotations

import json
import os
import tempfile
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
    path = Path(path)
    tmp = _tmp_path(path)
    try:
        tmp.write_text(json.dumps(_jsonable(obj), indent=2, sort_keys=True) + "\n")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def save_figure(fig, path_stem: str | Path, dpi: int = 150) -> list[Path]:
    """Save a matplotlib figure as PNG and PDF (atomically); returns the two paths."""
    stem = Path(path_stem)
    out = []
    for ext in (".png", ".pdf"):
        path = stem.with_suffix(ext)
        tmp = _tmp_path(path)
        try:
            fig.savefig(tmp, dpi=dpi, bbox_inches="tight", format=ext[1:])
            os.replace(tmp, path)
        finally:
            tmp.unlink(missing_ok=True)
        out.append(path)
    return out


def write_image(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB array as an image file atomically."""
    import imageio.v3 as iio

    path = Path(path)
    tmp = _tmp_path(path)
    try:
        iio.imwrite(tmp, image, extension=path.suffix)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_csv(path: str | Path, df) -> Path:
    """Write a DataFrame as CSV (no index) atomically."""
    path = Path(path)
    tmp = _tmp_path(path)
    try:
        df.to_csv(tmp, index=False)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text(path: str | Path, text: str) -> Path:
    """Write a text file atomically."""
    path = Path(path)
    tmp = _tmp_path(path)
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


VIDEO_SUFFIXES = (".gif", ".mp4")


def write_video(path, frames: list[np.ndarray], fps: int = 25) -> Path:
    """Write frames as .gif or .mp4 (imageio) atomically."""
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix not in VIDEO_SUFFIXES:
        raise ValueError(f"video must be .gif or .mp4, got {path.suffix!r}")
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        if path.suffix == ".gif":
            iio.imwrite(tmp, np.stack(frames), extension=".gif", duration=1000 / fps, loop=0)
        else:
            iio.imwrite(tmp, np.stack(frames), extension=".mp4", fps=fps)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path
