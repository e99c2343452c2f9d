"""Reconstruction of a hollow object: whatever carving does, the result stays a genus-0
manifold on the support, and the support plane is measured, not assumed. (That carving
opens a cavity is checked on a cube in test_geometry_carve.py and on the pot by
benchmarks/geometry, too slow for a unit test.)"""
from types import SimpleNamespace

import numpy as np
import pytest
import trimesh
from scipy.interpolate import CubicSpline

from physcan.facility.instruments.range_scanner import acquire_range_scans
from physcan.plan.range_scans import plan_range_scans
from physcan.facility.objects.revolve import revolve_profile
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.simplify import is_closed_manifold

NOISE = 0.0025
PLANE_TILT_TOL_DEG, PLANE_OFFSET_TOL_M = 0.1, 3e-4


def _bottle(spacing=0.003):
    """A 7.75 cm bottle: belly 7 cm across, neck 3.6 cm, 5 mm wall, 6 mm floor."""
    cs = CubicSpline([0.0, 0.02, 0.045, 0.06, 0.075], [0.03, 0.035, 0.032, 0.018, 0.02])
    z = np.linspace(0, 0.075, 40)
    zi = z[::-1][:-1]
    prof = np.vstack([[[0, 0], [0.015, 0]], np.column_stack([cs(z), z]), [[cs(0.075) - 0.0025, 0.0775]],
                      np.column_stack([cs(zi) - 0.005, np.maximum(zi, 0.006)])[:-1], [[0.012, 0.006], [0, 0.006]]])
    return revolve_profile(prof[:, 0], prof[:, 1], spacing)


@pytest.fixture(scope="module")
def bottle_scans():
    v, f = _bottle()
    obj = SimpleNamespace(surface_vertices=v, surface_faces=f)
    plan = plan_range_scans(seed=1, n_turntable=6, elevations_deg=(20.0, 50.0, 70.0), fit_radius_m=0.06,
                            target_m=(0, 0, 0.04), noise_m=NOISE, width=160, height=120)
    scans, _ = acquire_range_scans(obj, plan, seed=1)
    return (v, f), scans


def test_a_barely_seen_cavity_still_gives_a_genus_zero_manifold(bottle_scans):
    # through a 3.6 cm neck few rays enter: the carved free space is a few thin blobs
    # that drill handles, and reconstruct_surface must then carve less, or not at all
    (tv, tf), scans = bottle_scans
    tm = {}
    v, f = reconstruct_surface(scans, timings=tm)
    m = trimesh.Trimesh(v, f, process=False)
    assert is_closed_manifold(v, f) and m.euler_number == 2
    assert v[:, 2].min() > -PLANE_OFFSET_TOL_M
    assert m.volume > 0.9 * trimesh.Trimesh(tv, tf, process=False).volume  # nothing of the walls lost


def test_support_plane_is_measured(bottle_scans):
    _, scans = bottle_scans
    tm = {}
    v, _ = reconstruct_surface(scans, carve=False, timings=tm)
    sp = tm["support_plane"]
    assert sp["measured"] and sp["tilt_deg"] < PLANE_TILT_TOL_DEG and abs(sp["offset_m"]) < PLANE_OFFSET_TOL_M
    assert v[:, 2].min() == pytest.approx(0.0, abs=PLANE_OFFSET_TOL_M)
