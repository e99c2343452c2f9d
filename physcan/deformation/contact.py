"""Capacitance-matrix contact rendering over the Green's function (James & Pai 1999, 2001).

A spherical probe of radius ``radius`` (the pressure mask: a contact patch of fixed physical
size, so the force does not depend on the mesh level and is smooth as the probe slides)
presses the free surface. Contact vertices S get frictionless normal constraints
n_iᵀ u_i = t_i (t_i < 0: the inward move that puts vertex i on the sphere); with normal
tractions p_i = λ_i n_i (Pa) the constrained system is the capacitance system
C λ = t, C_ij = n_iᵀ U_ij n_j, and every displacement is u = U_:S (n λ)_S. S changes by one
vertex at a time, with the inverse of C grown by a bordered (Sherman–Morrison–Woodbury,
``capacitance.py``) update and shrunk by the matching downdate, O(|S|²) each, never refactored.

State/step contract (JAX-MD style): ``init_contact`` → ``ContactState``; ``step_contact``
mutates the state's preallocated buffers only, allocates no arrays and never raises. The
force (N) is the reaction on the probe, −Σ A_i λ_i n_i. Pin BLAS to one thread around step
loops (FIELD-NOTES: two threads made the product 10× slower): ``run_haptic`` does.
Limits: linear elastostatics, valid for displacements under ~15 % of the diameter (§5).
"""
from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from ..geometry.model import MultiresMesh
from .capacitance import add_contact, remove_contact
from .kernel import kernel_context, kernel_step, load_kernel
from .model import GreensFunction

BACKENDS = ("auto", "c", "numpy")


@dataclass(eq=False)
class ContactState:
    """Model (read-only): X (n, 3) m, N (n, 3) outward unit normals, A (n,) m², Cn (n, n) m/Pa
    normal compliance (F-order), W (3n, n) m/Pa responses to unit normal traction (F-order),
    radius m, smax, P5 (2n, 5) the geometry of the probe test as one matrix (see
    ``step_contact``), X0 (3,) m the centroid it is taken about. Dynamic: S (smax,) int64 active ids (first ``s``), Cinv (smax, smax),
    lam (smax,) Pa, target (smax,) m, force (3,) N, u (3n,) m, plus scratch buffers."""

    X: np.ndarray
    N: np.ndarray
    A: np.ndarray
    Cn: np.ndarray
    CnR: np.ndarray
    W: np.ndarray
    radius: float
    smax: int
    S: np.ndarray
    s: int
    Cinv: np.ndarray
    lam: np.ndarray
    target: np.ndarray
    force: np.ndarray
    u: np.ndarray
    Gn: np.ndarray                  # Gn, GnR, Gu: contiguous copies of the active columns of
    GnR: np.ndarray                 # Cn, CnR, W for the numpy path; the C step reads those
    Gu: np.ndarray                  # columns in place and leaves these untouched
    Xc: np.ndarray
    Nc: np.ndarray
    D: np.ndarray
    tmp: np.ndarray
    r2: np.ndarray
    b: np.ndarray
    disc: np.ndarray
    tlo: np.ndarray
    thi: np.ndarray
    z: np.ndarray
    pen: np.ndarray
    w: np.ndarray
    y: np.ndarray
    outer: np.ndarray
    in_S: np.ndarray
    mask: np.ndarray
    col_n: np.ndarray
    col_3n: np.ndarray
    row: np.ndarray
    P5: np.ndarray
    q5: np.ndarray
    g: np.ndarray
    X0: np.ndarray
    NAS: np.ndarray
    cand: np.ndarray                # (n,) int64 scratch: the C step's candidate vertices
    saturated: bool = False
    backend: str = "numpy"          # "c": step_contact runs kernel.py's compiled step
    kern: object = None
    ctx: object = None              # the kernel's view of the arrays above (keeps them alive)
    ctx_addr: int = 0
    probe: np.ndarray | None = None
    probe_addr: int = 0


