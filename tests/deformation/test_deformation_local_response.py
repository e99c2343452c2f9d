"""Round trip on the foam pad (local response, 15 % probed, 2 of 8 probes spoiled, one
camera, flow outlier patches): fit against the FEM truth and the clean-record oracle."""
import numpy as np
import pytest

from deformation_helpers import TOL, graded_local, poke_force


@pytest.fixture(scope="module")
def graded(foam, foam_scan, foam_fit, foam_truth):
    return graded_local(foam_scan[3], foam[1], foam_fit, foam_truth, foam_scan[4])


def test_self_and_near_field_within_oracle_factor(graded):
    f, o = graded["fit"], graded["oracle"]
    assert f["self"] <= TOL["local_vs_oracle"] * o["self"]
    assert f["near"] <= TOL["local_vs_oracle"] * o["near"]


def test_whole_columns_beat_exact_near_field_zero_beyond(graded):
    assert graded["fit"]["column"] < graded["fit"]["floor"]


def test_every_probed_column_keeps_full_rank(foam_fit):
    assert foam_fit.diagnostics["rank_deficient"] == []


def test_spoiled_probes_are_found_and_good_ones_kept(foam_fit, foam_scan):
    plan, rec, _, _, spoiled = foam_scan
    trimmed, bad = set(foam_fit.diagnostics["trimmed_ids"]), set(spoiled)
    good = {p.probe_id for p in rec.probes} - set(plan["holdout"]) - bad
    assert len(trimmed & bad) >= TOL["spoiled_recall"] * len(bad)
    assert len(trimmed & good) <= TOL["good_trimmed"] * len(good)


def test_unprobed_columns_are_inferred_not_zero(foam_fit, graded):
    inferred = np.flatnonzero(foam_fit.measured == 1)
    assert len(inferred) == len(foam_fit.measured) - len(graded["cols"])
    assert foam_fit.diagnostics["unknown_columns"] == []
    E, T = graded["E"], graded["T"]
    for c in inferred:
        s = slice(3 * c, 3 * c + 3)
        assert np.linalg.norm(E[s, s]) > 0
    self_err = [np.linalg.norm(E[3 * c:3 * c + 3, 3 * c:3 * c + 3] - T[3 * c:3 * c + 3, 3 * c:3 * c + 3])
                / np.linalg.norm(T[3 * c:3 * c + 3, 3 * c:3 * c + 3]) for c in inferred]
    assert np.median(self_err) < 0.3


def test_poke_force_at_probed_and_inferred_vertices(foam, foam_fit, foam_truth, graded):
    """The issue's 3.6× too-stiff poke: a 2 mm push of an 8 mm sphere on the top face, at
    every probed top vertex (the sphere's patch takes in unprobed neighbours: before their
    shifted columns were calibrated on their reciprocal blocks, one near a corner was
    1.24×) and at 8 unprobed interior ones."""
    mesh = foam[1]
    top = graded["xyz"][:, 2] > 0.0199
    interior = top & (np.abs(graded["xyz"][:, 0]) < 0.035) & (np.abs(graded["xyz"][:, 1]) < 0.025)
    probed = [c for c in graded["cols"] if top[c]]
    unprobed = [c for c in np.flatnonzero(foam_fit.measured == 1) if interior[c]][:8]
    for cols, tol in ((probed, TOL["poke_probed"]), (unprobed, TOL["poke_unprobed"])):
        ratio = poke_force(foam_fit, mesh, cols) / poke_force(foam_truth, mesh, cols)
        assert np.all(np.abs(ratio - 1) <= tol), ratio
