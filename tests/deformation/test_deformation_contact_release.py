"""Invariants of the optimised contact step (benchmarks/deformation_contact): every contact
vertex's normal line meets the probe sphere (any vertex off it is released, not only the
arg-max-λ one), tractions stay compressive, and the maintained λ equals a refactored solve."""
import numpy as np

from physcan.deformation.contact import init_contact, run_haptic, step_contact

TOP = 0.04                                    # the block's top face, m


def test_sliding_probe_keeps_only_vertices_under_the_sphere(truth, mesh):
    st = init_contact(truth, mesh, radius=0.012)
    x = np.linspace(-0.03, 0.03, 600)
    for xi in x:
        step_contact(st, np.array([xi, 0.003, TOP + st.model.radius - 0.003]), displacement=False)
        S = st.live.active[:st.live.n_active]
        assert np.all(st.scratch.disc[S] > 0), "a vertex off the sphere stayed in contact"
        assert np.all(st.live.traction[:st.live.n_active] <= 0)
    assert st.live.n_active > 0


def test_force_step_matches_refactored_solve_along_a_path(truth, mesh):
    st = init_contact(truth, mesh, radius=0.02)
    x = np.linspace(-0.02, 0.02, 200)
    path = np.stack([x, np.full_like(x, 0.003), np.full_like(x, TOP + st.model.radius - 0.003)], 1)
    F = run_haptic(st, path)
    S, lam = st.live.active[:st.live.n_active], st.live.traction[:st.live.n_active]
    ref = np.linalg.solve(st.model.compliance[np.ix_(S, S)], st.scratch.target[:st.live.n_active])
    np.testing.assert_allclose(lam, ref, rtol=1e-8)
    np.testing.assert_allclose(F[-1], -(st.model.areas[S] * lam) @ st.model.normals[S], rtol=1e-10)
