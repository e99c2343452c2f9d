"""Robust rubs: a region boundary or a spike inside a rub does not inflate σ or bias μ."""
import dataclasses

import numpy as np
import pytest

from ct_fixtures import GLAZED, ROUGH
from physcan.bundle.records import ContactTextureRecords, ScanBundle
from physcan.contact_texture.fit import analyze_rub, fit_contact_texture, fit_vertex
from physcan.meshops import edge_lengths, geodesic_fill
from physcan.contact_texture.segment import find_changes, spike_mask
from physcan.facility.instruments.rubber import acquire_rubs
from physcan.facility.objects.block import top_face_mesh
from physcan.plan.rubs import plan_rubs_at

SIGMA_INFLATION_MAX = 2.0    # σ of a boundary-crossing rub vs the truth of its vertex's region
MU_TOL_GLAZED = 0.005


@pytest.fixture(scope="module")
def flat(block):
    """Open top face of the block (no creases) as the registration mesh."""
    return top_face_mesh(block)


def _boundary_rubs(block, mesh, x_offset):
    """Rubs along x centred at x_offset (m) from the glazed/rough boundary x = 0, glazed side."""
    v = np.asarray(mesh.vertices, float)
    c = np.array([x_offset, 0.0, v[:, 2].max()])
    paths = np.linspace(-0.005, 0.005, 21)[:, None] * [1.0, 0, 0] + c
    vid = int(np.argmin(np.linalg.norm(v - c, axis=1)))
    plan = plan_rubs_at(mesh, [vid] * 6, seed=3)
    plan["paths"] = [paths.tolist()] * 6
    recs, inst = acquire_rubs(block, mesh, plan, seed=11)
    return recs, {"instruments": inst}, vid


def test_rub_across_a_boundary_does_not_inflate_sigma(block, flat):
    """Centre 2.5 mm on the glazed side of a μ 0.09 → 0.142 step (rough side σ 0.0148)."""
    recs, man, _ = _boundary_rubs(block, flat, -0.0025)
    est = [analyze_rub(r, man) for r in recs.rubs]
    assert all(any(c["kind"] == "mu_step" for c in e.changes) for e in est), [e.changes for e in est]
    assert all(e.s.max() < 0.0025 + 0.0051 for e in est)   # the rough side was cut off
    fit = fit_vertex(est)
    assert abs(fit.mu - GLAZED["mu"]) <= MU_TOL_GLAZED
    # the floor is sensor noise (~0.003), far below the rough side's 0.0148 that leaked in before
    assert fit.sigma < SIGMA_INFLATION_MAX * 0.003 < ROUGH["rough"][2], fit.sigma


def test_spike_in_forces_is_rejected(block, flat):
    recs, man, _ = _boundary_rubs(block, flat, -0.010)   # wholly glazed
    r = recs.rubs[0]
    clean = analyze_rub(r, man)
    raw = r.force_raw.copy()
    i = np.flatnonzero(r.stroke == 1)[len(np.flatnonzero(r.stroke == 1)) // 2]
    raw[i - 2:i + 2, 0] += 3.0      # a 3 N knock on the sensor for 4 ms
    spiky = analyze_rub(dataclasses.replace(r, force_raw=raw), man)
    assert spiky.n_rejected > clean.n_rejected
    assert abs(spiky.mu - clean.mu) < 1e-3
    assert fit_vertex([spiky]).sigma < 1.5 * fit_vertex([clean]).sigma
    model = fit_contact_texture(ScanBundle(manifest=man, geometry=None,
                                           contact_texture=ContactTextureRecords((dataclasses.replace(r, force_raw=raw),))), flat)
    assert model.diagnostics["n_rejected_samples"] >= spiky.n_rejected > 0


def test_spike_mask_flags_isolated_outliers_only():
    rng = np.random.default_rng(0)
    x = 0.01 * rng.standard_normal(200)
    x[[50, 120]] += [0.5, -11.0]
    m = spike_mask(x)
    assert m[50] and m[120] and m.sum() <= 3


def test_crease_is_found_from_force_bisectors():
    K = 80
    s = np.arange(K) * 1e-4
    n = np.where(np.arange(K)[:, None] < 40, [0, 0, 1.0], [0, np.sin(0.8), np.cos(0.8)])
    u = np.cross(n, [1.0, 0, 0])
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    mu = 0.3
    ch = find_changes(s, np.full(K, mu), n / np.linalg.norm(n, axis=1, keepdims=True))
    assert [c.kind for c in ch] == ["crease"] and ch[0].index == 40


def test_geodesic_fill_is_convex_and_exact_at_known(flat):
    L = edge_lengths(flat)
    ids = np.array([0, 5, 9])
    vals = np.array([[0.1, -0.9], [0.5, 0.9], [0.3, 0.0]])
    out = geodesic_fill(L, ids, vals)
    np.testing.assert_allclose(out[ids], vals)
    assert np.all(out >= vals.min(axis=0) - 1e-12) and np.all(out <= vals.max(axis=0) + 1e-12)
