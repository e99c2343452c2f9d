"""Base-mesh simplification: a watertight, manifold level-0 mesh (paper §4).

The paper simplifies the raw scan mesh with QSlim (Garland & Heckbert, SIGGRAPH 1997).
Here the same quadric-error edge collapse comes from ``fast-simplification`` (MIT; the
Fast-Quadric-Mesh-Simplification library). It keeps a closed mesh closed but can break a
messy one — and a thin part (a statue's arm) collapses into duplicated faces and pinched
vertices, because it checks no link condition — so the input is first cleaned (duplicate vertices merged, degenerate and
duplicate faces dropped, optionally only the largest connected piece kept and small holes
filled — the paper closes large holes by hand), and every result is checked: watertight
and winding-consistent (trimesh) and an oriented 2-manifold (manifold3d). Failing
results are retried with other aggressiveness settings and nearby targets; where none is
valid, libigl's QSlim decimation (``gpytoolbox.decimate``, method "qslim"; MPL-2.0) is used,
which collapses an edge only where the link condition holds (Dey et al., "Topology
preserving edge contraction", 1999), so the result keeps the manifold and its genus by
construction (CGAL's ``man`` statue: every fast-simplification result at 150–1,200 vertices
was pinched; QSlim's is a closed manifold of genus 0 at 1.6 % Hausdorff of the diagonal).
fast-simplification stays first because it is what every stored golden was made with.
"""
from __future__ import annotations

import fast_simplification
import manifold3d
import numpy as np
import trimesh

from physcan.geometry.fans import has_non_manifold_vertex
from physcan.geometry.subdivide import unique_edges

#: A result with more vertices than this times the target is refused (the retries ask for
#: up to 1.6× the target).
MAX_COUNT_RATIO = 1.7

# Tried in order until one result is a valid closed manifold: (agg, target scale).
_ATTEMPTS = tuple((agg, s) for s in (1.0, 1.15, 0.87, 1.33, 0.75, 1.6) for agg in (7.0, 5.0, 9.0, 3.0))


