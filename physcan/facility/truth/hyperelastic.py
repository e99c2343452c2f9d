"""Geometrically nonlinear static reference: compressible neo-Hookean elasticity (P1 tets).

Checks the limits of the linear Green's-function model (paper §5: the linear model
exaggerates deformation beyond ~15 % of the tiger's diameter). Same mesh, fixture
(``obj.fixed_nodes``) and material as ``fem.assemble_elasticity``: per-tet Lamé constants
λ = Eν/((1+ν)(1−2ν)), μ = E/(2(1+ν)). Strain energy density (Pa), with F = I + ∇u, J = det F,

    W = μ/2 (tr FᵀF − 3) − μ ln J + λ/2 (ln J)²,
    P = μ (F − F⁻ᵀ) + λ ln J F⁻ᵀ                                  (1st Piola–Kirchhoff),
    dP[H] = μ H + (μ − λ ln J) F⁻ᵀ Hᵀ F⁻ᵀ + λ tr(F⁻¹H) F⁻ᵀ         (its linearisation),

which reduces to linear elasticity at F = I. Residual ∫P:∇v and tangent ∫dP[∇du]:∇v are
assembled by scikit-fem (``LinearForm``/``BilinearForm``, as in its hyperelasticity
examples); P1 gradients are constant per tet, so one quadrature point is exact. Loads are
dead loads (fixed nodal forces, N), as in the linear model. Newton's method with
backtracking (no inverted tets, decreasing residual) and load stepping that halves a step
when Newton fails. DOF ordering is node-major, [x0, y0, z0, x1, ...], like ``fem.py``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse.linalg as spla
from skfem import Basis, BilinearForm, ElementTetP1, ElementVector, LinearForm, MeshTet, asm
from skfem.helpers import ddot, det, grad, identity, inv, transpose, trace

from ..objects.virtual_object import VirtualObject
from .fem import _node_major_permutation


def _mm(A, B):
    return np.einsum("ij...,jk...->ik...", A, B)


def _kinematics(w):
    F = identity(grad(w["u"])) + grad(w["u"])
    return F, det(F), transpose(inv(F))


@LinearForm
def _internal_force(v, w):
    F, J, FinvT = _kinematics(w)
    P = w.mu * (F - FinvT) + w.lam * np.log(J) * FinvT
    return ddot(P, grad(v))


@BilinearForm
def _tangent(du, v, w):
    F, J, FinvT = _kinematics(w)
    H = grad(du)
    dP = (w.mu * H + (w.mu - w.lam * np.log(J)) * _mm(_mm(FinvT, transpose(H)), FinvT)
          + w.lam * trace(_mm(transpose(FinvT), H)) * FinvT)
    return ddot(dP, grad(v))


@dataclass
class LoadPath:
    """Result of ``solve_load_path``.

    u : (k, 3Nn) float64, m, displacement at each requested load factor reached (node-major);
    factors : (k,) the load factors reached (a prefix of the requested ones);
    iterations : (k,) Newton iterations spent to reach each factor (all sub-steps);
    converged : bool, every requested factor was reached;
    failure : str, why the path stopped early ("" if converged);
    last_factor : float, the largest load factor at which Newton converged.
    """

    u: np.ndarray
    factors: np.ndarray
    iterations: np.ndarray
    converged: bool
    failure: str = ""
    last_factor: float = 0.0
    history: list = field(default_factory=list, repr=False)


class NeoHookeanSystem:
    """Residual, tangent and Newton solver of one fixtured object (skfem DOF order inside)."""

    def __init__(self, obj: VirtualObject):
        E, nu = (np.asarray(a, dtype=np.float64) for a in (obj.young, obj.poisson))
        if np.any(E <= 0):
            raise ValueError(f"object {obj.name!r}: Young's modulus (Pa) must be > 0")
        if np.any(nu <= -1) or np.any(nu >= 0.5):
            raise ValueError(f"object {obj.name!r}: Poisson ratio must be in (−1, 0.5), got range "
                             f"[{nu.min()}, {nu.max()}]")
        mesh = MeshTet(np.ascontiguousarray(obj.tet_nodes.T), np.ascontiguousarray(obj.tets.T))
        self.basis = Basis(mesh, ElementVector(ElementTetP1()), intorder=1)
        nqp = self.basis.X.shape[1]
        self.lam = (E * nu / ((1 + nu) * (1 - 2 * nu)))[:, None].repeat(nqp, axis=1)
        self.mu = (E / (2 * (1 + nu)))[:, None].repeat(nqp, axis=1)
        self.perm = _node_major_permutation(self.basis)       # node-major → skfem
        fixed = np.repeat(np.asarray(obj.fixed_nodes, dtype=bool), 3)
        self.free = self.perm[~fixed]                          # skfem dofs that move
        self.ndof = self.basis.N
        # residual round-off floor, N: ~1e-13 of the force μ L² (measured floor ~1e-14 μ L²)
        size = np.ptp(obj.tet_nodes, axis=0).max()
        self.atol = 1e-13 * float(self.mu.max()) * size ** 2

    def min_jacobian(self, u: np.ndarray) -> float:
        """Smallest det F over the tets for skfem-ordered displacement u (m)."""
        g = grad(self.basis.interpolate(u))
        return float(np.min(det(identity(g) + g)))

    def residual(self, u: np.ndarray, f_ext: np.ndarray) -> np.ndarray:
        """Free part of f_int(u) − f_ext (N), skfem order."""
        f_int = asm(_internal_force, self.basis, u=self.basis.interpolate(u), lam=self.lam, mu=self.mu)
        return (f_int - f_ext)[self.free]

    def tangent(self, u: np.ndarray):
        """Free–free block of the tangent stiffness (N/m) at u, csc."""
        K = asm(_tangent, self.basis, u=self.basis.interpolate(u), lam=self.lam, mu=self.mu)
        return K[self.free][:, self.free].tocsc()

    def newton(self, u0: np.ndarray, f_ext: np.ndarray, tol: float, max_iter: int):
        """Newton with backtracking from u0; returns (u, iterations, ok, message)."""
        u = u0.copy()
        scale = np.linalg.norm(f_ext[self.free])
        goal = max(tol * scale, self.atol)
        r = self.residual(u, f_ext)
        if np.linalg.norm(r) <= goal:
            return u, 0, True, ""
        for it in range(1, max_iter + 1):
            try:
                du = spla.splu(self.tangent(u), permc_spec="COLAMD").solve(-r)
            except RuntimeError as exc:                          # singular tangent: a limit point
                return u, it, False, f"tangent factorisation failed ({exc})"
            alpha, r_norm = 1.0, np.linalg.norm(r)
            for _ in range(12):
                trial = u.copy()
                trial[self.free] += alpha * du
                if self.min_jacobian(trial) > 0:
                    r_trial = self.residual(trial, f_ext)
                    if np.all(np.isfinite(r_trial)) and np.linalg.norm(r_trial) < (1 - 1e-4 * alpha) * r_norm:
                        break
                alpha *= 0.5
            else:
                return u, it, False, f"line search failed (|R|/|f| = {r_norm / scale:.2e})"
            u, r = trial, r_trial
            if np.linalg.norm(r) <= goal:
                return u, it, True, ""
        return u, max_iter, False, f"no convergence in {max_iter} iterations " \
                                   f"(|R|/|f| = {np.linalg.norm(r) / scale:.2e})"


def solve_load_path(obj: VirtualObject, loads: np.ndarray, factors, *, tol: float = 1e-8,
                    max_iter: int = 30, max_halvings: int = 6,
                    system: NeoHookeanSystem | None = None, until=None) -> LoadPath:
    """Neo-Hookean static equilibrium under the dead load ``factor · loads`` for each factor.

    Parameters
    ----------
    obj : VirtualObject, mesh, material and fixture
    loads : (3Nn,) float64, N, node-major nodal reference load
    factors : (k,) increasing positive load factors; each is reached by load stepping from
        the previous one (a failed step is halved up to ``max_halvings`` times)
    tol : relative residual |R_free| / |f_free| at convergence (or the round-off floor
        ``system.atol``, N, whichever is larger)
    max_iter : Newton iterations per (sub-)step
    system : a prebuilt ``NeoHookeanSystem`` of ``obj`` (reused across calls), optional
    until : callable (3Nn,) node-major displacement (m) → bool, optional; the path stops
        (``converged`` True) after the first factor at which it returns True

    Returns
    -------
    LoadPath, stopping at the first factor that cannot be reached (``failure`` says why).

    Raises
    ------
    ValueError
        If ``loads`` has the wrong length or ``factors`` is not positive and increasing.
    """
    sysm = system if system is not None else NeoHookeanSystem(obj)
    loads = np.asarray(loads, dtype=np.float64).reshape(-1)
    if loads.shape[0] != sysm.ndof:
        raise ValueError(f"loads must have {sysm.ndof} entries (3 per node), got {loads.shape[0]}")
    factors = np.asarray(factors, dtype=np.float64).reshape(-1)
    if factors.size == 0 or factors[0] <= 0 or np.any(np.diff(factors) <= 0):
        raise ValueError(f"factors must be positive and increasing, got {factors.tolist()}")
    f_ref = np.empty_like(loads)
    f_ref[sysm.perm] = loads                                   # node-major → skfem order
    u = np.zeros(sysm.ndof)
    done, out_u, its, history = 0.0, [], [], []
    for target in factors:
        n_it, step = 0, target - done
        min_step = step / 2 ** max_halvings
        while done < target:
            nxt = min(done + step, target)
            u_new, k, ok, msg = sysm.newton(u, nxt * f_ref, tol, max_iter)
            n_it += k
            history.append((nxt, k, ok))
            if ok:
                u, done = u_new, nxt
                step *= 1.5
            else:
                step *= 0.5
                if step < min_step:
                    return _path(sysm, out_u, factors, its, False,
                                 f"Newton failed towards factor {target:g} at {nxt:g}: {msg}",
                                 done, history)
        out_u.append(u.copy())
        its.append(n_it)
        if until is not None and until(u[sysm.perm]):
            factors = factors[:len(out_u)]
            break
    return _path(sysm, out_u, factors, its, True, "", done, history)


def _path(sysm, out_u, factors, its, converged, failure, last, history) -> LoadPath:
    u = np.array([x[sysm.perm] for x in out_u]).reshape(len(out_u), sysm.ndof)
    return LoadPath(u=u, factors=factors[:len(out_u)], iterations=np.asarray(its, dtype=np.int64),
                    converged=converged, failure=failure, last_factor=float(last), history=history)
