"""Tetrahedral volume meshes of watertight surfaces, for the FEM truth.

Hand-written. Of the options on PyPI, the ``tetgen`` wheel is MIT but bundles AGPL-3
TetGen and gmsh is GPL. ``pytetwild`` (fTetWild, MPL-2.0; its wheel bundles LGPL GMP) was
measured against this module on the truth surface of CGAL's hand scan at 20 cm (1,197
vertices; one thread, load average ~10, issue 17):

=====================  ==============  =========================
                       this module     pytetwild 0.4.2 (edge h)
=====================  ==============  =========================
nodes / tets           3,868 / 19,959  5,054 / 23,134
min dihedral           0.23°           10.6°
1st-percentile dihed.  6.4°            26.1°
wall time              17.5 s          133 s
surface                the input's     within 0.058 % of the bbox diagonal
lowest free mode       1,573 Hz        1,501 Hz (−4.6 %; −3 to −5 % for the 8 lowest)
=====================  ==============  =========================

Both are conforming linear-tet FEM, whose frequencies are upper bounds, so fTetWild's
lower ones are the nearer (with 30 % more nodes). It is not adopted yet because (1) the
0.4.1 and 0.4.2 wheels import pyvista (and so VTK, ~150 MB) on ``import pytetwild`` though
it is declared optional; (2) fTetWild does not keep the input's vertices, so the truth
surface would have to become the tet mesh's boundary (``surface_node`` is the identity
today: the demo objects' goldens would move); (3) it took 7.6× the time. With (1) fixed
upstream, a user mesh could take it (its truth surface replaced by the tet boundary).

Method (a Delaunay approach that relies on the surface being dense enough rather than on
constrained boundary recovery; Cheng, Dey & Shewchuk, *Delaunay Mesh Generation*, ch. 13):

1. points = the surface vertices plus a body-centred cubic lattice of spacing ``h``
   (``max_edge``, default the surface's mean edge length), keeping lattice points more than
   ``0.5 h`` inside the surface;
2. ``scipy.spatial.Delaunay`` of all points;
3. a tet is kept if it lies inside: where one of its faces is an input surface face, by the
   side of that face its fourth node lies on (exact for recovered faces); otherwise by ray
   parity of its centroid;
4. near-flat tets whose four nodes are all on the surface are toggled in or out where that
   makes more of the tet mesh's boundary coincide with the input surface, and remaining
   degenerate tets (volume below ``1e-6 h³``) are dropped.

Limits: the boundary coincides with the input only where the surface triangles are
Delaunay-like (no very obtuse triangles) and the sampling is finer than the local
thickness of the body (a wall 5 mm thick wants surface edges of ≲ 5 mm). The fraction of
input faces recovered is reported in ``TetQuality``: 100 % on an icosphere, 98.3 % on the
pot, 84 % on the decimated marching-cubes tiger (its missing faces are re-triangulated by
the tet boundary over the same vertices; volume still within 0.01 %).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.spatial import Delaunay, cKDTree

from ...geometry.measure import enclosed_volume

_OUT_FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def tet_volumes(nodes: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Signed volumes (Nt,) m³ of tets (Nt, 4) over nodes (Nn, 3) m; > 0 is positive orientation."""
    p = nodes[tets]
    return np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]),
                     p[:, 3] - p[:, 0]) / 6.0