def simplify_surface(
    vertices: np.ndarray,
    faces: np.ndarray,
    target_vertices: int = 150,
    keep_largest: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Quadric-error simplification to a watertight, manifold mesh of about ``target_vertices``.

    Parameters
    ----------
    vertices : (V, 3) float, m
        Reference surface (a true surface, or a raw scan mesh).
    faces : (F, 3) int
        Its triangles, counter-clockwise seen from outside.
    target_vertices : int
        Wanted vertex count (≥ 8); the result is within a few percent of it unless a
        retry needed another target (never above ``MAX_COUNT_RATIO`` times it), or QSlim
        stopped early to keep the topology, or the input has fewer vertices.
    keep_largest : bool
        Keep only the largest connected component (drops stray polygons of a raw scan).

    Returns
    -------
    vertices : (V0, 3) float64, m
    faces : (F0, 3) int64
        A closed, oriented 2-manifold with outward (positive-volume) orientation. Its
        genus equals the cleaned input's when the input is closed.

    Raises
    ------
    ValueError
        On bad shapes or ``target_vertices`` < 8, or if the cleaned input is not closed
        or no attempt gives a watertight manifold (the message lists what was tried).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) < 4:
        raise ValueError(f"vertices must have shape (V ≥ 4, 3); got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) < 4:
        raise ValueError(f"faces must have shape (F ≥ 4, 3); got {f.shape}")
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError(f"faces index vertices in [{f.min()}, {f.max()}]; allowed: [0, {len(v)})")
    if int(target_vertices) < 8:
        raise ValueError(f"target_vertices must be ≥ 8; got {target_vertices!r}")

    mesh = clean_surface(v, f, keep_largest=keep_largest)
    if not is_closed_manifold(mesh.vertices, mesh.faces):
        raise ValueError(
            "the reference surface is not a closed manifold even after merging vertices, "
            f"keeping the largest piece and filling small holes ({len(mesh.vertices)} vertices, "
            f"{len(mesh.faces)} faces); close its large holes first (paper §4 closes the "
            "unimaged underside by hand)"
        )
    euler = int(mesh.euler_number)
    if len(mesh.vertices) <= target_vertices:
        return _oriented(mesh.vertices, mesh.faces)
    # fast-simplification's collapse thresholds are absolute: work in a unit-size frame
    centre = 0.5 * (mesh.vertices.min(axis=0) + mesh.vertices.max(axis=0))
    size = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    unit_v = (mesh.vertices - centre) / size
    tried = []
    for agg, scale in _ATTEMPTS:
        # closed mesh: F = 2 V − 2 χ
        target_faces = int(round(2 * scale * target_vertices - 2 * euler))
        if target_faces >= len(mesh.faces):
            continue
        sv, sf = fast_simplification.simplify(
            unit_v, mesh.faces, target_count=max(target_faces, 8), agg=agg
        )
        sv, sf = _drop_unused(sv, sf)
        # a collapse that stalls far above the target is no base mesh either (CGAL's armadillo
        # at agg=3: 478 vertices for 150, which tripled every modality's cost)
        ok = (len(sv) <= MAX_COUNT_RATIO * target_vertices and is_closed_manifold(sv, sf)
              and len(sv) - _edge_count(sf) + len(sf) == euler)
        tried.append(f"agg={agg:g} target={target_faces} faces → {len(sv)} vertices, valid={ok}")
        if ok:
            return _oriented(sv * size + centre, sf)
    sv, sf = decimate_keeping_topology(unit_v, mesh.faces, 2 * target_vertices - 2 * euler)
    ok = is_closed_manifold(sv, sf) and len(sv) - _edge_count(sf) + len(sf) == euler
    tried.append(f"libigl qslim → {len(sv)} vertices, valid={ok}")
    if ok:
        return _oriented(sv * size + centre, sf)
    raise ValueError(
        "neither fast-simplification nor libigl's QSlim gave a watertight manifold of the "
        "reference's genus; tried: " + "; ".join(tried)
    )


def decimate_keeping_topology(vertices: np.ndarray, faces: np.ndarray,
                              target_faces: int) -> tuple[np.ndarray, np.ndarray]:
    """Quadric edge collapse of a closed manifold (V, 3) / (F, 3) to about ``target_faces``
    faces that collapses only edges satisfying the link condition, so the result is a
    manifold of the input's genus (libigl's ``qslim`` through ``gpytoolbox.decimate``; it
    stops early rather than break the topology). Vertices (V', 3) float64, faces (F', 3) int64."""
    import gpytoolbox
    u, g, _, _ = gpytoolbox.decimate(np.asarray(vertices, dtype=np.float64),
                                     np.asarray(faces, dtype=np.int32),
                                     num_faces=max(int(target_faces), 8), method="qslim")
    return _drop_unused(u, g)


def clean_surface(vertices: np.ndarray, faces: np.ndarray, keep_largest: bool = True) -> trimesh.Trimesh:
    """Merge duplicate vertices, drop degenerate/duplicate faces, keep the largest piece, fill small holes."""
    mesh = trimesh.Trimesh(vertices, faces, process=True, validate=True)
    if keep_largest and len(mesh.faces):
        parts = mesh.split(only_watertight=False)
        if len(parts) > 1:
            mesh = max(parts, key=lambda m: len(m.faces))
    if not mesh.is_watertight:
        trimesh.repair.fill_holes(mesh)
    trimesh.repair.fix_normals(mesh)
    return mesh


def is_closed_manifold(vertices: np.ndarray, faces: np.ndarray) -> bool:
    """True for a watertight, winding-consistent oriented 2-manifold (trimesh and manifold3d
    agree, and one fan of faces around every vertex, which neither checks: ``geometry.fans``)."""
    if len(faces) == 0 or has_non_manifold_vertex(faces):
        return False
    tm = trimesh.Trimesh(vertices, faces, process=False, validate=False)
    if not (tm.is_watertight and tm.is_winding_consistent):
        return False
    return as_manifold(vertices, faces).status() == manifold3d.Error.NoError


def as_manifold(vertices: np.ndarray, faces: np.ndarray) -> manifold3d.Manifold:
    """manifold3d's solid of (V, 3) m vertices (as float32, its precision) and (F, 3) faces;
    check ``.status()`` (``manifold3d.Error.NoError`` for a closed oriented manifold)."""
    return manifold3d.Manifold(manifold3d.Mesh(
        vert_properties=np.ascontiguousarray(vertices, dtype=np.float32),
        tri_verts=np.ascontiguousarray(faces, dtype=np.uint32)))


def _edge_count(faces: np.ndarray) -> int:
    return len(unique_edges(faces)[0])


def _drop_unused(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    f = np.asarray(f, dtype=np.int64)
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])]
    used = np.unique(f)
    remap = np.full(len(v), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return np.asarray(v, dtype=np.float64)[used], remap[f]


def _oriented(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    v = np.asarray(v, dtype=np.float64)
    f = np.asarray(f, dtype=np.int64)
    if trimesh.Trimesh(v, f, process=False, validate=False).volume < 0:
        f = f[:, ::-1].copy()
    return v, f
