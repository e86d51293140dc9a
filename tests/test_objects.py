import mujoco
import numpy as np
import pytest

from kinocatch.world.assets import SceneIndex, build_model
from kinocatch.world.objects import get_variant, sample_mass


def test_ten_variants_with_paper_sizes(variants):
    assert len(variants) == 10
    v = variants["box_larger"]
    assert v.mj_size == pytest.approx((0.015625,) * 3)
    assert variants["sphere_smaller"].mj_size == pytest.approx((0.0243,))
    assert variants["ellipsoid_larger"].mj_size == pytest.approx((0.0375, 0.025, 0.03125))
    assert variants["cylinder_smaller"].mj_size == pytest.approx((0.018, 0.01125))
    assert variants["capsule_larger"].mj_size == pytest.approx((0.025, 0.0125))


def test_compiled_object_geometry_and_mass(params, variants):
    for v in variants.values():
        m = build_model(params, v)
        ix = SceneIndex(m)
        n = len(v.mj_size)
        np.testing.assert_allclose(m.geom_size[ix.object_geom][:n], v.mj_size)
        assert m.geom_type[ix.object_geom] == getattr(
            mujoco.mjtGeom, f"mjGEOM_{v.geom_type.upper()}"
        )
        assert m.body_mass[ix.object_body] == pytest.approx(0.05)
        # inertia from the geometry: positive and consistent with a solid of this size
        inertia = m.body_inertia[ix.object_body]
        assert np.all(inertia > 0) and np.all(inertia < 0.05 * v.bounding_radius**2)


def test_mass_range(params):
    rng = np.random.default_rng(0)
    masses = np.array([sample_mass(rng, params.objects) for _ in range(2000)])
    assert masses.min() >= 0.045 and masses.max() <= 0.055
    assert masses.min() < 0.0455 and masses.max() > 0.0545


def test_unknown_variant(variants):
    with pytest.raises(KeyError, match="unknown object variant 'teapot'"):
        get_variant(variants, "teapot")
