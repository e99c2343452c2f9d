"""Ground-truth modal sound model of a virtual object (paper §7; for grading only).

1. Modes: the generalized eigenproblem K φ = ω² M φ of the object's P1 tet mesh
   (``fem.assemble_elasticity``), solved by ``scipy.sparse.linalg.eigsh`` in shift-invert
   mode near ω² = 0. ``boundary="fixtured"`` keeps ``obj.fixed_nodes`` clamped (the test
   station); ``"free"`` solves the free body and drops the 6 rigid-body modes. Mass
   normalised, φᵀ M φ = 1 (φ in 1/√kg). At most ``max_modes`` (default 60) modes up to
   ``f_max`` (20 kHz) are kept — the cap is for speed; real objects have hundreds, few
   of them perceptually relevant (FIELD-NOTES).
2. Decay: Rayleigh damping C = αM + βK gives d_n = α/2 + β ω_n²/2 (1/s).
3. Gains: an impulse J along the inward normal at surface point x_k excites the modal
   velocity q̇_n = J φ_n(x_k)·n_k. The radiated pressure uses a deliberately simple
   acoustic model (no boundary-element solve): radiated power
   W_n = ρ₀ c σ_n S ⟨v_n²⟩_S with the mode's mean-square normal surface velocity, the
   radiation efficiency of a compact source σ_n = (k_n R)²/(1 + (k_n R)²) (k_n = ω_n/c,
   R the object's bounding radius), observed omnidirectionally at r = 0.5 m:
   p_n = √(ρ₀ c W_n / (4π r²)). So a_nk = (φ_n(x_k)·n_k) · ρ₀ c √(σ_n S ⟨(φ_n·n)²⟩_S / (4π r²))
   in Pa/(N·s), signed by the mode shape; the pressure is taken in phase with Eq. 3
   (propagation delay and the radiation phase are ignored).
The mode shape at a MultiresMesh vertex is interpolated barycentrically at the vertex's
closest point on the true surface (trimesh.proximity), not at a tet node.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla
import trimesh

from ...geometry.model import MultiresMesh
from ...sound.model import ModalModel
from ..objects.virtual_object import VirtualObject
from .fem import assemble_elasticity

RHO_AIR = 1.2        # kg/m³
C_AIR = 343.0        # m/s
MIC_DISTANCE = 0.5   # m
_CACHE: dict = {}


def modal_analysis(obj: VirtualObject, *, f_max: float = 20000.0, max_modes: int = 60,
                   boundary: str = "fixtured") -> tuple[np.ndarray, np.ndarray]:
    """Natural frequencies (N,) Hz ascending and mass-normalised shapes (3Nn, N), 1/√kg.

    Raises
    ------
    ValueError
        On an unknown ``boundary`` (allowed "fixtured", "free") or max_modes < 1.
    """
    if boundary not in ("fixtured", "free"):
        raise ValueError(f"boundary={boundary!r}; allowed: 'fixtured', 'free'")
    if int(max_modes) < 1:
        raise ValueError(f"max_modes={max_modes!r}; must be ≥ 1")
    key = (id(obj), float(f_max), int(max_modes), boundary)
    if key in _CACHE and _CACHE[key][0] is obj:
        return _CACHE[key][1], _CACHE[key][2]
    sys = assemble_elasticity(obj)
    ndof = sys.K.shape[0]
    dofs = sys.free_dofs if boundary == "fixtured" else np.arange(ndof)
    K = sys.K[dofs][:, dofs].tocsc()
    M = sys.M[dofs][:, dofs].tocsc()
    n_rigid = 6 if boundary == "free" else 0
    k = min(int(max_modes) + n_rigid, len(dofs) - 2)
    # shift slightly below zero: K − σM is then positive definite even for the free body
    sigma = -(2 * np.pi * 1.0) ** 2
    v0 = np.ones(len(dofs)) + 1e-3 * np.arange(len(dofs)) / len(dofs)   # seeded: bit-identical runs
    lam, vec = spla.eigsh(K, k=k, M=M, sigma=sigma, which="LM", v0=v0)
    order = np.argsort(lam)
    lam, vec = lam[order][n_rigid:], vec[:, order][:, n_rigid:]
    # sign convention: each shape's largest component is positive
    big = np.argmax(np.abs(vec), axis=0)
    vec = vec * np.sign(vec[big, np.arange(vec.shape[1])])[None, :]
    f = np.sqrt(np.maximum(lam, 0.0)) / (2 * np.pi)
    keep = (f > 20.0) & (f <= f_max)
    phi = np.zeros((ndof, int(keep.sum())))
    phi[dofs] = vec[:, keep]
    _CACHE[key] = (obj, f[keep], phi)
    return f[keep], phi


def _surface_sampler(obj: VirtualObject, points: np.ndarray):
    """For points (P, 3): (P, 3) node ids, (P, 3) barycentric weights, (P, 3) outward normals."""
    tm = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    closest, _, tri = trimesh.proximity.closest_point(tm, points)
    corners = tm.vertices[tm.faces[tri]]
    bary = trimesh.triangles.points_to_barycentric(corners, closest)
    bary = np.clip(bary, 0.0, None)
    bary /= bary.sum(axis=1, keepdims=True)
    nodes = np.asarray(obj.surface_node)[tm.faces[tri]]
    return nodes, bary, tm.face_normals[tri]


def true_modal_model(obj: VirtualObject, mesh: MultiresMesh, vertex_ids, *, f_max: float = 20000.0,
                     max_modes: int = 60, boundary: str | None = None,
                     sample_rate: float = 44100.0) -> ModalModel:
    """The true {f, d, A} at the given MultiresMesh vertices (see the module docstring).

    Parameters
    ----------
    obj : VirtualObject; mesh : MultiresMesh; vertex_ids : (K,) int ids in ``mesh``
    boundary : "fixtured" (default when the object has fixed nodes) or "free"

    Returns
    -------
    ModalModel with gains (N, K) in Pa/(N·s), float32, diagnostics {"source": "fem-truth", ...}
    """
    ids = np.asarray(vertex_ids, dtype=np.int64).reshape(-1)
    if ids.size and (ids.min() < 0 or ids.max() >= len(mesh.vertices)):
        raise ValueError(f"vertex_ids out of range [0, {len(mesh.vertices)}): {ids.min()}…{ids.max()}")
    if boundary is None:
        boundary = "fixtured" if np.any(obj.fixed_nodes) else "free"
    f, phi = modal_analysis(obj, f_max=f_max, max_modes=max_modes, boundary=boundary)
    om = 2 * np.pi * f
    alpha, beta = obj.rayleigh
    d = alpha / 2.0 + beta * om ** 2 / 2.0
    U = phi.reshape(len(obj.tet_nodes), 3, phi.shape[1])          # (Nn, 3, N)
    # mean-square normal velocity over the true surface (per unit modal velocity)
    sv, sf = obj.surface_vertices, obj.surface_faces
    fn = np.cross(sv[sf[:, 1]] - sv[sf[:, 0]], sv[sf[:, 2]] - sv[sf[:, 0]])
    area = 0.5 * np.linalg.norm(fn, axis=1)
    nrm = fn / np.maximum(2 * area[:, None], 1e-300)
    un = np.einsum("fkcn,fc->fkn", U[np.asarray(obj.surface_node)[sf]], nrm).mean(axis=1)  # (F, N)
    S = area.sum()
    ms = (area[:, None] * un ** 2).sum(axis=0) / S
    R = 0.5 * np.linalg.norm(sv.max(axis=0) - sv.min(axis=0))
    kr = om / C_AIR * R
    sigma = kr ** 2 / (1 + kr ** 2)
    rad = RHO_AIR * C_AIR * np.sqrt(sigma * S * ms / (4 * np.pi * MIC_DISTANCE ** 2))
    nodes, bary, normals = _surface_sampler(obj, np.asarray(mesh.vertices, np.float64)[ids])
    shape_n = np.einsum("pj,pjcn,pc->pn", bary, U[nodes], normals)   # (K, N)
    gains = (shape_n * rad[None, :]).T
    return ModalModel(frequencies=f.astype(np.float32), decay_rates=d.astype(np.float32),
                      gains=gains.astype(np.float32), vertex_ids=ids.astype(np.uint32),
                      sample_rate=float(sample_rate),
                      diagnostics={"source": "fem-truth", "boundary": boundary,
                                   "n_modes": int(len(f)), "f_max": float(f_max),
                                   "max_modes": int(max_modes),
                                   "acoustics": "compact-source radiation efficiency, r=0.5 m, no BEM"})
