import dataclasses

import numpy as np
import pytest

from deformation_helpers import TOL, column_errors, make_bundle
from physcan.bundle.records import DeformationRecords
from physcan.deformation.fit import fit_deformation


def test_fit_round_trip_measured_columns(fitted, truth):
    assert np.array_equal(fitted.free_ids, truth.free_ids)
    cols = np.flatnonzero(fitted.measured == 2)
    assert len(cols) == np.sum(truth.free_ids < 54)            # every free level-0 vertex probed
    ce, se = column_errors(fitted, truth, cols)
    assert np.median(ce) < TOL["measured_column"]
    assert np.median(se) < TOL["measured_self"]
    assert np.all(np.isfinite(fitted.U)) and fitted.U.dtype == np.float32


def test_fit_infers_every_odd_column(fitted, truth):
    assert np.all(fitted.measured[fitted.free_ids >= 54] == 1)
    ce, se = column_errors(fitted, truth, np.flatnonzero(fitted.measured == 1))
    assert np.median(ce) < 0.3 and np.median(se) < 0.3


def test_estimated_self_blocks_are_symmetric_positive_definite(fitted):
    U = fitted.U.astype(np.float64)
    for i in np.flatnonzero(fitted.measured == 2):
        b = U[3 * i:3 * i + 3, 3 * i:3 * i + 3]
        assert np.linalg.norm(b - b.T) < 0.2 * np.linalg.norm(b)
        assert np.linalg.eigvalsh(0.5 * (b + b.T)).min() > 0


def test_symmetrize_enforces_reciprocity(scan, mesh):
    g = fit_deformation(scan[3], mesh, symmetrize=True)
    AU = np.repeat(g.vertex_areas.astype(np.float64), 3)[:, None] * g.U
    assert np.abs(AU - AU.T).max() < 1e-6 * np.abs(AU).max()
    assert g.diagnostics["asymmetry"] > 0                      # reported before symmetrising


def test_fixed_vertices_are_not_in_the_model(fitted, scan):
    assert set(fitted.fixed_ids.tolist()) == set(scan[1].fixed_vertices.tolist())
    assert not set(fitted.fixed_ids.tolist()) & set(fitted.free_ids.tolist())


def test_fit_rejects_probe_at_fixed_vertex(scan, mesh):
    plan, rec, ins, _ = scan
    bad = dataclasses.replace(rec.probes[0], vertex=int(rec.fixed_vertices[0]))
    b = make_bundle(plan, DeformationRecords(rec.level, rec.probe_level, rec.fixed_vertices,
                                             (bad,) + rec.probes[1:]), ins)
    with pytest.raises(ValueError, match="fixed"):
        fit_deformation(b, mesh)


def test_fit_rejects_nan_force(scan, mesh):
    plan, rec, ins, _ = scan
    raw = rec.probes[3].force_raw.copy()
    raw[10, 1] = np.nan
    bad = dataclasses.replace(rec.probes[3], force_raw=raw)
    b = make_bundle(plan, DeformationRecords(rec.level, rec.probe_level, rec.fixed_vertices,
                                             rec.probes[:3] + (bad,) + rec.probes[4:]), ins)
    with pytest.raises(ValueError, match="NaN"):
        fit_deformation(b, mesh)


def test_fit_reports_rank_deficient_block_for_coplanar_directions(scan, mesh):
    plan, rec, ins, _ = scan
    j = rec.probes[0].vertex
    # make every force of vertex j lie in one plane: the tangential plane's normal component 0
    probes = []
    for p in rec.probes:
        if p.vertex == j:
            raw = p.force_raw.copy()
            g, bias = np.array(ins["force_sensor"]["gain"]), np.array(ins["force_sensor"]["bias"])
            raw[:, 2] = bias[2]                                  # Fz = 0 for every probe of j
            p = dataclasses.replace(p, force_raw=raw)
        probes.append(p)
    b = make_bundle(plan, DeformationRecords(rec.level, rec.probe_level, rec.fixed_vertices,
                                             tuple(probes)), ins)
    g = fit_deformation(b, mesh)
    assert any(d["vertex"] == j and d["rank"] < 3 for d in g.diagnostics["rank_deficient"])


def test_fit_without_deformation_records_raises(scan, mesh):
    b = dataclasses.replace(scan[3], deformation=None)
    with pytest.raises(ValueError, match="deformation"):
        fit_deformation(b, mesh)


def test_reciprocity_fill_recovers_hidden_blocks_exactly(truth):
    from physcan.deformation.fit import fill_by_reciprocity
    U = truth.U.astype(np.float64)
    n = len(truth.free_ids)
    have = np.zeros(n, dtype=bool)
    have[:20] = True
    W = U.copy()
    W[:, np.repeat(~have, 3)] = np.nan
    W[3 * 5:3 * 5 + 3, 3 * 12:3 * 12 + 3] = np.nan        # vertex 5 hidden under the load at 12
    W[3 * 7:3 * 7 + 3, 3 * 2:3 * 2 + 3] = np.nan
    W[3 * 2:3 * 2 + 3, 3 * 7:3 * 7 + 3] = np.nan          # hidden both ways: stays for Laplace
    filled = fill_by_reciprocity(W, have, truth.vertex_areas.astype(np.float64))
    assert filled == 1
    np.testing.assert_allclose(W[15:18, 36:39], U[15:18, 36:39], rtol=1e-5)
    assert np.isnan(W[21:24, 6:9]).all()
