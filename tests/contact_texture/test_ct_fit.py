"""Round trips on the two-region block: fit, bad rubs, active exploration, validation, figure."""
import dataclasses

import numpy as np
import pytest

from ct_fixtures import GLAZED, ROUGH, surface_mesh, top_vertices
from physcan.bundle.records import ContactTextureRecords, ScanBundle
from physcan.contact_texture.ar_noise import fit_ar_noisy
from physcan.contact_texture.explore import explore_contact_texture
from physcan.contact_texture.figure import figure_contact_texture
from physcan.contact_texture.fit import analyze_rub, fit_contact_texture, roughness_segments
from physcan.contact_texture.validate import validate_contact_texture
from physcan.facility.instruments.rubber import VirtualRubbingProbe, acquire_rubs
from physcan.facility.objects.block import top_face_mesh
from physcan.plan.rubs import plan_rubs_at
from physcan.facility.truth.texture import true_contact_texture
from physcan.modelfile.behavior import BehaviorModel

MU_TOL_GLAZED = 0.005
MU_TOL_ROUGH = 0.03        # one 10 mm rub averages only ~5 independent stretches of μ̃
SIGMA_REL_TOL = 0.35


@pytest.fixture(scope="module")
def scan(block):
    mesh = surface_mesh(block, tilt_deg=5.0)
    top = top_vertices(block)
    plan = plan_rubs_at(mesh, np.repeat(top, 2), seed=0, holdout=list(range(0, 2 * len(top), 10)))
    recs, inst = acquire_rubs(block, mesh, plan, seed=1)
    man = {"instruments": inst, "plan": {"contact_texture": plan}, "object": {"name": "block"}}
    bundle = ScanBundle(manifest=man, geometry=None, contact_texture=recs)
    return mesh, bundle, fit_contact_texture(bundle, mesh), top


def test_fit_round_trip_mu_and_sigma(block, scan):
    mesh, bundle, model, top = scan
    truth = true_contact_texture(block, mesh)
    x = block.surface_vertices[:, 0]
    glazed = top[x[top] < -0.006]
    rough = top[x[top] > 0.006]
    assert np.abs(model.mu[glazed] - GLAZED["mu"]).max() <= MU_TOL_GLAZED
    assert np.abs(model.mu[rough] - ROUGH["mu"]).max() <= MU_TOL_ROUGH
    assert abs(np.median(model.mu[rough]) - ROUGH["mu"]) <= 0.01
    assert abs(np.median(model.sigma[rough]) / truth.sigma[rough[0]] - 1) < SIGMA_REL_TOL
    assert np.all(np.abs(model.reflection) < 1) and np.all(model.mu >= 0)
    assert model.measured.sum() == len(top) and len(model.mu) == len(mesh.vertices)


def test_rough_ar_within_own_confidence_intervals(scan):
    """AR(2) on all rough-region rubs pooled about their pooled μ, compensated for the sensor
    noise (``fit_ar_noisy``): the truth inside the estimator's own 95 % intervals."""
    mesh, bundle, model, _ = scan
    est = [analyze_rub(r, bundle.manifest) for r in bundle.contact_texture.rubs
           if mesh.vertices[r.vertex, 0] > 0.006]
    segs, nvar = roughness_segments(est, float(np.mean([e.mu for e in est])))
    fit = fit_ar_noisy(segs, nvar, 2)
    a_true = np.array(ROUGH["rough"][:2])
    assert np.all((fit.ci[:, 0] <= a_true) & (a_true <= fit.ci[:, 1])), (fit.a, fit.ci)
    assert fit.sigma_ci[0] <= ROUGH["rough"][2] <= fit.sigma_ci[1], (fit.sigma, fit.sigma_ci)


def test_validation_predicts_held_out_rubs(scan):
    mesh, bundle, model, _ = scan
    rep = validate_contact_texture(BehaviorModel(name="block", mesh=mesh, contact_texture=model), bundle)
    assert rep["n_holdout"] > 0 and rep["mu_abs_err_mean"] < 0.02 and rep["lsd_db_median"] < 8


