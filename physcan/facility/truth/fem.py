"""Linear-elastic finite elements for the virtual facility's ground truth.

P1 tetrahedra assembled by scikit-fem (a well-kept library; we do not write our own
assembly). Stiffness K (N/m) with per-tet Young's modulus and Poisson ratio, consistent
mass M (kg) with per-tet density. DOF ordering is node-major, [x0, y0, z0, x1, ...].
Static solves reuse one SuperLU factorisation of K restricted to the free DOFs, with
COLAMD ordering (FIELD-NOTES: the default MMD_AT_PLUS_A was 6× slower here).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from skfem import Basis, BilinearForm, ElementTetP1, ElementVector, MeshTet, asm
from skfem.helpers import ddot, dot, eye, sym_grad, trace

from ..objects.virtual_object import VirtualObject


@BilinearForm
def _stiffness(u, v, w):
    eps_u, eps_v = sym_grad(u), sym_grad(v)
    sigma = 2.0 * w.mu * eps_u + w.lam * eye(trace(eps_u), 3)
    return ddot(sigma, eps_v)


@BilinearForm
def _mass(u, v, w):
    return w.rho * dot(u, v)


@dataclass(eq=False)
class FemSystem:
    """Assembled elasticity of one object.

    K : (3Nn, 3Nn) csr, N/m; M : (3Nn, 3Nn) csr, kg; free_dofs : (n_free,) int64, the DOFs
    not held by ``obj.fixed_nodes``; nodes : (Nn, 3) m.
    """

    K: sp.csr_matrix
    M: sp.csr_matrix
    free_dofs: np.ndarray
    nodes: np.ndarray
    _lu: object = field(default=None, repr=False)

    def factor(self):
        """SuperLU factorisation of K on the free DOFs (cached)."""
        if self._lu is None:
            Kff = self.K[self.free_dofs][:, self.free_dofs].tocsc()
            self._lu = spla.splu(Kff, permc_spec="COLAMD")
        return self._lu


def _node_major_permutation(basis) -> np.ndarray:
    """Index array p with p[3*i + c] = skfem dof of node i, component c."""
    return np.asarray(basis.nodal_dofs.T.reshape(-1), dtype=np.int64)


def assemble_elasticity(obj: VirtualObject) -> FemSystem:
    """Assemble K and M for ``obj`` (P1 tets, per-tet E, ν, ρ).

    Raises
    ------
    ValueError
        If a material parameter is non-positive or ν is outside (−1, 0.5).
    """
    E, nu, rho = (np.asarray(a, dtype=np.float64) for a in (obj.young, obj.poisson, obj.density))
    if np.any(E <= 0) or np.any(rho <= 0):
        raise ValueError(f"object {obj.name!r}: Young's modulus (Pa) and density (kg/m³) must be > 0")
    if np.any(nu <= -1) or np.any(nu >= 0.5):
        raise ValueError(f"object {obj.name!r}: Poisson ratio must be in (−1, 0.5), got range "
                         f"[{nu.min()}, {nu.max()}]")
    mesh = MeshTet(np.ascontiguousarray(obj.tet_nodes.T), np.ascontiguousarray(obj.tets.T))
    basis = Basis(mesh, ElementVector(ElementTetP1()))
    nqp = basis.X.shape[1]
    lam = (E * nu / ((1 + nu) * (1 - 2 * nu)))[:, None].repeat(nqp, axis=1)
    mu = (E / (2 * (1 + nu)))[:, None].repeat(nqp, axis=1)
    K = asm(_stiffness, basis, lam=lam, mu=mu)
    M = asm(_mass, basis, rho=rho[:, None].repeat(nqp, axis=1))
    p = _node_major_permutation(basis)
    K = K[p][:, p].tocsr()
    M = M[p][:, p].tocsr()
    fixed = np.repeat(np.asarray(obj.fixed_nodes, dtype=bool), 3)
    return FemSystem(K=K, M=M, free_dofs=np.flatnonzero(~fixed), nodes=obj.tet_nodes)


def solve_static(system: FemSystem, loads: np.ndarray) -> np.ndarray:
    """Displacements (3Nn, k) in m for nodal loads (3Nn,) or (3Nn, k) in N; fixed DOFs are zero."""
    loads = np.asarray(loads, dtype=np.float64)
    squeeze = loads.ndim == 1
    F = loads[:, None] if squeeze else loads
    if F.shape[0] != system.K.shape[0]:
        raise ValueError(f"loads must have {system.K.shape[0]} rows (3 per node), got {F.shape[0]}")
    u = np.zeros_like(F)
    u[system.free_dofs] = system.factor().solve(np.ascontiguousarray(F[system.free_dofs]))
    return u[:, 0] if squeeze else u
