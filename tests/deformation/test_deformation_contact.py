import tracemalloc

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from deformation_helpers import TOL
from physcan.deformation.capacitance import add_contact, remove_contact
from physcan.deformation.contact import init_contact, run_haptic, solve_contact_direct, step_contact
from physcan.facility.truth.elasticity import _expand, fem_system, hat_load_matrix

TOP = 0.04                                    # the block's top face, m


@pytest.fixture()
def state(truth, mesh):
    return init_contact(truth, mesh, radius=0.03)


def _press(st, xy=(0.004, 0.003), depth=0.004):
    return step_contact(st, np.array([xy[0], xy[1], TOP + st.model.radius - depth])).copy()


def test_contact_matches_direct_fem_solve_with_the_same_constraints(state, truth, mesh, block):
    F = _press(state)
    S = state.live.active[:state.live.n_active].copy()
    t = state.scratch.target[:state.live.n_active].copy()
    assert len(S) >= 3
    # the FEM with normal constraints on the hat averages of the contact vertices (KKT system)
    system = fem_system(block)
    free = truth.free_ids.astype(np.int64)
    areas = truth.vertex_areas.astype(np.float64)
    Bv = _expand(hat_load_matrix(block, mesh, 1)[:, free]).tocsc()          # (3Nn, 3n)
    N = mesh.vertex_normals(1)[free]
    fd = system.free_dofs
    Q = sp.hstack([Bv[:, 3 * i:3 * i + 3] @ sp.csc_matrix(N[i][:, None]) / areas[i] for i in S]).tocsr()[fd]
    K = system.K[fd][:, fd]
    kkt = sp.bmat([[K, Q], [Q.T, None]]).tocsc()
    sol = spla.spsolve(kkt, np.concatenate([np.zeros(len(fd)), t]))
    u = np.zeros(system.K.shape[0])
    u[fd] = sol[:len(fd)]
    lam_fem = -sol[len(fd):] / areas[S]
    u_fem = (Bv.T @ u) / np.repeat(areas, 3)
    assert np.abs(state.live.traction[:state.live.n_active] - lam_fem).max() < TOL["contact_vs_fem"] * np.abs(lam_fem).max() * 1e3
    assert np.abs(state.live.displacement - u_fem).max() < 1e-4 * np.abs(u_fem).max()
    F_fem = -np.sum((areas[S] * lam_fem)[:, None] * N[S], axis=0)
    np.testing.assert_allclose(F, F_fem, rtol=1e-4)


def test_contact_equals_direct_capacitance_solve(state, truth, mesh):
    _press(state)
    lam, u = solve_contact_direct(truth, mesh, state.live.active[:state.live.n_active], state.scratch.target[:state.live.n_active])
    np.testing.assert_allclose(state.live.traction[:state.live.n_active], lam, rtol=TOL["contact_vs_fem"])
    np.testing.assert_allclose(state.live.displacement, u, rtol=1e-6, atol=1e-12)


def test_incremental_inverse_equals_refactoring(state):
    rng = np.random.default_rng(0)
    n = len(state.model.positions)
    for _ in range(60):
        if state.live.n_active and (rng.random() < 0.4 or state.live.n_active >= 20):
            remove_contact(state, int(rng.integers(state.live.n_active)))
        else:
            i = int(rng.integers(n))
            if not state.live.in_active[i]:
                add_contact(state, i)
        S = state.live.active[:state.live.n_active]
        if state.live.n_active:
            ref = np.linalg.inv(state.model.compliance[np.ix_(S, S)])
            assert np.abs(state.live.inverse[:state.live.n_active, :state.live.n_active] - ref).max() < TOL["incremental"] * np.abs(ref).max()
        assert state.live.in_active.sum() == state.live.n_active


def test_force_opposes_penetration_and_grows_with_depth(state):
    forces = [np.linalg.norm(_press(state, depth=d)) for d in (0.001, 0.002, 0.004)]
    F = _press(state, depth=0.004)
    assert F[2] > 0 and abs(F[0]) < 0.2 * F[2]             # pushes the probe up, out of the top
    assert forces[0] < forces[1] < forces[2]
    assert np.all(state.live.traction[:state.live.n_active] < 0)                 # compressive tractions only
    assert np.linalg.norm(step_contact(state, np.array([0.0, 0.0, TOP + 2 * state.model.radius]))) == 0
    assert state.live.n_active == 0


def test_force_is_smooth_while_sliding_across_vertices(truth, mesh):
    st = init_contact(truth, mesh, radius=0.02)
    x = np.linspace(-0.02, 0.02, 2000)                      # 20 µm per step across ~4 vertices
    path = np.stack([x, np.full_like(x, 0.003), np.full_like(x, TOP + st.model.radius - 0.003)], 1)
    F = run_haptic(st, path)
    jumps = np.linalg.norm(np.diff(F, axis=0), axis=1)
    assert np.max(jumps) < 0.02 * np.median(np.linalg.norm(F, axis=1))


def test_step_writes_preallocated_buffers_without_allocating(state):
    u_buf, f_buf = state.live.displacement, state.live.force
    for k in range(20):
        _press(state, xy=(0.004 + 1e-4 * k, 0.003))
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    for k in range(50):
        step_contact(state, np.array([0.006 + 1e-5 * k, 0.003, TOP + state.model.radius - 0.004]))
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    assert state.live.displacement is u_buf and state.live.force is f_buf
    assert peak < 8 * len(state.model.positions)                              # not even one n-vector temporary


def test_init_contact_rejects_bad_input(truth, mesh):
    import dataclasses
    with pytest.raises(ValueError, match="radius"):
        init_contact(truth, mesh, radius=-1.0)
    bad = dataclasses.replace(truth, U=np.full_like(truth.U, np.nan))
    with pytest.raises(ValueError, match="NaN"):
        init_contact(bad, mesh)
    with pytest.raises(ValueError, match="max_contacts"):
        init_contact(truth, mesh, max_contacts=0)
