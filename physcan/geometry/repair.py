"""Repair of a user's surface mesh into one closed, outward-oriented 2-manifold.

Raw scans have holes, stray sheets, duplicated triangles, pinched (non-manifold) vertices
and mixed orientation; a user who came for physics should not have to fix them by hand.
The repair is made of small, counted steps, each a standard mesh-processing operation:

1. vertices at the same position are merged; faces that repeat a vertex and duplicated
   faces (the same three vertices, either orientation) are dropped — by topology only, so
   a sliver of zero area in a closed mesh stays and the mesh stays closed;
2. faces over edges shared by more than two faces are dropped from the smaller pieces they
   join, and non-manifold vertices (two or more fans of faces meeting at one vertex) are
   split into one vertex per fan;
3. the largest connected piece (by area) is kept; the others are dropped and counted;
4. every boundary loop (a hole) is closed by a fan around its centroid;
5. the orientation is made consistent and outward (trimesh ``fix_normals``).

Where the result is still not a closed manifold (self-intersections, holes that cross each
other), where the kept piece has holes and is under half of the input's area (open pieces
that bound the object together: a CAD export or a scan in patches), or where its caps
would be most of it, the solid is rebuilt from inside/outside instead: the generalised winding number
of the input (Jacobson et al., SIGGRAPH 2013; the fast approximation of Barill et al.,
SIGGRAPH 2018, from gpytoolbox) is sampled on a grid and its ½ level set extracted by
marching cubes (scikit-image), which is a closed surface by construction; its accuracy is
the grid step (``grid`` cells along the longest side).

An open sheet whose closing would be most of the surface (``MAX_HOLE_SHARE``) — as fan
caps, and as the winding-number solid (the share of its surface away from the input, or
beyond the input's area: an open sheet's solid is a thin lens of twice its area) — is a
surface scanned from one side only: where it has depth (a bust, a relief) it is closed by
walls and a flat back behind it (``repair_relief``; the report says the back is invented);
what has no volume of its own — a flat sheet — is refused, saying so. Every change is
counted in a ``RepairReport`` together with the sampled Hausdorff distance between the
input and the repaired surface (``geometry.measure.surface_distance``).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from physcan.geometry.fans import edge_keys, split_non_manifold_vertices
from physcan.geometry.measure import enclosed_volume, surface_distance
from physcan.geometry.simplify import is_closed_manifold

#: A repaired surface enclosing less than this fraction of its longest side cubed has no volume.
MIN_VOLUME_FRACTION = 1e-4

#: Hole caps making more of the repaired surface than this mean the input was an open sheet
#: (a hemisphere's cap is 33 %, a flat sheet's 50 %; a scan missing its underside ~10–20 %).
MAX_HOLE_SHARE = 0.4


@dataclass(frozen=True)
class RepairReport:
    """What ``repair_surface`` changed (counts of the input's elements) and how far it moved.

    ``method`` is "none" (the input was a closed manifold), "patched" (steps 1–5),
    "winding-number" (rebuilt from inside/outside) or "relief-back" (an open sheet scanned
    from one side, closed by ``back_faces`` walls and a flat back ``back_offset_m`` behind
    it: ``repair_relief``; ``open_share`` is how much of the closed surface was missing);
    ``hausdorff_m`` is the sampled
    symmetric Hausdorff distance (m) between input and result and ``hausdorff_fraction``
    the same over the input's bounding-box diagonal; its two directed parts tell surface
    that was added (``repaired_to_input_m``: hole caps, the winding-number grid) from input
    that was left out (``input_to_repaired_m``: dropped parts and sheets, lost detail).
    """

    input_vertices: int
    input_faces: int
    merged_vertices: int = 0
    degenerate_faces: int = 0
    duplicate_faces: int = 0
    non_manifold_faces: int = 0
    split_vertices: int = 0
    decimated_faces: int = 0
    dropped_parts: int = 0
    dropped_faces: int = 0
    holes_filled: int = 0
    hole_faces: int = 0
    flipped_faces: int = 0
    back_faces: int = 0
    back_offset_m: float = 0.0
    open_share: float = 0.0
    method: str = "none"
    hausdorff_m: float = 0.0
    hausdorff_fraction: float = 0.0
    repaired_to_input_m: float = 0.0
    input_to_repaired_m: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)

    def changes(self) -> list[str]:
        """One short phrase per change made, for a person (empty when nothing changed)."""
        names = (("merged_vertices", "duplicate vertices merged"),
                 ("decimated_faces", "faces removed by decimating first"),
                 ("degenerate_faces", "degenerate faces dropped"),
                 ("duplicate_faces", "duplicate faces dropped"),
                 ("non_manifold_faces", "faces on non-manifold edges dropped"),
                 ("split_vertices", "non-manifold vertices split"),
                 ("dropped_parts", "stray parts dropped"),
                 ("holes_filled", "holes filled"),
                 ("flipped_faces", "faces re-oriented"))
        out = [f"{getattr(self, k):,} {text}" for k, text in names if getattr(self, k)]
        if self.method == "winding-number":
            out.append("solid rebuilt from the generalised winding number")
        if self.method == "relief-back":
            out.append(f"open on one side ({100 * self.open_share:.0f} % of the surface missing): "
                       f"closed by a flat back {self.back_offset_m * 1e3:.3g} mm behind its deepest "
                       "point — the back is invented, not measured")
        return out

    def summary(self) -> str:
        """One line: the changes and the Hausdorff distance, e.g. for the scan's output."""
        if self.method == "none":
            return "repair: none needed (closed manifold)"   # merging shared vertices is not one
        return (f"repair ({self.method}): " + "; ".join(self.changes())
                + f"; Hausdorff input↔repaired {self.hausdorff_m * 1e3:.3g} mm "
                  f"({100 * self.hausdorff_fraction:.2f} % of the bounding-box diagonal; "
                  f"repaired→input {self.repaired_to_input_m * 1e3:.3g} mm, "
                  f"input→repaired {self.input_to_repaired_m * 1e3:.3g} mm)")


#: Inputs with more faces are decimated to this many before repair (the truth keeps far
#: fewer; repairing 1 M faces would cost minutes for nothing).
MAX_REPAIR_FACES = 100_000


def repair_surface(vertices, faces, *, grid: int = 64, name: str = "mesh", samples: int = 5000,
                   max_faces: int = MAX_REPAIR_FACES):
    """A closed, outward-oriented 2-manifold made from any triangle surface.

    Parameters
    ----------
    vertices : (V, 3) float, m
    faces : (F, 3) int
    grid : int
        Winding-number grid cells along the longest side, used only when patching fails.
    name : str
        What to call the input in error messages (e.g. its file name).
    samples : int
        Points sampled on each surface for the Hausdorff distance.
    max_faces : int
        A larger input is first decimated to this many faces (quadric edge collapse,
        fast-simplification), after its vertices are merged.

    Returns
    -------
    vertices : (V', 3) float64, m
    faces : (F', 3) int64, counter-clockwise seen from outside (positive volume)
    report : RepairReport

    Raises
    ------
    ValueError
        On bad shapes, no faces (a point cloud), or a surface with no volume at all.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"{name}: vertices must have shape (V, 3); got {v.shape}")
    if f.size == 0:
        raise ValueError(f"{name}: no faces ({len(v)} points only): a point cloud, not a surface; "
                         "reconstruct a surface from it first (e.g. screened Poisson)")
    if f.ndim != 2 or f.shape[1] != 3 or f.min() < 0 or f.max() >= len(v):
        raise ValueError(f"{name}: faces must be (F, 3) indices into {len(v)} vertices")
    f = f.astype(np.int64)
    counts = {"input_vertices": len(v), "input_faces": len(f)}
    # vertices at one position are one vertex (an STL repeats them per face): not a repair
    mv, mf = merge_vertices(v, f)
    if _face_parts(mf).max() == 0 and is_closed_manifold(mv, mf) and enclosed_volume(mv, mf) > 0:
        return mv, mf, RepairReport(**counts, merged_vertices=len(v) - len(mv))
    cv, cf, decimated = v, f, 0
    if len(mf) > max_faces:
        cv, cf = decimate(mv, mf, max_faces)
        decimated = len(mf) - len(cf)
    pv, pf, steps, overlapping = _patch(cv, cf)
    method = "patched"
    open_share = _cap_share(pv, pf, steps.get("hole_faces", 0))
    # open pieces that together bound the object: the kept one has holes and is under half of it
    fragmented = bool(steps.get("hole_faces") and steps.get("dropped_faces")) and \
        _areas(pv, pf)[:len(pf) - steps["hole_faces"]].sum() < 0.5 * _areas(cv, cf).sum()
    if overlapping or len(pf) < 4 or not is_closed_manifold(pv, pf) or fragmented or open_share > MAX_HOLE_SHARE:
        # overlapping solids (their union is the object), a surface patching cannot close,
        # open pieces that bound the object together, or caps that would be most of the
        # surface: the solid from inside/outside, unless most of ITS surface lies away from
        # the input too (then it is an open sheet)
        wv, wf, dropped = solid_from_winding_number(cv, cf, grid=grid)
        wshare = _uncovered_share(wv, wf, cv, cf, grid) if len(wf) else 1.0
        if wshare <= MAX_HOLE_SHARE:
            pv, pf = wv, wf
            steps, method = {"dropped_parts": dropped}, "winding-number"
        else:
            # one open sheet: a relief scanned from one side gets a flat back; a flat one is refused
            pv, pf, steps = _closed_relief(pv, pf, steps, grid,
                                           open_share if open_share > MAX_HOLE_SHARE else wshare, name)
            method = "relief-back"
    steps["decimated_faces"] = decimated
    if decimated:
        steps["merged_vertices"] = len(v) - len(mv)
    _refuse_without_volume(pv, pf, name)
    dist = surface_distance(pv, pf, v, f, samples=samples, per_point=True)["distances"]
    added, left_out = float(dist[0].max()), float(dist[1].max())
    d = max(added, left_out)
    diag = float(np.linalg.norm(np.ptp(v[np.unique(f)], axis=0)))
    return pv, pf, RepairReport(**counts, **steps, method=method, hausdorff_m=d,
                                hausdorff_fraction=d / diag if diag > 0 else 0.0,
                                repaired_to_input_m=added, input_to_repaired_m=left_out)


def _closed_relief(pv, pf, steps, grid, share, name):
    """The patched surface's sheet (its faces before the hole caps) closed by a flat back
    (``repair_relief``), rebuilt by winding number where the shell may cross itself; the
    steps with the hole counts and the back's size. Refuses a flat sheet (no depth)."""
    from physcan.geometry.repair_relief import close_relief, relief_depth
    sv, sf = drop_unused_vertices(pv, pf[:len(pf) - steps.get("hole_faces", 0)])
    closed = close_relief(sv, sf)
    if closed is None:
        depth, width, _ = relief_depth(sv, sf)
        raise ValueError(f"{name}: a flat open sheet, not a solid: it encloses no volume (its "
                         f"holes are {100 * share:.0f} % of the closed surface, and it is "
                         f"{depth * 1e3:.3g} mm deep across {width * 1e3:.3g} mm, too flat to be a "
                         "relief closed by a flat back). Scan or model the object all round, or "
                         "give the sheet a thickness")
    rv, rf, info = closed
    if not info["exact"]:       # the shell may cross itself: its inside by winding number
        rv, rf, _ = solid_from_winding_number(rv, rf, grid=grid)
    steps = {**steps, "holes_filled": 1 + info["other_holes"], "hole_faces": 0,
             "back_faces": info["back_faces"], "back_offset_m": info["back_offset_m"],
             "open_share": float(share)}
    return rv, rf, steps


def _patch(v: np.ndarray, f: np.ndarray):
    """Steps 1–5 of the module docstring; returns (vertices, faces, counts, whether a dropped
    closed part overlaps the kept one)."""
    steps = {}
    pv, pf = merge_vertices(v, f)
    steps["merged_vertices"] = len(v) - len(pv)
    pf, steps["degenerate_faces"], steps["duplicate_faces"] = drop_degenerate_faces(pf)
    pf, steps["non_manifold_faces"] = _drop_non_manifold_edges(pv, pf)
    pv, pf, steps["split_vertices"] = split_non_manifold_vertices(pv, pf)
    pf, steps["dropped_parts"], steps["dropped_faces"], overlapping = _keep_largest_part(pv, pf)
    pv, pf = drop_unused_vertices(pv, pf)
    kept = pf
    # orientation first, so each hole's border runs one way; then outward once closed
    pv, pf, steps["holes_filled"], steps["hole_faces"] = fill_holes(pv, _orient(pv, pf, outward=False))
    pf = _orient(pv, pf)
    steps["flipped_faces"] = int(np.any(pf[:len(kept)] != kept, axis=1).sum())
    return pv, pf, steps, overlapping


def drop_degenerate_faces(f: np.ndarray) -> tuple[np.ndarray, int, int]:
    """Faces (F', 3) without those that repeat a vertex and without repeats of a face (the
    same three vertices, either orientation; the first is kept), and the two counts dropped.

    By topology only (step 1 of the module docstring): a zero-area sliver of a closed
    surface is kept, so the surface stays closed — dropping faces by area (trimesh's
    ``nondegenerate_faces``) opens it. Apply to merged vertices (``merge_vertices``).
    """
    f = np.asarray(f, dtype=np.int64).reshape(-1, 3)
    ok = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])
    f = f[ok]
    _, first = np.unique(_face_keys(f), return_index=True)
    return f[np.sort(first)], int((~ok).sum()), len(f) - len(first)


