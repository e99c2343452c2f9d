"""μ = tan(θ/2) is independent of the unknown normal; the naive mesh-normal estimate is not."""
import numpy as np

from ct_fixtures import rotation, surface_mesh, top_vertices
from physcan.bundle.records import ScanBundle
from physcan.contact_texture.fit import analyze_rub, fit_contact_texture
from physcan.contact_texture.friction import estimate_mu, estimate_mu_naive, mu_from_angle
from physcan.contact_texture.normal import eval_normal_model, fit_normal_model
from physcan.facility.instruments.rubber import acquire_rubs
from physcan.plan.rubs import plan_rubs_at

MU_TOL = 0.005          # the μ accuracy with the mesh normal 10° off
NORMAL_TOL_DEG = 1.0


def synthetic_strokes(mu, tilt_deg, n=200, seed=0, noise=0.0):
    """Matched forward/reverse forces on a true normal tilted from the mesh normal z."""
    rng = np.random.default_rng(seed)
    R = rotation(tilt_deg, axis=(1.0, 0.6, 0.0))
    n_true, x_mesh = R @ [0, 0, 1.0], np.array([1.0, 0, 0])
    u = x_mesh - (x_mesh @ n_true) * n_true
    u /= np.linalg.norm(u)
    mu_e = mu + 0.01 * rng.standard_normal(n)
    fn_p, fn_m = 0.5 * (1 + 0.05 * rng.random(n)), 0.45 * (1 + 0.05 * rng.random(n))
    fp = fn_p[:, None] * (n_true - mu_e[:, None] * u) + noise * rng.standard_normal((n, 3))
    fm = fn_m[:, None] * (n_true + mu_e[:, None] * u) + noise * rng.standard_normal((n, 3))
    return fp, fm, n_true, x_mesh, mu_e


def test_mu_from_angle_exact_for_any_normal():
    for tilt in (0.0, 10.0, 25.0):
        fp, fm, *_, mu_e = synthetic_strokes(0.3, tilt)
        np.testing.assert_allclose(mu_from_angle(fp, fm), mu_e, atol=1e-12)


def test_mu_with_tilted_normal_beats_naive():
    fp, fm, n_true, x_mesh, mu_e = synthetic_strokes(0.3, 10.0, noise=0.002)
    mu = estimate_mu(fp, fm)
    naive = estimate_mu_naive(fp, fm, [0, 0, 1.0], x_mesh)
    assert abs(mu - 0.3) <= MU_TOL
    assert abs(naive - 0.3) > 2 * abs(mu - 0.3)


def test_normal_model_recovers_true_normal():
    fp, fm, n_true, *_ = synthetic_strokes(0.2, 10.0, noise=0.002)
    coef = fit_normal_model(np.linspace(0, 0.01, len(fp)), fp, fm)
    n = eval_normal_model(coef, np.linspace(0, 0.01, 7))
    ang = np.degrees(np.arccos(np.clip(n @ n_true, -1, 1)))
    assert ang.max() < NORMAL_TOL_DEG


def test_instrument_round_trip_with_mesh_normal_10_degrees_off(block):
    """Glazed region (σ small): the paper's estimate within MU_TOL, the naive one worse."""
    mesh = surface_mesh(block, tilt_deg=10.0)
    assert np.degrees(np.arccos(mesh.vertex_normals()[top_vertices(block)][:, 2].min())) > 9.9
    glazed = [v for v in top_vertices(block) if block.surface_vertices[v, 0] < -0.006]
    plan = plan_rubs_at(mesh, glazed, seed=2)
    recs, inst = acquire_rubs(block, mesh, plan, seed=4)
    man = {"instruments": inst}
    nrm = mesh.vertex_normals()
    est = [analyze_rub(r, man, mesh_normal=nrm[r.vertex]) for r in recs.rubs]
    err = np.array([abs(e.mu - 0.09) for e in est])
    naive = np.array([abs(e.mu_naive - 0.09) for e in est])
    assert err.max() <= MU_TOL, err.max()
    assert naive.mean() > 3 * err.mean()
    model = fit_contact_texture(ScanBundle(manifest=man, geometry=None, contact_texture=recs), mesh)
    assert np.abs(model.mu[glazed] - 0.09).max() <= MU_TOL
