"""The ten thrown-object variants: five primitive shapes at two scales."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kinocatch.params import ObjectParams

#: MuJoCo geom type name for each shape type
MJ_GEOM = {
    "box": "box",
    "sphere": "sphere",
    "ellipsoid": "ellipsoid",
    "cylinder": "cylinder",
    "capsule": "capsule",
}


@dataclass(frozen=True)
class ObjectVariant:
    """One object variant.

    Attributes:
        name: ``"<shape>_<scale>"``, e.g. ``"sphere_larger"``.
        shape: shape key of ``params.objects.shapes``.
        geom_type: MuJoCo geom type.
        scale_name: key of ``params.objects.scales``.
        scale: size multiplier.
        mj_size: MuJoCo ``size`` attribute in metres (half-sizes / radius, half-height).
        dims_mm: the paper's table dimensions after scaling (edge, r, semi-axes or r and h).
        rgba: display color (by scale, like the paper's figure).
    """

    name: str
    shape: str
    geom_type: str
    scale_name: str
    scale: float
    mj_size: tuple[float, ...]
    dims_mm: tuple[float, ...]
    rgba: tuple[float, float, float, float]

    @property
    def bounding_radius(self) -> float:
        """Radius of a sphere centered on the object that contains it (m)."""
        s = self.mj_size
        if self.geom_type == "box":
            return float(np.sqrt(3) * s[0])
        if self.geom_type == "sphere":
            return float(s[0])
        if self.geom_type == "ellipsoid":
            return float(max(s))
        if self.geom_type == "cylinder":
            return float(np.hypot(s[0], s[1]))
        return float(s[0] + s[1])  # capsule


def _mj_size(shape_type: str, dims_m: list[float]) -> tuple[float, ...]:
    if shape_type == "box":  # edge length -> half-size, cube
        h = dims_m[0] / 2
        return (h, h, h)
    if shape_type == "sphere":
        return (dims_m[0],)
    if shape_type == "ellipsoid":
        return tuple(dims_m)
    # cylinder and capsule: (r, h) -> (r, h/2)
    return (dims_m[0], dims_m[1] / 2)


def make_variants(cfg: ObjectParams) -> dict[str, ObjectVariant]:
    """Build every (shape, scale) variant from the params table, ordered by scale then shape."""
    out: dict[str, ObjectVariant] = {}
    for scale_name, scale in cfg.scales.items():
        for shape, sp in cfg.shapes.items():
            dims_mm = tuple(float(x) * scale for x in sp.size_mm)
            dims_m = [x / 1000.0 for x in dims_mm]
            name = f"{shape}_{scale_name}"
            out[name] = ObjectVariant(
                name=name,
                shape=shape,
                geom_type=MJ_GEOM[sp.type],
                scale_name=scale_name,
                scale=float(scale),
                mj_size=_mj_size(sp.type, dims_m),
                dims_mm=dims_mm,
                rgba=tuple(cfg.colors[scale_name]),
            )
    return out


def get_variant(variants: dict[str, ObjectVariant], name: str) -> ObjectVariant:
    """Look a variant up by name, with an error that lists the valid names."""
    try:
        return variants[name]
    except KeyError:
        raise KeyError(f"unknown object variant '{name}'; valid: {sorted(variants)}") from None


def sample_mass(rng: np.random.Generator, cfg: ObjectParams) -> float:
    """Object mass, uniform in ``mass_range_kg``."""
    lo, hi = cfg.mass_range_kg
    return float(rng.uniform(lo, hi))