def _orient(v: np.ndarray, f: np.ndarray, outward: bool = True) -> np.ndarray:
    """Faces made consistently oriented (trimesh ``fix_winding``) and, if ``outward``, of
    positive enclosed volume."""
    if len(f) == 0:
        return f
    mesh = trimesh.Trimesh(v, f, process=False, validate=False)
    trimesh.repair.fix_winding(mesh)
    out = np.asarray(mesh.faces, dtype=np.int64)
    if outward and enclosed_volume(v, out) < 0:
        out = out[:, ::-1].copy()
    return out


def decimate(v: np.ndarray, f: np.ndarray, faces: int) -> tuple[np.ndarray, np.ndarray]:
    """Quadric edge collapse (fast-simplification) of any triangle mesh to about ``faces``."""
    import fast_simplification
    centre, size = v.mean(0), float(np.ptp(v, axis=0).max()) or 1.0
    dv, df = fast_simplification.simplify((v - centre) / size, f, target_count=int(faces), agg=7.0)
    return np.asarray(dv, dtype=np.float64) * size + centre, np.asarray(df, dtype=np.int64)


def merge_vertices(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertices at the same position (trimesh's tolerance) made one; unused ones dropped."""
    mesh = trimesh.Trimesh(v, f, process=False, validate=False)
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    mesh.remove_unreferenced_vertices()
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)


def _face_keys(f: np.ndarray) -> np.ndarray:
    """(F,) one key per face's vertex set (either orientation)."""
    s = np.sort(f, axis=1)
    n = int(f.max()) + 1 if len(f) else 1
    if n < 2_000_000:                            # n³ fits in int64
        return (s[:, 0] * n + s[:, 1]) * n + s[:, 2]
    return np.unique(s, axis=0, return_inverse=True)[1].ravel()


def _face_parts(f: np.ndarray, manifold_only: bool = True) -> np.ndarray:
    """(F,) label of each face's connected piece, joined across edges shared by two faces."""
    _, _, inv, cnt = edge_keys(f)
    corner_face = np.repeat(np.arange(len(f)), 3)
    order = np.argsort(inv, kind="stable")
    same = inv[order][1:] == inv[order][:-1]
    if manifold_only:
        same &= cnt[inv[order][1:]] == 2
    a, b = corner_face[order][:-1][same], corner_face[order][1:][same]
    g = coo_matrix((np.ones(len(a)), (a, b)), shape=(len(f), len(f)))
    return connected_components(g, directed=False)[1]


def _drop_non_manifold_edges(v: np.ndarray, f: np.ndarray):
    """Drop faces over edges with more than two faces, keeping those of the two largest-area
    pieces that meet there (a stray sheet glued along an edge loses)."""
    dropped = 0
    for _ in range(4):
        _, _, inv, cnt = edge_keys(f)
        bad = cnt[inv].reshape(-1, 3) > 2
        if not bad.any():
            break
        label = _face_parts(f)
        area = np.bincount(label, weights=_areas(v, f))
        corner_face = np.repeat(np.arange(len(f)), 3)
        drop = np.zeros(len(f), dtype=bool)
        for edge in np.unique(inv[bad.ravel()]):
            fs = corner_face[inv == edge]
            ranked = fs[np.argsort(-area[label[fs]], kind="stable")]
            drop[ranked[2:]] = True
        dropped += int(drop.sum())
        f = f[~drop]
    return f, dropped


def _keep_largest_part(v: np.ndarray, f: np.ndarray):
    """Keep the piece whose convex hull is largest (a flat stray sheet's is ~0, however wide).

    Returns (faces, pieces dropped, faces dropped, whether a dropped closed piece's bounding
    box overlaps the kept piece's by more than 1 % of its own: overlapping solids)."""
    if len(f) == 0:
        return f, 0, 0, False
    label = _face_parts(f)
    n = int(label.max()) + 1
    if n == 1:
        return f, 0, 0, False
    area = np.bincount(label, weights=_areas(v, f), minlength=n)
    candidates = np.argsort(-area)[:20]        # the hull of the 20 widest pieces decides
    score = np.array([_hull_volume(v[np.unique(f[label == k])]) for k in candidates])
    best = candidates[int(np.argmax(score))] if score.max() > 0 else candidates[0]
    keep = label == best
    box = lambda m: (v[np.unique(f[m])].min(0), v[np.unique(f[m])].max(0))
    lo, hi = box(keep)
    overlapping = False
    for k in candidates:
        part = label == k
        if k == best or not _is_closed(f[part]):
            continue
        plo, phi = box(part)
        inter = np.prod(np.clip(np.minimum(hi, phi) - np.maximum(lo, plo), 0, None))
        overlapping |= bool(inter > 0.01 * np.prod(phi - plo))
    return f[keep], n - 1, int((~keep).sum()), overlapping


def _is_closed(f: np.ndarray) -> bool:
    _, _, _, cnt = edge_keys(f)
    return bool(np.all(cnt == 2))


def _hull_volume(p: np.ndarray) -> float:
    from scipy.spatial import ConvexHull, QhullError
    if len(p) < 4:
        return 0.0
    try:
        return float(ConvexHull(p).volume)
    except QhullError:
        return 0.0


def fill_holes(v: np.ndarray, f: np.ndarray):
    """Close every boundary loop of a manifold surface by a fan around the loop's centroid.

    Returns (vertices, faces, loops filled, faces added); the fan follows the loop's
    orientation so the surface stays consistently oriented.
    """
    from physcan.geometry.repair_relief import boundary_loops
    new_v, new_f, loops = [v], [f], 0
    for ring in boundary_loops(f):             # none where a vertex starts two border edges
        c = len(v) + loops
        new_v.append(v[ring].mean(0, keepdims=True))
        # border edge a→b belongs to a face with a→b, so the cap uses b→a: (b, a, c)
        new_f.append(np.stack([np.roll(ring, -1), ring, np.full(len(ring), c)], 1))
        loops += 1
    added = sum(len(x) for x in new_f[1:])
    return np.vstack(new_v), np.vstack(new_f).astype(np.int64), loops, added


def solid_from_winding_number(v: np.ndarray, f: np.ndarray, grid: int = 96):
    """The closed surface where the generalised winding number of (v, f) is ½.

    Parameters
    ----------
    v : (V, 3) float, m; f : (F, 3) int — any triangle soup (holes, sheets, self-intersections)
    grid : int, cells along the longest side of the bounding box (the result's accuracy)

    Returns
    -------
    vertices (V', 3) float64 m, faces (F', 3) int64 — the largest piece, outward
    dropped : int, the number of smaller pieces dropped

    References
    ----------
    Jacobson, Kavan & Sorkine-Hornung, "Robust inside-outside segmentation using generalized
    winding numbers", SIGGRAPH 2013; Barill et al., "Fast winding numbers for soups and
    clouds", SIGGRAPH 2018 (``gpytoolbox.fast_winding_number``).
    """
    import gpytoolbox
    from skimage.measure import marching_cubes
    used = np.unique(f)
    lo, hi = v[used].min(0), v[used].max(0)
    h = float((hi - lo).max()) / int(grid)
    lo, hi = lo - 2 * h, hi + 2 * h
    axes = [np.arange(lo[i], hi[i] + h, h) for i in range(3)]
    q = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    w = gpytoolbox.fast_winding_number(q, v, f.astype(np.int32))
    w = np.abs(w).reshape(tuple(len(a) for a in axes))
    if w.max() <= 0.5:
        return v[:0], f[:0], 0
    mv, mf, _, _ = marching_cubes(w, level=0.5, spacing=(h, h, h))
    mesh = trimesh.Trimesh(mv + lo, mf[:, ::-1], process=True)
    parts = mesh.split(only_watertight=False)
    mesh = max(parts, key=lambda m: m.area) if len(parts) else mesh
    rv, rf = np.asarray(mesh.vertices), np.asarray(mesh.faces, dtype=np.int64)
    if len(rf) and enclosed_volume(rv, rf) < 0:
        rf = rf[:, ::-1].copy()
    return rv, rf, max(len(parts) - 1, 0)


def _cap_share(v, f, hole_faces) -> float:
    """Share of the closed surface's area in its hole caps (the last ``hole_faces`` faces)."""
    if not hole_faces:
        return 0.0
    area = _areas(v, f)
    return float(area[-hole_faces:].sum() / max(area.sum(), 1e-300))


def _uncovered_share(v, f, ref_v, ref_f, grid, samples: int = 4000) -> float:
    """The winding-number solid's analogue of a hole cap's share: the largest of the share of
    the area of (v, f) lying more than two grid cells from the input (ref_v, ref_f), the
    share of the input's lying as far from (v, f), and
    the area it has beyond the input's (a thin open sheet becomes a lens of twice its area
    whose far side lies close to it; open pieces that bound a solid together have about
    the solid's area)."""
    used = np.unique(ref_f)
    h = float(np.ptp(ref_v[used], axis=0).max()) / int(grid)
    d = surface_distance(v, f, ref_v, ref_f, samples=samples, per_point=True)["distances"]
    beyond = 1.0 - _areas(ref_v, ref_f).sum() / max(_areas(v, f).sum(), 1e-300)
    # and the input left out: a nearly flat sheet's winding number is ½ only in blobs
    return float(max(np.mean(d[0] > 2.0 * h), np.mean(d[1] > 2.0 * h), beyond))


def _refuse_open_sheet(share, name):
    """Refuse a surface whose closing (hole caps, or the winding-number solid's surface away
    from the input) would be ``share`` > ``MAX_HOLE_SHARE`` of it."""
    if share > MAX_HOLE_SHARE:
        raise ValueError(f"{name}: an open sheet, not a solid: its holes are {100 * share:.0f} % "
                         f"of the closed surface (allowed up to {100 * MAX_HOLE_SHARE:.0f} %), so "
                         "it encloses no volume of its own. Scan or model the object all round, "
                         "or give the sheet a thickness")


def _refuse_without_volume(v, f, name):
    box = float(np.ptp(v, axis=0).max()) ** 3 if len(v) else 0.0
    vol = enclosed_volume(v, f) if len(f) else 0.0
    if not len(f) or vol < MIN_VOLUME_FRACTION * box:
        raise ValueError(f"{name}: the surface encloses no volume (a single open sheet, or "
                         f"pieces that bound nothing: {vol:.3g} m³); physcan needs a solid. "
                         "Scan or model the object all round, or give it a thickness")


def _areas(v, f):
    return 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)


def drop_unused_vertices(v, f):
    """(vertices, faces) without the vertices no face uses, faces renumbered."""
    used = np.unique(f)
    remap = np.full(len(v), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return v[used], remap[f]
