"""Models and probe paths for the contact-rendering benchmark (issue 4, "Rendering").

- ``tiger-L1``: the FEM truth Green's function of the virtual tiger at level 1 (cached on
  disk: computing it takes ~2 min).
- ``tiger-L2-synth``, ``tiger-L3-synth``: a synthetic but valid Green's function on the
  tiger's level-2 vertices (all free ones) and level-3 vertices (the 5,000 free ones nearest
  the probe path): U_ij = k(|x_i − x_j|) ⊗ I with the inverse multiquadric
  k(r) = α / sqrt(r² + h²) (symmetric positive definite in any dimension; decays like the
  Boussinesq 1/r), h the level's mean edge length, α set so k(0) matches the level-1 truth's
  median normal self-compliance scaled by h / h₁ (U ∝ vertex spacing under refinement).
  Contact costs depend on n and |S| only, not on where U came from.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from physcan.deformation.model import GreensFunction
from physcan.deformation.topology import support_vertices

CACHE = Path("/tmp/physcan_bench_cache")


def load_tiger(levels: int = 3):
    from physcan.facility.objects.registry import get_object
    from physcan.geometry.multires import build_multires
    obj = get_object("tiger")
    return obj, build_multires(obj.surface_vertices, obj.surface_faces, base_vertices=150, levels=levels)


def true_gf_cached(obj, mesh, level: int) -> GreensFunction:
    from physcan.facility.truth.elasticity import true_greens_function
    CACHE.mkdir(exist_ok=True)
    f = CACHE / f"tiger_gf_l{level}_{mesh.level_vertex_counts[level]}.npz"
    if f.exists():
        z = np.load(f)
        return GreensFunction(level=level, free_ids=z["free"], fixed_ids=z["fixed"],
                              vertex_areas=z["A"], U=z["U"], measured=z["m"], diagnostics={"source": "fem-truth"})
    gf = true_greens_function(obj, mesh, level)
    np.savez(f, free=gf.free_ids, fixed=gf.fixed_ids, A=gf.vertex_areas, U=gf.U, m=gf.measured)
    return gf


def mean_edge(mesh, level: int) -> float:
    v, f = mesh.level(level)
    return float(np.linalg.norm(v[f[:, 0]].astype(np.float64) - v[f[:, 1]], axis=1).mean())


def self_normal_compliance(gf: GreensFunction, mesh) -> float:
    """Median n_iᵀ U_ii n_i (m/Pa)."""
    n = len(gf.free_ids)
    N = mesh.vertex_normals(gf.level)[gf.free_ids.astype(np.int64)]
    U = np.asarray(gf.U, dtype=np.float64)
    blocks = np.stack([U[3 * i:3 * i + 3, 3 * i:3 * i + 3] for i in range(n)])
    return float(np.median(np.einsum("ic,icd,id->i", N, blocks, N)))


def synthetic_gf(mesh, level: int, k0: float, *, keep: int | None = None, near=None) -> GreensFunction:
    """Inverse-multiquadric kernel Green's function (see module docstring), float32."""
    v, _ = mesh.level(level)
    fixed = support_vertices(mesh, level)
    free = np.setdiff1d(np.arange(len(v)), fixed)
    if keep is not None and keep < len(free):
        d = np.linalg.norm(v[free].astype(np.float64) - near, axis=1)
        free = np.sort(free[np.argsort(d)[:keep]])
    fixed = np.setdiff1d(np.arange(len(v)), free)
    X = v[free].astype(np.float64)
    h = mean_edge(mesh, level)
    r2 = np.sum(X * X, 1)[:, None] + np.sum(X * X, 1)[None, :] - 2.0 * X @ X.T
    K = (k0 * h / np.sqrt(np.maximum(r2, 0.0) + h * h)).astype(np.float32)
    n = len(free)
    U = np.zeros((n, 3, n, 3), dtype=np.float32)
    for c in range(3):
        U[:, c, :, c] = K
    return GreensFunction(level=level, free_ids=free.astype(np.uint32), fixed_ids=fixed.astype(np.uint32),
                          vertex_areas=mesh.vertex_areas(level)[free].astype(np.float32),
                          U=U.reshape(3 * n, 3 * n), measured=np.full(n, 2, np.uint8),
                          diagnostics={"source": "synthetic-imq"})


def surface_path(mesh, level: int, steps: int, length: float, start=None, axis=(1.0, 0.0, 0.0)):
    """Surface points (T, 3) m and unit normals (T, 3) along a straight sweep of ``length`` m
    through the top of the object, projected to the level's surface (normals interpolated)."""
    v, f = mesh.level(level)
    v = v.astype(np.float64)
    if start is None:
        start = v[np.argmax(v[:, 2])]
    a = np.asarray(axis, dtype=np.float64)
    line = start + np.linspace(-0.5, 0.5, steps)[:, None] * length * a
    surf = trimesh.Trimesh(v, f, process=False)
    p, _, tri = trimesh.proximity.closest_point(surf, line)
    bary = np.clip(trimesh.triangles.points_to_barycentric(surf.triangles[tri], p), 0.0, None)
    bary /= bary.sum(1, keepdims=True)
    vn = mesh.vertex_normals(level).astype(np.float64)
    n = np.einsum("tk,tkc->tc", bary, vn[f[tri]])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return p, n


def probe_centres(p, n, radius: float, depth: float, presses: float = 5.0):
    """Sliding and pressing: the sphere's lowest point dips 0.75…1.25 × ``depth`` (m) below
    the surface, ``presses`` press cycles along the sweep."""
    T = len(p)
    d = depth * (1.0 + 0.25 * np.sin(2 * np.pi * presses * np.arange(T) / T))
    return p + (radius - d)[:, None] * n
