"""Filtering and reconstruction from simulated range scans of a block."""
import numpy as np
import pytest

from physcan.facility.instruments.range_scanner import acquire_range_scans
from physcan.plan.range_scans import plan_range_scans
from physcan.facility.objects.block import make_block
from physcan.geometry.filter import filter_scan, merge_filtered
from physcan.geometry.measure import surface_distance
from physcan.geometry.reconstruct import reconstruct_surface
from physcan.geometry.simplify import is_closed_manifold

NOISE = 0.0025
RMS_TOL = 0.5 * NOISE       # many overlapping samples average the noise down
HAUSDORFF_TOL = 4 * NOISE
PROJECTION_GAIN = 1.7       # median distance to the box, raw / projected (measured 2.05)


@pytest.fixture(scope="module")
def block_scans():
    obj = make_block(size=(0.08, 0.06, 0.05), divisions=(2, 2, 2))
    plan = plan_range_scans(n_turntable=6, elevations_deg=(25.0, 60.0), fit_radius_m=0.06,
                            target_m=(0, 0, 0.025), noise_m=NOISE, width=160, height=120)
    scans, _ = acquire_range_scans(obj, plan, seed=5)
    return obj, scans


def test_filter_removes_support_and_outliers(block_scans):
    obj, scans = block_scans
    pts = merge_filtered([filter_scan(s, view=i) for i, s in enumerate(scans)])
    p = pts.points
    inside = (np.abs(p[:, 0]) < 0.04 + 0.01) & (np.abs(p[:, 1]) < 0.03 + 0.01) & (p[:, 2] < 0.06)
    assert inside.mean() > 0.999          # support disc and stray points gone
    assert np.all(p[:, 2] > -3 * NOISE)   # no support sample survives (noise aside)
    # remaining samples lie near the true box (outliers gone): distance to the box surface
    q = np.abs(p - [0, 0, 0.025]) - [0.04, 0.03, 0.025]
    d = np.where(np.all(q < 0, axis=1), -q.max(axis=1), np.linalg.norm(np.maximum(q, 0), axis=1))
    assert np.percentile(np.abs(d), 99.9) < 5 * NOISE


def test_projection_onto_the_fitted_plane_reduces_the_noise(block_scans):
    obj, scans = block_scans

    def median_to_box(project):
        p = np.concatenate([filter_scan(s, view=i, project=project).points for i, s in enumerate(scans)])
        q = np.abs(p - [0, 0, 0.025]) - [0.04, 0.03, 0.025]
        d = np.where(np.all(q < 0, axis=1), -q.max(axis=1), np.linalg.norm(np.maximum(q, 0), axis=1))
        return float(np.median(np.abs(d)))
    assert median_to_box(True) < median_to_box(False) / PROJECTION_GAIN


def test_reconstruction_is_watertight_and_close(block_scans):
    obj, scans = block_scans
    v, f = reconstruct_surface(scans)
    assert is_closed_manifold(v, f)
    assert v[:, 2].min() >= -1e-9
    d = surface_distance(v, f, obj.surface_vertices, obj.surface_faces, samples=5000)
    assert d["rms_m"] < RMS_TOL
    assert d["hausdorff_m"] < HAUSDORFF_TOL


def test_no_scans_is_rejected():
    with pytest.raises(ValueError, match="empty"):
        reconstruct_surface([])


def test_snap_offsets_follow_agreeing_samples_only():
    from physcan.geometry.reconstruct import snap_offsets
    g = np.stack(np.meshgrid(np.linspace(-0.01, 0.01, 21), np.linspace(-0.01, 0.01, 21)), -1).reshape(-1, 2)
    pts = np.column_stack([g, np.full(len(g), 0.002)])
    up = np.tile([0.0, 0.0, 1.0], (len(g), 1))
    q = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, -0.01]])
    qn = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]])
    t = snap_offsets(q, qn, pts, up, near_m=0.004)
    # 2 mm up; a wall's far side (opposite normals) is ignored; nothing within reach: 0
    assert t == pytest.approx([0.002, 0.0, 0.0], abs=1e-9)


def test_reclosing_moves_a_carved_surface_onto_the_samples():
    # a cube carved 2 mm short of its measured top: re-closed with the samples, the top
    # goes back to them; without, it stays where carving left it
    import trimesh

    from physcan.geometry.reconstruct import _reclose
    side, short = 0.04, 0.002
    box = trimesh.creation.box(extents=(side, side, side - short))
    box.apply_translation((0, 0, (side - short) / 2))
    g = np.stack(np.meshgrid(np.linspace(-0.015, 0.015, 61), np.linspace(-0.015, 0.015, 61)), -1).reshape(-1, 2)
    top = np.column_stack([g, np.full(len(g), side)])
    up = np.tile([0.0, 0.0, 1.0], (len(g), 1))

    def top_height(**kw):
        v, f = _reclose(np.asarray(box.vertices), np.asarray(box.faces), 7, 8.0, 40_000, **kw)
        c = (np.abs(v[:, 0]) < 0.008) & (np.abs(v[:, 1]) < 0.008) & (v[:, 2] > side / 2)
        return float(np.median(v[c, 2]))
    assert top_height() == pytest.approx(side - short, abs=3e-4)
    assert top_height(points=top, normals=up, near_m=0.004) == pytest.approx(side, abs=3e-4)
