"""Capacitance-matrix contact rendering over the Green's function (James & Pai 1999, 2001).

A spherical probe of radius ``radius`` (the pressure mask: a contact patch of fixed physical
size, so the force does not depend on the mesh level and is smooth as the probe slides)
presses the free surface. Contact vertices S get frictionless normal constraints
n_iᵀ u_i = t_i (t_i < 0: the inward move that puts vertex i on the sphere); with normal
tractions p_i = λ_i n_i (Pa) the constrained system is the capacitance system
C λ = t, C_ij = n_iᵀ U_ij n_j, and every displacement is u = U_:S (n λ)_S. S changes by one
vertex at a time, with the inverse of C grown by a bordered (Sherman–Morrison–Woodbury,
``capacitance.py``) update and shrunk by the matching downdate, O(|S|²) each, never refactored.

The contract of ``physcan.realtime``: ``init_contact`` → ``ContactState``; ``contact_block``
(and its one-step form ``step_contact``) mutates the state's preallocated buffers only,
allocates no arrays and never raises; ``clear_contact`` lifts the probe off. The
force (N) is the reaction on the probe, −Σ A_i λ_i n_i. Pin BLAS to one thread around step
loops (FIELD-NOTES: two threads made the product 10× slower): ``run_haptic`` does.
A vertex the model has no response at (``measured == 0``: neither probed nor inferred, a
zero column) would let the probe through the surface (C_ii = 0). The contact there uses
the column of its **stand-in**, the nearest free vertex with a response
(``stand_in_of``; the fit names the same vertex in ``diagnostics["stand_in"]``), with the
two vertices' rows swapped, so the stand-in's self block becomes the vertex's own;
``ContactArrays.stand_in`` says which vertex each contact borrows from. The viewer's
``ContactSolver.ts`` applies the same rule.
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
class ContactArrays:
    """Read-only model arrays, float64. positions (n, 3) m and normals (n, 3) outward unit
    normals of the free vertices; areas (n,) m²; compliance (n, n) m/Pa, C_ij = n_iᵀ U_ij n_j
    (F-order) and compliance_rows its transpose (F-order: row i contiguous); response (3n, n)
    m/Pa, U_:j n_j, the displacement per unit normal traction (F-order); radius m the probe
    sphere; max_contacts the largest |S|; centroid (3,) m and probe_test (2n, 5) the probe
    geometry as one matrix about it (``_probe_test_matrix``); backend "numpy" or "c" and the
    loaded kernel; stand_in (n,) int64 the free vertex whose column a contact at i uses (i
    itself unless the model has no response there, ``stand_in_of``). (``radius`` may be
    changed between runs: it is read per step.)"""

    positions: np.ndarray
    normals: np.ndarray
    areas: np.ndarray
    compliance: np.ndarray
    compliance_rows: np.ndarray
    response: np.ndarray
    radius: float
    max_contacts: int
    centroid: np.ndarray
    probe_test: np.ndarray
    backend: str = "numpy"
    kernel: object = None
    stand_in: np.ndarray | None = None


@dataclass(eq=False)
class ContactLive:
    """The replayable state. active (max_contacts,) int64 free-vertex ids in contact (the
    first ``n_active``), in_active (n,) bool; inverse (max_contacts, max_contacts) C_SS⁻¹,
    grown and shrunk with S; traction (max_contacts,) λ Pa; force (3,) N on the probe;
    displacement (3n,) m; saturated (S reached max_contacts). Kept in step with S (derivable
    from it): active_compliance (n, smax) Cn[:, S], active_compliance_rows (n, smax)
    Cnᵀ[:, S], active_response (3n, smax) W[:, S] (F-order; the numpy step's contiguous
    copies, the C step reads the columns in place), active_force (smax, 3) −A_i n_i."""

    active: np.ndarray
    in_active: np.ndarray
    inverse: np.ndarray
    traction: np.ndarray
    force: np.ndarray
    displacement: np.ndarray
    active_compliance: np.ndarray
    active_compliance_rows: np.ndarray
    active_response: np.ndarray
    active_force: np.ndarray
    n_active: int = 0
    saturated: bool = False


@dataclass(eq=False)
class ContactScratch:
    """Work buffers: target (smax,) m t_S; probe (5,) [q − centroid, 1, R² − |q − centroid|²];
    geometry (2n,) probe_test @ probe; disc, root, line_near, line_far (n,) the normal lines'
    discriminant, its root and the interval [tlo, thi] where they meet the sphere; normal_move
    (n,) z = C λ; penetration (n,); excluded (n,) bool; gathered, w, y (smax,); outer (smax,
    smax); candidates (n,) int64 (the C step); kernel_view and probe_xyz (3,) the C step's
    view of these arrays (``kernel.py``) and its addresses."""

    target: np.ndarray
    probe: np.ndarray
    geometry: np.ndarray
    disc: np.ndarray
    root: np.ndarray
    line_near: np.ndarray
    line_far: np.ndarray
    normal_move: np.ndarray
    penetration: np.ndarray
    excluded: np.ndarray
    gathered: np.ndarray
    w: np.ndarray
    y: np.ndarray
    outer: np.ndarray
    candidates: np.ndarray
    kernel_view: object = None
    kernel_view_addr: int = 0
    probe_xyz: np.ndarray | None = None
    probe_xyz_addr: int = 0


@dataclass(eq=False)
class ContactState:
    """A contact renderer (``physcan.realtime``): model ``ContactArrays``, live
    ``ContactLive``, scratch ``ContactScratch``."""

    model: ContactArrays
    live: ContactLive
    scratch: ContactScratch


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
    stand_in = stand_in_of(np.asarray(gf.measured), X)
    for j in np.flatnonzero(stand_in != np.arange(n)):               # no response at j: borrow
        s = stand_in[j]
        W[:, j] = Ub[:, s, :] @ N[j]
        W[3 * j:3 * j + 3, j], W[3 * s:3 * s + 3, j] = W[3 * s:3 * s + 3, j].copy(), W[3 * j:3 * j + 3, j].copy()
    Cn = np.asfortranarray(np.einsum("icj,ic->ij", W.reshape(n, 3, n), N))
    smax = int(min(max_contacts, n))
    X0 = X.mean(axis=0)
    z = lambda *sh: np.zeros(sh)
    kern = load_kernel() if backend != "numpy" else None
    if backend == "c" and kern is None:
        raise ValueError('backend="c": the compiled contact kernel is unavailable (see the warning '
                         'or PHYSCAN_NO_KERNEL); use backend="auto" or "numpy"')
    model = ContactArrays(positions=X, normals=N, areas=np.ascontiguousarray(gf.vertex_areas, dtype=np.float64),
                          compliance=Cn, compliance_rows=np.asfortranarray(Cn.T), response=W,
                          radius=float(radius), max_contacts=smax, centroid=X0,
                          probe_test=_probe_test_matrix(X - X0, N),
                          backend="c" if kern is not None else "numpy", kernel=kern, stand_in=stand_in)
    live = ContactLive(active=np.zeros(smax, dtype=np.int64), in_active=np.zeros(n, dtype=bool),
                       inverse=z(smax, smax), traction=z(smax), force=z(3), displacement=z(3 * n),
                       active_compliance=np.zeros((n, smax), order="F"),
                       active_compliance_rows=np.zeros((n, smax), order="F"),
                       active_response=np.zeros((3 * n, smax), order="F"), active_force=z(smax, 3))
    scratch = ContactScratch(target=z(smax), probe=z(5), geometry=z(2 * n), disc=z(n), root=z(n),
                             line_near=z(n), line_far=z(n), normal_move=z(n), penetration=z(n),
                             excluded=np.zeros(n, dtype=bool), gathered=z(smax), w=z(smax), y=z(smax),
                             outer=z(smax, smax), candidates=np.zeros(n, dtype=np.int64))
    st = ContactState(model=model, live=live, scratch=scratch)
    if kern is not None:
        scratch.kernel_view, scratch.probe_xyz = kernel_context(st)
        scratch.kernel_view_addr = ctypes.addressof(scratch.kernel_view)
        scratch.probe_xyz_addr = scratch.probe_xyz.ctypes.data
    return st


def stand_in_of(measured: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """(n,) int64: for each free vertex, itself where ``measured`` (n,) > 0, else the nearest
    (Euclidean, ``positions`` (n, 3) m; the lowest index on a tie) vertex with measured > 0;
    itself when no vertex has a response. The rule ``ContactSolver.ts`` repeats."""
    measured = np.asarray(measured)
    out = np.arange(len(measured), dtype=np.int64)
    have, miss = np.flatnonzero(measured > 0), np.flatnonzero(measured == 0)
    if len(have) and len(miss):
        X = np.asarray(positions, dtype=np.float64)
        d = ((X[miss, None, :] - X[None, have, :]) ** 2).sum(-1)
        out[miss] = have[np.argmin(d, axis=1)]
    return out


def clear_contact(st: ContactState) -> None:
    """Back to the state ``init_contact`` gave: nothing in contact, zero force and
    displacement (fills the live arrays; allocates nothing)."""
    lv = st.live
    for a in (lv.active, lv.in_active, lv.inverse, lv.traction, lv.force, lv.displacement, lv.active_compliance,
              lv.active_compliance_rows, lv.active_response, lv.active_force):
        a.fill(0)
    lv.n_active, lv.saturated = 0, False


def _probe_test_matrix(Xr: np.ndarray, N: np.ndarray) -> np.ndarray:
    """probe_test (2n, 5) with probe_test @ [q, 1, R² − |q|²] = [R² − |X_i − q|², −(X_i − q)·n_i] (q, X_i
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
    """One haptic step: probe centre (3,) m → force (3,) N on the probe (``st.live.force``).

    Updates the active set by at most ``max_changes`` single-vertex changes, solves
    C λ = t with the maintained inverse, and (if ``displacement``) writes u = U_:S p_S into
    ``st.live.displacement`` (3n,) m. Allocation-free; never raises (a full S sets
    ``st.live.saturated``).

    Vertex i's normal line X_i + t n_i meets the sphere for t in [tlo, thi] when
    disc = b² − |X_i − q|² + R² > 0, b = (X_i − q)·n_i; it penetrates once its normal
    displacement z_i = (C λ)_i passes tlo (and not thi). The Python call count per step is
    what costs at small |S|, so the geometry is one product with ``probe_test`` and the tests
    are a handful of whole-array operations. With the "c" backend the whole step runs in
    ``_contact_kernel.c`` (it reads the active columns in place, so the live copies
    ``active_compliance``, ``active_compliance_rows``, ``active_response`` stay unused).
    """
    m, lv, sc = st.model, st.live, st.scratch
    if m.kernel is not None:
        return kernel_step(st, probe_position, displacement, max_changes)
    q5, g, n = sc.probe, sc.geometry, len(sc.disc)
    np.subtract(probe_position, m.centroid, out=q5[:3])
    q5[3] = 1.0
    q5[4] = m.radius * m.radius - float(np.dot(q5[:3], q5[:3]))
    np.dot(m.probe_test, q5, out=g)
    e, mb = g[:n], g[n:]                     # R² − |X − q|², −b
    disc, sq, tlo, thi, z, pen, mask = (sc.disc, sc.root, sc.line_near, sc.line_far, sc.normal_move,
                                        sc.penetration, sc.excluded)
    S, Cinv, lam_all, target, Gn = lv.active, lv.inverse, lv.traction, sc.target, lv.active_compliance
    np.multiply(mb, mb, out=disc)
    disc += e
    np.maximum(disc, 0.0, out=sq)
    np.sqrt(sq, out=sq)
    np.subtract(mb, sq, out=tlo)
    np.add(mb, sq, out=thi)
    eps = 1e-9 * m.radius
    fresh = False                           # λ solved for the current S
    for _ in range(max_changes):
        s = lv.n_active
        if s:
            lam = lam_all[:s]
            np.take(disc, S[:s], out=sc.gathered[:s], mode="clip")
            k = int(sc.gathered[:s].argmin())
            if sc.gathered[k] <= 0.0:         # its normal line misses the sphere: released
                remove_contact(st, k)
                fresh = False
                continue
            np.take(tlo, S[:s], out=target[:s], mode="clip")
            np.dot(Cinv[:s, :s], target[:s], out=lam)
            fresh = True
            k = int(lam.argmax())
            if lam[k] > 0.0:
                remove_contact(st, k)
                fresh = False
                continue
            np.dot(Gn[:, :s], lam, out=z)
            np.subtract(z, tlo, out=pen)
            np.greater_equal(z, thi, out=mask)
        else:
            np.negative(tlo, out=pen)
            np.less_equal(thi, 0.0, out=mask)
        # penetration of the deformed (normal-moved) vertices not yet constrained; where
        # disc ≤ 0 (sq = 0) pen is ≤ 0 already, below eps
        np.copyto(pen, 0.0, where=mask)
        if s:
            np.put(pen, S[:s], 0.0, mode="clip")
        i = int(pen.argmax())
        if pen[i] <= eps or lv.saturated:
            break
        add_contact(st, i)
        fresh = False
    s = lv.n_active
    if s:
        if not fresh:
            np.take(tlo, S[:s], out=target[:s], mode="clip")
            np.dot(Cinv[:s, :s], target[:s], out=lam_all[:s])
        np.dot(lam_all[:s], lv.active_force[:s], out=lv.force)
    else:
        lv.force[:] = 0.0
    if displacement:
        if s:
            np.dot(lv.active_response[:, :s], lam_all[:s], out=lv.displacement)
        else:
            lv.displacement[:] = 0.0
    return lv.force


def contact_block(st: ContactState, probe_positions, out: np.ndarray, *, displacement: bool = True,
                  max_changes: int = 8) -> np.ndarray:
    """Forces (B, 3) N on the probe into ``out`` (overwritten; returned) along probe centres
    ``probe_positions`` (B, 3) m; with ``displacement`` the global displacement
    ``st.live.displacement`` is refreshed once, at the block's last step (the display rate).
    Equal to B calls of ``step_contact``, however the steps are blocked."""
    B = len(out)
    for t in range(B):
        out[t] = step_contact(st, probe_positions[t], displacement=displacement and t == B - 1,
                              max_changes=max_changes)
    return out


def run_haptic(st: ContactState, positions: np.ndarray, *, displacement_every: int = 16) -> np.ndarray:
    """Forces (T, 3) N along a probe path (T, 3) m, BLAS pinned to one thread; the global
    displacement ``st.live.displacement`` is refreshed every ``displacement_every`` steps
    (display rate, at the last step of each ``contact_block``)."""
    P = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    out = np.zeros((len(P), 3))
    with threadpool_limits(limits=1, user_api="blas"):
        for s in range(0, len(P), displacement_every):
            contact_block(st, P[s:s + displacement_every], out[s:s + displacement_every])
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