def init_contact(gf: GreensFunction, mesh: MultiresMesh, *, radius: float | None = None,
                 max_contacts: int = 64, backend: str = "auto") -> ContactState:
    """A contact state for ``gf`` on ``mesh`` with nothing touching.

    Parameters
    ----------
    radius : m, probe sphere (pressure mask) radius; default 1.5 × the level's mean edge
    max_contacts : preallocated largest |S|
    backend : "c" the compiled step (``kernel.py``; same active sets and forces as numpy to
        rounding), "numpy" the reference, "auto" (default) c if it can be built, else numpy

    Raises
    ------
    ValueError
        On a non-finite U, a non-positive radius or max_contacts < 1, a gf level not in mesh,
        an unknown backend, or backend="c" without a usable compiled kernel.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend={backend!r}; allowed: {', '.join(BACKENDS)}")
    if not 0 <= gf.level < mesh.levels:
        raise ValueError(f"gf.level={gf.level}; the mesh has levels 0…{mesh.levels - 1}")
    U = np.asarray(gf.U, dtype=np.float64)
    if not np.all(np.isfinite(U)):
        raise ValueError("gf.U has NaN/inf entries; fill the model before rendering")
    free = np.asarray(gf.free_ids, dtype=np.int64)
    v, f = mesh.level(gf.level)
    X = np.ascontiguousarray(v[free], dtype=np.float64)
    N = np.ascontiguousarray(mesh.vertex_normals(gf.level)[free])
    n = len(free)
    if radius is None:
        e = np.linalg.norm(v[f[:, 0]].astype(np.float64) - v[f[:, 1]], axis=1)
        radius = 1.5 * float(e.mean())
    if not radius > 0:
        raise ValueError(f"radius={radius!r} m; must be > 0")
    if not isinstance(max_contacts, (int, np.integer)) or max_contacts < 1:
        raise ValueError(f"max_contacts={max_contacts!r}; allowed: an int ≥ 1")
    Ub = U.reshape(3 * n, n, 3)
    W = np.asfortranarray(np.einsum("rjc,jc->rj", Ub, N))            # U_:j n_j
    Cn = np.asfortranarray(np.einsum("icj,ic->ij", W.reshape(n, 3, n), N))
    smax = int(min(max_contacts, n))
    X0 = X.mean(axis=0)
    z = lambda *sh: np.zeros(sh)
    kern = load_kernel() if backend != "numpy" else None
    if backend == "c" and kern is None:
        raise ValueError('backend="c": the compiled contact kernel is unavailable (see the warning '
                         'or PHYSCAN_NO_KERNEL); use backend="auto" or "numpy"')
    st = ContactState(X=X, N=N, A=np.ascontiguousarray(gf.vertex_areas, dtype=np.float64), Cn=Cn,
                      CnR=np.asfortranarray(Cn.T), W=W,
                      radius=float(radius), smax=smax, S=np.zeros(smax, dtype=np.int64), s=0,
                      Cinv=z(smax, smax), lam=z(smax), target=z(smax), force=z(3), u=z(3 * n),
                      Gn=np.zeros((n, smax), order="F"), GnR=np.zeros((n, smax), order="F"), Gu=np.zeros((3 * n, smax), order="F"),
                      Xc=np.ascontiguousarray(X.T), Nc=np.ascontiguousarray(N.T),
                      D=z(3, n), tmp=z(n), r2=z(n), b=z(n), disc=z(n), tlo=z(n), thi=z(n),
                      z=z(n), pen=z(n), w=z(smax), y=z(smax), outer=z(smax, smax),
                      in_S=np.zeros(n, dtype=bool), mask=np.zeros(n, dtype=bool),
                      col_n=z(n), col_3n=z(3 * n), row=z(smax),
                      P5=_probe_test_matrix(X - X0, N), q5=z(5), g=z(2 * n), X0=X0, NAS=z(smax, 3),
                      cand=np.zeros(n, dtype=np.int64))
    if kern is not None:
        st.ctx, st.probe = kernel_context(st)
        st.backend, st.kern = "c", kern
        st.ctx_addr, st.probe_addr = ctypes.addressof(st.ctx), st.probe.ctypes.data
    return st


def _probe_test_matrix(Xr: np.ndarray, N: np.ndarray) -> np.ndarray:
    """P5 (2n, 5) with P5 @ [q, 1, R² − |q|²] = [R² − |X_i − q|², −(X_i − q)·n_i] (q, X_i
    about the centroid, which keeps the cancellation in |X_i − q|² small): the whole
    probe-geometry test in one matrix-vector product."""
    n = len(Xr)
    P = np.zeros((2 * n, 5))
    P[:n, :3] = 2.0 * Xr
    P[:n, 3] = -np.einsum("ij,ij->i", Xr, Xr)
    P[:n, 4] = 1.0
    P[n:, :3] = N
    P[n:, 3] = -np.einsum("ij,ij->i", Xr, N)
    return P


def step_contact(st: ContactState, probe_position, *, displacement: bool = True,
                 max_changes: int = 8) -> np.ndarray:
    """One haptic step: probe centre (3,) m → force (3,) N on the probe (``st.force``).

    Updates the active set by at most ``max_changes`` single-vertex changes, solves
    C λ = t with the maintained inverse, and (if ``displacement``) writes u = U_:S p_S into
    ``st.u`` (3n,) m. Allocation-free; never raises (a full S sets ``st.saturated``).

    Vertex i's normal line X_i + t n_i meets the sphere for t in [tlo, thi] when
    disc = b² − |X_i − q|² + R² > 0, b = (X_i − q)·n_i; it penetrates once its normal
    displacement z_i = (C λ)_i passes tlo (and not thi). The Python call count per step is
    what costs at small |S|, so the geometry is one product with ``st.P5`` and the tests
    are a handful of whole-array operations. With ``st.backend == "c"`` the whole step runs
    in ``_contact_kernel.c`` (scratch ``st.mask``, ``st.g``, ``st.q5`` and the column copies
    ``st.Gn``, ``st.GnR``, ``st.Gu`` then stay unused).
    """
    if st.backend == "c":
        return kernel_step(st, probe_position, displacement, max_changes)
    q5, g, n = st.q5, st.g, len(st.tmp)
    np.subtract(probe_position, st.X0, out=q5[:3])
    q5[3] = 1.0
    q5[4] = st.radius * st.radius - float(np.dot(q5[:3], q5[:3]))
    np.dot(st.P5, q5, out=g)
    e, mb = g[:n], g[n:]                     # R² − |X − q|², −b
    disc, sq, tlo, thi, z, pen, mask = st.disc, st.tmp, st.tlo, st.thi, st.z, st.pen, st.mask
    np.multiply(mb, mb, out=disc)
    disc += e
    np.maximum(disc, 0.0, out=sq)
    np.sqrt(sq, out=sq)
    np.subtract(mb, sq, out=tlo)
    np.add(mb, sq, out=thi)
    eps = 1e-9 * st.radius
    fresh = False                           # λ solved for the current S
    for _ in range(max_changes):
        s = st.s
        if s:
            lam = st.lam[:s]
            np.take(disc, st.S[:s], out=st.row[:s], mode="clip")
            k = int(st.row[:s].argmin())
            if st.row[k] <= 0.0:              # its normal line misses the sphere: released
                remove_contact(st, k)
                fresh = False
                continue
            np.take(tlo, st.S[:s], out=st.target[:s], mode="clip")
            np.dot(st.Cinv[:s, :s], st.target[:s], out=lam)
            fresh = True
            k = int(lam.argmax())
            if lam[k] > 0.0:
                remove_contact(st, k)
                fresh = False
                continue
            np.dot(st.Gn[:, :s], lam, out=z)
            np.subtract(z, tlo, out=pen)
            np.greater_equal(z, thi, out=mask)
        else:
            np.negative(tlo, out=pen)
            np.less_equal(thi, 0.0, out=mask)
        # penetration of the deformed (normal-moved) vertices not yet constrained; where
        # disc ≤ 0 (sq = 0) pen is ≤ 0 already, below eps
        np.copyto(pen, 0.0, where=mask)
        if s:
            np.put(pen, st.S[:s], 0.0, mode="clip")
        i = int(pen.argmax())
        if pen[i] <= eps or st.saturated:
            break
        add_contact(st, i)
        fresh = False
    s = st.s
    if s:
        if not fresh:
            np.take(tlo, st.S[:s], out=st.target[:s], mode="clip")
            np.dot(st.Cinv[:s, :s], st.target[:s], out=st.lam[:s])
        np.dot(st.lam[:s], st.NAS[:s], out=st.force)
    else:
        st.force[:] = 0.0
    if displacement:
        if s:
            np.dot(st.Gu[:, :s], st.lam[:s], out=st.u)
        else:
            st.u[:] = 0.0
    return st.force


def run_haptic(st: ContactState, positions: np.ndarray, *, displacement_every: int = 16) -> np.ndarray:
    """Forces (T, 3) N along a probe path (T, 3) m, BLAS pinned to one thread; the global
    displacement ``st.u`` is refreshed every ``displacement_every`` steps (display rate)."""
    P = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    out = np.zeros((len(P), 3))
    with threadpool_limits(limits=1, user_api="blas"):
        for t in range(len(P)):
            out[t] = step_contact(st, P[t], displacement=(t % displacement_every == 0))
    return out


def solve_contact_direct(gf: GreensFunction, mesh: MultiresMesh, active: np.ndarray,
                         targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Reference: λ (|S|,) Pa and u (3n,) m from a fresh dense solve of C_SS λ = t."""
    N = mesh.vertex_normals(gf.level)[np.asarray(gf.free_ids, dtype=np.int64)]
    U = np.asarray(gf.U, dtype=np.float64)
    S = np.asarray(active, dtype=np.int64)
    cols = U[:, (3 * S[:, None] + np.arange(3)).ravel()].reshape(len(U), len(S), 3)
    Wn = np.einsum("rsc,sc->rs", cols, N[S])
    C = np.einsum("scq,sc->sq", Wn[(3 * S[:, None] + np.arange(3)).ravel()].reshape(len(S), 3, len(S)), N[S])
    lam = np.linalg.solve(C, np.asarray(targets, dtype=np.float64))
    return lam, Wn @ lam
