"""Volumetric reconstruction of a raw, watertight mesh from range scans (paper §4).

The paper merges filtered range images volumetrically (VRIP, Curless & Levoy 1996) and
closes the unseen underside by hand. Here:

1. each scan is filtered (``filter.filter_scan``: normals, fit quality, neighbours,
   grazing angle, support plane) and the scans are merged with stray points dropped;
2. the unseen underside is closed by oriented floor samples (normal −z) at z = 0 over
   the object's footprint, the lowest band of wall samples projected down and filled;
3. screened Poisson surface reconstruction (Kazhdan & Hoppe 2013, the official code
   through gpytoolbox, MIT) gives a closed surface;
4. only the largest connected piece is kept (stray polygons), and the part below the
   support plane is cut away and capped (manifold3d ``trim_by_plane``), so the result is
   a watertight, oriented manifold resting on z = 0.
"""
from __future__ import annotations

import time

import gpytoolbox
import manifold3d
import numpy as np
import trimesh
from scipy import ndimage

from physcan.geometry.filter import FilteredPoints, filter_scan, merge_filtered


def reconstruct_surface(
    scans: list,
    *,
    support_tol_m: float = 0.003,
    poisson_depth: int | None = None,
    poisson_cell_m: float = 0.001,
    screening: float = 8.0,
    progress=None,
    timings: dict | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Raw watertight mesh from range scans.

    Parameters
    ----------
    scans : list of RangeScan
        Poses world ← sensor in the object frame, z up, support plane z = 0.
    support_tol_m : float, m
        Samples whose plane-projected height is below this belong to the support.
    poisson_depth : int, optional, octree depth of screened Poisson (cells of bbox / 2^depth);
        by default the depth whose cells are about ``poisson_cell_m`` (finer cells than the
        range noise grow spurious handles: on an 8 cm object depth 8 gave genus 1)
    poisson_cell_m : float, m, the wanted octree cell size when ``poisson_depth`` is None
    screening : float, Poisson screening weight (higher follows the samples more closely,
        lower smooths the scanner noise more)
    progress : callable(fraction, message), optional
    timings : dict, optional, filled with seconds per stage (``filter``, ``poisson``, ``clean``)

    Returns
    -------
    vertices : (V, 3) float64, m
    faces : (F, 3) int64, a closed oriented manifold, outward normals

    Raises
    ------
    ValueError
        On an empty scan list, a scan with no points or a pose that is not rigid (naming
        the scan), or when nothing survives filtering.
    """
    report = progress or (lambda f, msg="": None)
    if len(scans) == 0:
        raise ValueError("scans is empty; reconstruction needs at least one range scan")
    for i, s in enumerate(scans):
        s.validate(f"scans[{i}]")
    t0 = time.perf_counter()
    parts = []
    for i, s in enumerate(scans):
        parts.append(filter_scan(s, view=i, support_tol_m=support_tol_m))
        report(0.5 * (i + 1) / len(scans), f"filtered scan {i + 1}/{len(scans)}")
    pts = merge_filtered(parts)
    floor = floor_samples(pts, support_tol_m)
    P = np.concatenate([pts.points, floor])
    N = np.concatenate([pts.normals, np.tile([0.0, 0.0, -1.0], (len(floor), 1))])
    t1 = time.perf_counter()
    report(0.6, f"screened Poisson on {len(P)} samples")
    if poisson_depth is None:
        extent = float(np.max(np.ptp(P, axis=0)))
        poisson_depth = int(np.clip(np.ceil(np.log2(extent / poisson_cell_m)), 5, 10))
    # a handle (genus > 0) on a scanned object is almost always a noise artefact: one
    # retry one level coarser, else the first result is returned for the caller to judge
    t_poisson = t_clean = 0.0
    for depth in (int(poisson_depth), int(poisson_depth) - 1):
        ta = time.perf_counter()
        pv, pf = gpytoolbox.point_cloud_to_mesh(P, N, psr_depth=depth, psr_screening_weight=float(screening))
        tb = time.perf_counter()
        v, f = close_on_support(np.asarray(pv, dtype=np.float64), np.asarray(pf, dtype=np.int64))
        t_poisson, t_clean = t_poisson + tb - ta, t_clean + time.perf_counter() - tb
        genus = (2 - (len(v) - len(_edges(f)) + len(f))) // 2
        if depth == int(poisson_depth):
            first = (v, f)
        if genus == 0:
            break
    else:
        v, f = first
    if timings is not None:
        timings.update(filter=t1 - t0, poisson=t_poisson, clean=t_clean, samples=len(P), poisson_depth=depth)
    report(1.0, f"raw mesh: {len(v)} vertices")
    return v, f


def floor_samples(pts: FilteredPoints, support_tol_m: float, spacing_m: float = 0.002) -> np.ndarray:
    """Samples (K, 3) m at z = 0 filling the footprint of the lowest band of wall samples
    (heights in [tol, 3 tol], normals off vertical), projected onto the support and hole-filled in a grid."""
    z = pts.points[:, 2]
    wall = np.abs(pts.normals[:, 2]) < 0.8
    band = pts.points[(z >= support_tol_m) & (z <= 3.0 * support_tol_m) & wall]
    if len(band) < 3:
        return np.zeros((0, 3))
    lo = band[:, :2].min(0) - 2 * spacing_m
    ij = np.floor((band[:, :2] - lo) / spacing_m).astype(np.int64)
    occ = np.zeros(ij.max(0) + 3, dtype=bool)
    occ[ij[:, 0], ij[:, 1]] = True
    occ = ndimage.binary_closing(occ, iterations=2)
    occ = ndimage.binary_fill_holes(occ)
    occ = ndimage.binary_erosion(occ, iterations=1)
    lab, n = ndimage.label(occ)
    if n > 1:  # a few support samples that slipped through must not grow the footprint
        occ = lab == 1 + int(np.argmax(ndimage.sum(occ, lab, index=np.arange(1, n + 1))))
    ii, jj = np.nonzero(occ)
    xy = lo + (np.stack([ii, jj], 1) + 0.5) * spacing_m
    return np.column_stack([xy, np.zeros(len(xy))])


def close_on_support(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Keep the largest piece, cut everything below z = 0 and cap it; outward orientation."""
    mesh = trimesh.Trimesh(v, f, process=True)
    pieces = mesh.split(only_watertight=False)
    if len(pieces):
        mesh = max(pieces, key=lambda m: len(m.faces))
    if mesh.volume < 0:
        mesh.invert()
    man = manifold3d.Manifold(manifold3d.Mesh(
        vert_properties=np.ascontiguousarray(mesh.vertices, dtype=np.float32),
        tri_verts=np.ascontiguousarray(mesh.faces, dtype=np.uint32)))
    if man.status() != manifold3d.Error.NoError:
        raise ValueError(f"the Poisson surface is not a manifold ({man.status()}); try another poisson_depth")
    cut = man.trim_by_plane((0.0, 0.0, 1.0), 0.0)
    out = cut.to_mesh()
    vv = np.asarray(out.vert_properties, dtype=np.float64)[:, :3]
    ff = np.asarray(out.tri_verts, dtype=np.int64)
    vv[np.abs(vv[:, 2]) < 1e-7, 2] = 0.0
    # several pieces can appear when the cut separates them: keep the largest again
    m2 = trimesh.Trimesh(vv, ff, process=False)
    pieces = m2.split(only_watertight=False)
    if len(pieces) > 1:
        m2 = max(pieces, key=lambda m: len(m.faces))
    return np.asarray(m2.vertices, dtype=np.float64), np.asarray(m2.faces, dtype=np.int64)


def _edges(f: np.ndarray) -> np.ndarray:
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    return np.unique(e, axis=0)
