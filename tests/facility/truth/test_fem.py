"""FEM truth: a cantilever-free compression check against the analytic solution."""
import numpy as np
import pytest
from skfem import MeshTet

from physcan.facility.objects.virtual_object import SurfaceMaps, VirtualObject
from physcan.facility.truth.fem import assemble_elasticity, solve_static

RTOL_UNIAXIAL = 1e-6  # P1 reproduces a linear displacement field exactly


def _column(E=1e5, nu=0.0, h=0.1, a=0.02):
    m = MeshTet.init_tensor(np.linspace(0, a, 3), np.linspace(0, a, 3), np.linspace(0, h, 6))
    nodes, tets = m.p.T.copy(), m.t.T.astype(np.int64)
    const = lambda p: np.zeros(len(p))
    maps = SurfaceMaps(mu=const, roughness=lambda p: np.zeros((len(p), 4)),
                       albedo=lambda p: np.ones((len(p), 3)), region=lambda p: np.zeros(len(p), int),
                       region_names=("all",))
    n = len(tets)
    return VirtualObject(name="column", surface_vertices=nodes, surface_faces=np.zeros((0, 3), int),
                         tet_nodes=nodes, tets=tets, surface_node=np.arange(len(nodes)),
                         young=np.full(n, E), poisson=np.full(n, nu), density=np.full(n, 1000.0),
                         rayleigh=(0.0, 0.0), fixed_nodes=nodes[:, 2] < 1e-9, maps=maps,
                         material="test")


def test_uniaxial_compression_matches_hooke():
    # nu = 0: a uniform top traction gives u_z = -sigma h / E, with no lateral coupling
    E, h, a = 1e5, 0.1, 0.02
    obj = _column(E=E, h=h, a=a)
    system = assemble_elasticity(obj)
    top = np.flatnonzero(obj.tet_nodes[:, 2] > h - 1e-9)
    # consistent nodal loads of a uniform traction on the top face: assemble by lumping face areas
    # exactly via the vertical reaction of a prescribed uniform strain instead
    eps = -1e-3
    u_exact = np.zeros(3 * len(obj.tet_nodes))
    u_exact[2::3] = eps * obj.tet_nodes[:, 2]
    f = system.K @ u_exact
    loads = np.zeros_like(f)
    loads[3 * top + 2] = f[3 * top + 2]
    u = solve_static(system, loads)
    # lateral nodes are free, so with nu = 0 the exact field is recovered
    assert np.allclose(u[2::3], u_exact[2::3], rtol=0, atol=RTOL_UNIAXIAL * abs(eps) * h)
    assert np.isclose(loads[3 * top + 2].sum(), eps * E * a * a, rtol=1e-9)


def test_stiffness_is_symmetric_positive_definite_on_free_dofs():
    system = assemble_elasticity(_column(nu=0.3))
    Kff = system.K[system.free_dofs][:, system.free_dofs]
    assert abs(Kff - Kff.T).max() <= 1e-9 * abs(Kff).max()
    assert np.linalg.eigvalsh(Kff.toarray()).min() > 0
    assert np.isclose(system.M.sum() / 3, 1000.0 * 0.02 * 0.02 * 0.1, rtol=1e-12)


def test_bad_poisson_ratio_is_rejected():
    obj = _column()
    obj.poisson[:] = 0.5
    with pytest.raises(ValueError, match="Poisson"):
        assemble_elasticity(obj)