def orient_tets(nodes: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Tets (Nt, 4) int64 with the last two nodes swapped where the volume was negative."""
    tets = np.asarray(tets, dtype=np.int64).copy()
    neg = tet_volumes(nodes, tets) < 0
    tets[neg, 2], tets[neg, 3] = tets[neg, 3].copy(), tets[neg, 2].copy()
    return tets


def boundary_faces(tets: np.ndarray) -> np.ndarray:
    """Faces (F, 3) int64 that belong to exactly one tet, outward for positively oriented tets."""
    faces = np.asarray(tets, dtype=np.int64)[:, _OUT_FACES].reshape(-1, 3)
    key = np.sort(faces, axis=1)
    _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    return faces[cnt[inv.ravel()] == 1]


def min_dihedral_deg(nodes: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Smallest dihedral angle (Nt,) in degrees of each tet."""
    p = nodes[tets]
    # outward face normals; the dihedral at an edge is π − angle between the two normals
    n = np.stack([np.cross(p[:, f[1]] - p[:, f[0]], p[:, f[2]] - p[:, f[0]]) for f in _OUT_FACES], 1)
    n /= np.maximum(np.linalg.norm(n, axis=2, keepdims=True), 1e-300)
    ang = []
    for i in range(4):
        for j in range(i + 1, 4):
            c = np.clip(np.einsum("ij,ij->i", n[:, i], n[:, j]), -1.0, 1.0)
            ang.append(180.0 - np.degrees(np.arccos(c)))
    return np.min(np.stack(ang, 1), axis=1)


def points_inside(vertices: np.ndarray, faces: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(P,) bool: inside the closed surface, by ray parity along three fixed oblique directions
    (majority vote, so a ray grazing an edge does not flip the answer)."""
    votes = np.zeros(len(points), dtype=np.int64)
    for k, rot in enumerate(_ROTATIONS):
        votes += _parity_up(vertices @ rot.T, faces, points @ rot.T)
    return votes >= 2


def _rotation(a: float, b: float, c: float) -> np.ndarray:
    ca, sa, cb, sb, cc, sc = np.cos(a), np.sin(a), np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    rz = np.array([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    rx = np.array([[1, 0, 0], [0, cc, -sc], [0, sc, cc]])
    return rz @ ry @ rx


_ROTATIONS = (_rotation(0.3127, 0.4711, 0.1931), _rotation(1.9173, 0.8213, 2.7183),
              _rotation(4.1231, 2.3071, 0.5772))


def _parity_up(v: np.ndarray, f: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Odd number of crossings of the ray from q along +z (after rotation)."""
    tri = v[f]                                   # (F, 3, 3)
    lo, hi = q[:, :2].min(0), q[:, :2].max(0)
    g = max(1, int(np.sqrt(len(f)) / 2))
    span = np.maximum(hi - lo, 1e-12)
    cell = lambda xy: np.clip(((xy - lo) / span * g).astype(np.int64), 0, g - 1)
    qc = cell(q[:, :2])
    qbin = qc[:, 0] * g + qc[:, 1]
    order = np.argsort(qbin, kind="stable")
    starts = np.searchsorted(qbin[order], np.arange(g * g + 1))
    tmin, tmax = cell(tri[:, :, :2].min(1)), cell(tri[:, :, :2].max(1))
    nx, ny = tmax[:, 0] - tmin[:, 0] + 1, tmax[:, 1] - tmin[:, 1] + 1
    fb = np.repeat(np.arange(len(f)), nx * ny)          # (face, bin) pairs
    k = np.arange(len(fb)) - np.repeat(np.cumsum(nx * ny) - nx * ny, nx * ny)
    ny_r = np.repeat(ny, nx * ny)
    bins = (np.repeat(tmin[:, 0], nx * ny) + k // ny_r) * g + np.repeat(tmin[:, 1], nx * ny) + k % ny_r
    cnt = starts[bins + 1] - starts[bins]
    pt = np.repeat(fb, cnt)                              # (face, query) pairs
    j = np.arange(len(pt)) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    pq = order[np.repeat(starts[bins], cnt) + j]
    a, b, c = tri[pt, 0], tri[pt, 1], tri[pt, 2]
    p = q[pq]
    d = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    ok = np.abs(d) > 0
    d = np.where(ok, d, 1.0)
    l1 = ((p[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (p[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])) / d
    l2 = ((b[:, 0] - a[:, 0]) * (p[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[:, 0] - a[:, 0])) / d
    l0 = 1 - l1 - l2
    z = l0 * a[:, 2] + l1 * b[:, 2] + l2 * c[:, 2]
    hit = ok & (l0 >= 0) & (l1 >= 0) & (l2 >= 0) & (z > p[:, 2])
    return np.bincount(pq[hit], minlength=len(q)) % 2


class TetQuality(NamedTuple):
    """Diagnostics of a tet mesh against its input surface.

    boundary_match: fraction of input faces that are boundary faces of the tet mesh;
    extra_boundary: fraction of tet-mesh boundary faces that are not input faces;
    volume_ratio: tet volume / surface-enclosed volume; min_dihedral_deg; min_volume (m³).
    """

    boundary_match: float
    extra_boundary: float
    volume_ratio: float
    min_dihedral_deg: float
    min_volume: float


def tetrahedralize(vertices, faces, max_edge=None):
    """Tetrahedralize the volume enclosed by a watertight, outward-oriented triangle surface.

    Parameters
    ----------
    vertices : (V, 3) float, m
    faces : (F, 3) int, outward (counter-clockwise seen from outside)
    max_edge : float, m, optional
        Spacing of the interior lattice; default the mean surface edge length.

    Returns
    -------
    nodes : (Nn, 3) float64, m — the first V nodes are the surface vertices
    tets : (Nt, 4) int64, positively oriented
    surface_node : (V,) int64 — node index of each surface vertex (``arange(V)``)

    Raises
    ------
    ValueError
        If the arrays have the wrong shape, ``max_edge`` ≤ 0, or the surface encloses no volume.
    """
    nodes, tets, surface_node, _ = tetrahedralize_with_quality(vertices, faces, max_edge)
    return nodes, tets, surface_node


def tetrahedralize_with_quality(vertices, faces, max_edge=None):
    """As ``tetrahedralize``, and also a ``TetQuality``."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or f.ndim != 2 or f.shape[1] != 3 or len(f) < 4:
        raise ValueError(f"vertices {v.shape} / faces {f.shape}: need (V, 3) floats and (F ≥ 4, 3) ints")
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError(f"faces index vertices 0..{len(v) - 1}; got {f.min()}..{f.max()}")
    enclosed = enclosed_volume(v, f)
    if not enclosed > 0:
        raise ValueError(f"surface encloses volume {enclosed:.3g} m³; need a closed surface with "
                         "outward faces (flip the faces if it is negative)")
    edge = np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2)
    h = float(edge.mean()) if max_edge is None else float(max_edge)
    if not h > 0:
        raise ValueError(f"max_edge={max_edge!r} m; must be > 0")

    lattice = _interior_lattice(v, f, h)
    nodes = np.vstack([v, lattice])
    nv = len(v)
    tets = orient_tets(nodes, Delaunay(nodes, qhull_options="Qbb Qc Qz Q12").simplices)
    inside = _classify(nodes, tets, v, f)
    inside = _toggle_surface_slivers(nodes, tets, inside, f, nv, h)
    vol = tet_volumes(nodes, tets)
    tets = tets[inside & (vol > 1e-6 * h ** 3)]
    used = np.zeros(len(nodes), dtype=bool)
    used[tets] = True
    used[:nv] = True   # surface vertices are always nodes, even if no tet touches them
    remap = np.cumsum(used) - 1
    nodes, tets = nodes[used], remap[tets]
    q = tet_quality(nodes, tets, f, enclosed)
    return nodes, tets, np.arange(nv, dtype=np.int64), q


def tet_quality(nodes, tets, faces, enclosed_volume) -> TetQuality:
    """Diagnostics of ``tets`` against the input ``faces`` (indices into ``nodes``)."""
    bf = boundary_faces(tets)
    kb = {tuple(r) for r in np.sort(bf, axis=1)}
    ki = {tuple(r) for r in np.sort(np.asarray(faces), axis=1)}
    vol = tet_volumes(nodes, tets)
    return TetQuality(len(kb & ki) / len(ki), len(kb - ki) / max(len(kb), 1),
                      float(vol.sum() / enclosed_volume), float(min_dihedral_deg(nodes, tets).min()),
                      float(vol.min()))


def _interior_lattice(v, f, h) -> np.ndarray:
    """BCC lattice points of spacing h that are inside and more than 0.5 h from the surface."""
    lo, hi = v.min(0), v.max(0)
    axes = [np.arange(lo[i] + 0.5 * h, hi[i], h) for i in range(3)]
    if min(len(a) for a in axes) == 0:
        return np.empty((0, 3))
    g = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    pts = np.vstack([g, g + 0.5 * h])
    # a small seeded jitter breaks the lattice's cospherical point sets, which would
    # otherwise give Delaunay zero-volume tets
    pts += np.random.default_rng(20010812).uniform(-0.05 * h, 0.05 * h, pts.shape)
    # distance to a dense sample of the surface (vertices, edge midpoints, centroids)
    t = v[f]
    samples = np.vstack([v, t.mean(1), 0.5 * (t[:, 0] + t[:, 1]), 0.5 * (t[:, 1] + t[:, 2]),
                         0.5 * (t[:, 2] + t[:, 0])])
    d, _ = cKDTree(samples).query(pts)
    pts = pts[d > 0.5 * h]
    return pts[points_inside(v, f, pts)] if len(pts) else pts


def _classify(nodes, tets, v, f) -> np.ndarray:
    """(Nt,) bool inside, from recovered input faces where possible, else centroid ray parity."""
    nt = len(tets)
    tf = tets[:, _OUT_FACES]                                   # (Nt, 4, 3)
    key_t = np.sort(tf.reshape(-1, 3), axis=1)
    key_i = np.sort(f, axis=1)
    both = np.vstack([key_i, key_t])
    _, inv = np.unique(both, axis=0, return_inverse=True)
    inv = inv.ravel()
    face_of = np.full(inv.max() + 1, -1, dtype=np.int64)
    face_of[inv[:len(f)]] = np.arange(len(f))
    match = face_of[inv[len(f):]].reshape(nt, 4)               # input face index or −1
    vote = np.zeros(nt)
    ti, fi = np.nonzero(match >= 0)
    if len(ti):
        a, b, c = (v[f[match[ti, fi], k]] for k in range(3))
        opp = nodes[tets[ti, fi]]                              # the node opposite face fi
        s = np.einsum("ij,ij->i", np.cross(b - a, c - a), opp - a)
        np.add.at(vote, ti, -np.sign(s))                       # below an outward face ⇒ inside
    undecided = vote == 0
    inside = vote > 0
    if undecided.any():
        cen = nodes[tets[undecided]].mean(1)
        inside[undecided] = points_inside(v, f, cen)
    return inside


def _toggle_surface_slivers(nodes, tets, inside, f, nv, h, passes=3) -> np.ndarray:
    """Flip flat all-surface tets in/out where that makes more boundary faces input faces."""
    vol = tet_volumes(nodes, tets)
    cand = np.nonzero(np.all(tets < nv, axis=1) & (vol < 0.02 * h ** 3))[0]
    if len(cand) == 0:
        return inside
    inside = inside.copy()
    ki = {tuple(r) for r in np.sort(f, axis=1)}
    keys = np.sort(tets[:, _OUT_FACES], axis=2)                # (Nt, 4, 3)
    flat = keys.reshape(-1, 3)
    _, inv = np.unique(flat, axis=0, return_inverse=True)
    inv = inv.reshape(-1, 4)
    n_faces = inv.max() + 1
    owner = np.repeat(np.arange(len(tets)), 4)
    order = np.argsort(inv.ravel(), kind="stable")
    fid = inv.ravel()[order]
    first = np.full(n_faces, -1)
    second = np.full(n_faces, -1)
    first[fid[::-1]] = owner[order][::-1]       # lowest-position owner wins
    is_second = np.r_[False, fid[1:] == fid[:-1]]
    second[fid[is_second]] = owner[order][is_second]
    is_input = np.array([tuple(keys[t, k]) in ki for t in cand for k in range(4)]).reshape(-1, 4)
    for _ in range(passes):
        changed = False
        for ci, t in enumerate(cand):
            gain = 0
            for k in range(4):
                j = inv[t, k]
                other = second[j] if first[j] == t else first[j]
                o_in = other >= 0 and inside[other]
                now_b = inside[t] != o_in
                gain += (1 if is_input[ci, k] else -1) * (1 if not now_b else -1)
            if gain > 0:
                inside[t] = not inside[t]
                changed = True
        if not changed:
            break
    return inside
