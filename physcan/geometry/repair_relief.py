"""An open relief — a surface scanned from one side only — closed by a flat back.

A bust or a relief scanned from the front (CGAL's Nefertiti: one boundary loop around the
back, 43 % of the surface missing) is a single open sheet, but one with depth: what a user
who brings it wants is the object it shows, with the back the scanner did not see made
flat — as a relief plaque or a bust on a wall is. So the sheet is extruded to a plane behind
it: its facing direction ``d`` is the area-weighted mean normal; the plane lies behind the
deepest point of the sheet along ``d`` by a tenth of the sheet's depth (so the solid has a
thickness everywhere); the rim (the longest boundary loop) is joined to its projection on
the plane by walls, and the projected rim is closed by a fan (the "solidify to a back
plane" of relief modelling tools). Smaller holes are closed by fans
(``repair.fill_holes``).

Where the result could intersect itself — a sheet that turns away from ``d`` somewhere (a
head's sides) or a projected rim that is not star-shaped around its centroid — the closed
shell is not used as it is but as the input of the generalised winding number
(``repair.solid_from_winding_number``), whose ½ level set is a closed surface whatever the
overlaps (accuracy: the grid step).

A sheet with no depth of its own (less than ``MIN_RELIEF_DEPTH`` of its width along ``d``)
is not a relief but a flat sheet: it has no volume, and it is refused.
"""
from __future__ import annotations

import numpy as np

from physcan.geometry.fans import edge_keys

#: A sheet whose depth along its facing direction is below this fraction of its width (its
#: longest extent across that direction) is flat: no volume of its own, refused. Chosen by
#: judgement (not fitted: no data set of reliefs graded it); Nefertiti's is 0.49.
MIN_RELIEF_DEPTH = 0.05

#: The back plane lies this fraction of the sheet's depth behind its deepest point.
BACK_MARGIN = 0.1


def boundary_loops(f: np.ndarray) -> list[np.ndarray]:
    """Boundary loops of an oriented manifold sheet (F, 3): each an array of vertex ids in
    the direction of its faces' border edges (a→b where a face has the edge a→b). Loops
    that do not close (a vertex starting two border edges) are left out."""
    e, _, inv, cnt = edge_keys(f)
    border = e[cnt[inv] == 1]
    nxt = dict(zip(border[:, 0].tolist(), border[:, 1].tolist()))
    if len(nxt) != len(border):
        return []
    loops, seen = [], set()
    for start in nxt:
        if start in seen:
            continue
        loop, x = [], start
        while x not in seen and x in nxt:
            seen.add(x)
            loop.append(x)
            x = nxt[x]
        if x == start and len(loop) >= 3:
            loops.append(np.array(loop, dtype=np.int64))
    return loops


def facing_direction(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """(3,) unit area-weighted mean normal of the faces (zero vector if they cancel)."""
    n = 0.5 * np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]).sum(0)
    norm = float(np.linalg.norm(n))
    return n / norm if norm > 0 else n


def relief_depth(v: np.ndarray, f: np.ndarray) -> tuple[float, float, np.ndarray]:
    """(depth along the facing direction, m; width across it, m; the direction (3,))."""
    d = facing_direction(v, f)
    p = v[np.unique(f)]
    if not np.any(d):
        return 0.0, float(np.ptp(p, axis=0).max()), d
    h = p @ d
    across = p - np.outer(h, d)
    return float(np.ptp(h)), float(np.ptp(across, axis=0).max()), d


def close_relief(v: np.ndarray, f: np.ndarray):
    """Close a consistently oriented open sheet (V, 3) m / (F, 3) by walls and a flat back.

    Returns
    -------
    None when the sheet has no boundary or no depth (``MIN_RELIEF_DEPTH``); else
    ``(vertices (V', 3) m, faces (F', 3), info)`` with the sheet's faces first and in their
    orientation (facing ``d``), and ``info``: ``direction`` (3,), ``depth_m``, ``width_m``,
    ``back_offset_m`` (plane behind the deepest point), ``back_faces`` (walls and back),
    ``other_holes`` (smaller loops closed by fans), ``exact`` (False: the shell may cross
    itself; rebuild it by winding number).
    """
    from physcan.geometry.repair import fill_holes
    loops = boundary_loops(f)
    if not loops:
        return None
    depth, width, d = relief_depth(v, f)
    if not np.any(d) or depth < MIN_RELIEF_DEPTH * width:
        return None
    rim = max(loops, key=lambda r: float(np.linalg.norm(v[np.roll(r, -1)] - v[r], axis=1).sum()))
    h = v @ d
    back = float(h[np.unique(f)].min()) - BACK_MARGIN * depth
    n, base = len(v), len(rim)
    projected = v[rim] - np.outer(h[rim] - back, d)
    centre = projected.mean(0, keepdims=True)
    a, b = rim, np.roll(rim, -1)                    # border edge a→b belongs to a sheet face
    a2, b2 = n + np.arange(base), n + np.roll(np.arange(base), -1)
    c = np.full(base, n + base)
    walls = np.vstack([np.stack([b, a, a2], 1), np.stack([b, a2, b2], 1)])
    cap = np.stack([b2, a2, c], 1)
    sv = np.vstack([v, projected, centre])
    sf = np.vstack([f, walls, cap]).astype(np.int64)
    sv, sf, holes, _ = fill_holes(sv, sf)
    star = _star_shaped(projected, centre[0], d)
    faces_forward = bool(np.all(_normals(v, f) @ d > 0))
    info = {"direction": d.tolist(), "depth_m": depth, "width_m": width,
            "back_offset_m": BACK_MARGIN * depth, "back_faces": int(len(walls) + len(cap)),
            "other_holes": int(holes), "exact": bool(star and faces_forward)}
    return sv, sf, info


def _normals(v, f):
    return np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])


def _star_shaped(ring: np.ndarray, centre: np.ndarray, d: np.ndarray) -> bool:
    """True if every fan triangle (centre, ring[i], ring[i+1]) turns the same way about d."""
    nxt = np.roll(ring, -1, axis=0)
    turn = np.cross(ring - centre, nxt - centre) @ d
    return bool(np.all(turn > 0) or np.all(turn < 0))