def test_figure_draws_the_measured_rub_the_simulation_and_the_friction_map(scan, tmp_path):
    """Fig. 7 left plots a measured μ_e curve from the bundle (absent without one), Fig. 7 right
    the simulated one, Fig. 8 the friction map: every panel has ink, and the bundle adds a curve."""
    import matplotlib.image as mpimg
    mesh, bundle, model, _ = scan
    m = BehaviorModel(name="block", mesh=mesh, contact_texture=model)
    img = mpimg.imread(figure_contact_texture(m, bundle, tmp_path / "ct.png"))[..., :3]
    bare = mpimg.imread(figure_contact_texture(m, None, tmp_path / "bare.png"))[..., :3]
    assert img.shape == bare.shape and img.shape[1] > 2.5 * img.shape[0]    # 15 × 5.2 in, three panels

    def ink(im, lo, hi):   # share of non-white pixels in a horizontal slice of the figure
        w = im.shape[1]
        return float(np.mean(im[:, int(lo * w):int(hi * w)].min(axis=2) < 0.9))
    # panel boundaries from the 1 : 1 : 1.5 width ratios
    assert ink(img, 0.04, 0.27) > ink(bare, 0.04, 0.27) + 0.005      # the measured curve
    assert ink(img, 0.33, 0.55) > 0.01 and ink(img, 0.62, 0.98) > 0.05


def _one_rub(scan, **changes):
    mesh, bundle, _, _ = scan
    return dataclasses.replace(bundle.contact_texture.rubs[1], **changes), bundle.manifest


def test_nan_force_names_the_rub(scan):
    r, man = _one_rub(scan)
    raw = r.force_raw.copy()
    raw[10, 2] = np.nan
    with pytest.raises(ValueError, match=f"rub {r.rub_id} .*NaN"):
        analyze_rub(dataclasses.replace(r, force_raw=raw), man)


def test_zero_normal_force_names_the_rub(scan):
    r, man = _one_rub(scan)
    with pytest.raises(ValueError, match=f"rub {r.rub_id} .*normal_force"):
        analyze_rub(dataclasses.replace(r, normal_force=0.0), man)


def test_non_overlapping_strokes_name_the_rub(scan):
    r, man = _one_rub(scan)
    pos = r.position.copy()
    d = r.path[-1] - r.path[0]
    pos[r.stroke == -1] += 1.2 * d
    with pytest.raises(ValueError, match=f"rub {r.rub_id} .*do not overlap"):
        analyze_rub(dataclasses.replace(r, position=pos), man)


def test_fit_rejects_bundle_without_rubs(scan):
    mesh, bundle, _, _ = scan
    with pytest.raises(ValueError, match="no contact_texture"):
        fit_contact_texture(dataclasses.replace(bundle, contact_texture=ContactTextureRecords(())), mesh)


def test_active_exploration_refines_at_the_boundary(block):
    mesh = top_face_mesh(block)
    calls = []

    class CountingRubber(VirtualRubbingProbe):
        def acquire(self, plan):
            calls.append(plan["vertices"])
            return super().acquire(plan)

    budget = 40
    recs = explore_contact_texture(mesh, CountingRubber(block, mesh, seed=9), seed=0, budget=budget,
                                   plan_options={"path_length": 0.006})
    assert len(recs.rubs) <= budget and len(calls) >= 2
    assert [r.rub_id for r in recs.rubs] == list(range(len(recs.rubs)))
    x = np.asarray(mesh.vertices)[np.asarray(calls[1]), 0]
    assert np.mean(np.abs(x) < 0.012) >= 0.75, x   # the first refinement goes to the μ step at x = 0


def test_fit_skips_a_spoiled_rub_and_records_why(scan):
    mesh, bundle, _, _ = scan
    rubs = list(bundle.contact_texture.rubs)
    r = rubs[1]
    pos = r.position.copy()
    pos[r.stroke == -1] += 1.2 * (r.path[-1] - r.path[0])
    rubs[1] = dataclasses.replace(r, position=pos)
    model = fit_contact_texture(dataclasses.replace(bundle, contact_texture=ContactTextureRecords(tuple(rubs))), mesh)
    assert "do not overlap" in model.diagnostics["rejected_rubs"][str(int(r.rub_id))]
    assert len(model.diagnostics["rejected_rubs"]) == 1


def test_plan_and_acquire_explored_gives_a_pipeline_plan(block):
    import json

    from physcan.facility.instruments.rubber import plan_and_acquire_explored
    mesh = top_face_mesh(block)
    recs, plan, inst = plan_and_acquire_explored(block, mesh, seed=2, budget=20,
                                                 plan_options={"path_length": 0.006})
    json.dumps(plan)
    assert plan["mode"] == "active" and len(plan["rub_ids"]) == len(recs.rubs) <= 20
    assert set(plan["holdout"]) <= set(plan["rub_ids"]) and "force_sensor" in inst
    assert len(plan["paths"]) == len(recs.rubs)
