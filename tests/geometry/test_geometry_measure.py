import numpy as np
import pytest
import trimesh

from physcan.geometry.measure import surface_distance

SAMPLES = 3000


def test_zero_to_itself(icosphere):
    v, f = icosphere
    d = surface_distance(v, f, v, f, samples=SAMPLES)
    assert d["hausdorff_m"] < 1e-12


def test_concentric_spheres_offset():
    s = trimesh.creation.icosphere(4)
    d = surface_distance(1.1 * s.vertices, s.faces, s.vertices, s.faces, samples=SAMPLES)
    # faceting of a level-4 icosphere moves points at most ~1.3e-3 inward
    assert abs(d["mean_m"] - 0.1) < 2e-3 and abs(d["rms_m"] - 0.1) < 2e-3
    assert d["mean_m"] <= d["rms_m"] <= d["hausdorff_m"]


def test_symmetric_and_seeded(icosphere, bumpy):
    a = surface_distance(*icosphere, *bumpy, samples=SAMPLES, seed=3)
    b = surface_distance(*icosphere, *bumpy, samples=SAMPLES, seed=3)
    assert a == b
    c = surface_distance(*bumpy, *icosphere, samples=SAMPLES, seed=3)
    assert np.isclose(a["rms_m"], c["rms_m"], rtol=0.1)


def test_rejects_bad_input(icosphere):
    v, f = icosphere
    with pytest.raises(ValueError, match="samples"):
        surface_distance(v, f, v, f, samples=0)
    with pytest.raises(ValueError, match="ref_v, ref_f"):
        surface_distance(v, f, v, f[:0])
