"""Neo-Hookean reference: agrees with linear FEM for small loads, converges, is consistent."""
import numpy as np
import pytest

from physcan.facility.objects.block import make_block
from physcan.facility.truth.fem import assemble_elasticity, solve_static
from physcan.facility.truth.hyperelastic import NeoHookeanSystem, solve_load_path

SMALL_LOAD_REL_TOL = 0.01        # the brief: < 1 % against the linear solve for small loads
TANGENT_FD_TOL = 1e-5            # relative error of the tangent against central differences
PATH_INDEPENDENCE_TOL = 1e-6     # elastic equilibrium does not depend on the load steps


@pytest.fixture(scope="module")
def case():
    obj = make_block(divisions=(6, 4, 3))
    top = np.flatnonzero(obj.tet_nodes[:, 2] > 0.04 - 1e-9)
    f = np.zeros(3 * len(obj.tet_nodes))
    f[3 * top + 2] = -1.0 / len(top)                       # 1 N total, pressing down
    u1 = solve_static(assemble_elasticity(obj), f)          # m per N
    return obj, f, u1, NeoHookeanSystem(obj)


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


def test_small_load_matches_linear_solve(case):
    obj, f, u1, system = case
    F = 1e-3 * 0.04 / np.abs(u1).max()                      # linear max displacement 0.1 % of height
    path = solve_load_path(obj, f, [F], system=system)
    assert path.converged
    assert _rel(path.u[0], F * u1) < SMALL_LOAD_REL_TOL
    assert np.all(path.u[0].reshape(-1, 3)[obj.fixed_nodes] == 0)


def test_large_load_converges_and_departs_from_linear(case):
    obj, f, u1, system = case
    F = 0.1 * 0.04 / np.abs(u1).max()                       # 10 % of the height
    path = solve_load_path(obj, f, [F / 2, F], system=system)
    assert path.converged and path.failure == "" and len(path.u) == 2
    assert path.iterations.max() <= 8                       # Newton, not a crawl
    u_sk = np.empty_like(path.u[-1])
    u_sk[system.perm] = path.u[-1]
    r = system.residual(u_sk, F * f[np.argsort(system.perm)])
    assert np.linalg.norm(r) <= max(1e-8 * F * np.linalg.norm(f), system.atol) * 1.0001
    assert _rel(path.u[-1], F * u1) > SMALL_LOAD_REL_TOL    # geometric nonlinearity is visible


def test_equilibrium_is_path_independent(case):
    obj, f, u1, system = case
    F = 0.05 * 0.04 / np.abs(u1).max()
    one = solve_load_path(obj, f, [F], system=system).u[-1]
    many = solve_load_path(obj, f, [F / 4, F / 2, F], system=system).u[-1]
    assert _rel(many, one) < PATH_INDEPENDENCE_TOL


def test_tangent_matches_finite_differences(case):
    obj, f, u1, system = case
    u = np.zeros(system.ndof)
    u[system.perm] = 200.0 * u1                              # a few % strain
    rng = np.random.default_rng(0)
    du = rng.standard_normal(len(system.free)) * 1e-7
    up, um = u.copy(), u.copy()
    up[system.free] += du
    um[system.free] -= du
    zero = np.zeros(system.ndof)
    fd = (system.residual(up, zero) - system.residual(um, zero)) / 2
    assert _rel(system.tangent(u) @ du, fd) < TANGENT_FD_TOL


def test_until_stops_the_path(case):
    obj, f, u1, system = case
    path = solve_load_path(obj, f, [1.0, 2.0, 3.0], system=system, until=lambda u: True)
    assert path.converged and len(path.u) == 1 and path.factors.tolist() == [1.0]


def test_bad_loads_length_raises(case):
    obj, f, u1, system = case
    with pytest.raises(ValueError, match="loads must have"):
        solve_load_path(obj, f[:-3], [1.0], system=system)


@pytest.mark.parametrize("factors", [[], [0.0, 1.0], [2.0, 1.0]])
def test_bad_factors_raise(case, factors):
    obj, f, u1, system = case
    with pytest.raises(ValueError, match="factors must be positive and increasing"):
        solve_load_path(obj, f, factors, system=system)


def test_bad_poisson_ratio_raises():
    import dataclasses
    obj = make_block(divisions=(2, 2, 2))
    bad = dataclasses.replace(obj, poisson=np.full(len(obj.tets), 0.5))
    with pytest.raises(ValueError, match="Poisson ratio"):
        NeoHookeanSystem(bad)
