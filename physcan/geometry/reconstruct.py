"""Volumetric reconstruction of a raw, watertight mesh from range scans (paper §4).

The paper merges filtered range images volumetrically (VRIP, Curless & Levoy 1996) and
closes the unseen underside by hand. Here:

0. the support plane is measured from the scans (``support.estimate_support_plane``) and
   the work done in the frame where it is z = 0; the mesh is mapped back at the end;
1. each scan is filtered (``filter.filter_scan``: normals, fit quality, neighbours,
   grazing angle, support plane) and the scans are merged with stray points dropped;
2. the unseen underside is closed by oriented floor samples (normal −z) at z = 0 over
   the object's footprint, the lowest band of wall samples projected down and filled;
3. screened Poisson surface reconstruction (Kazhdan & Hoppe 2013, the official code
   through gpytoolbox, MIT) gives a closed surface;
4. the space the scanner's rays passed through is carved out of it (``carve``: Poisson
   seals a cavity whose walls are partly unseen — the pot behind its neck — with a lid),
   and the carved solid is re-closed by screened Poisson on samples of its surface,
   moved onto the measured samples nearby (carving stops a safety margin short of a wall:
   it decides the topology, the samples the position);
5. only the largest connected piece is kept (stray polygons), and the part below the
   support plane is cut away and capped (manifold3d ``trim_by_plane``), so the result is
   a watertight, oriented manifold resting on z = 0.
"""
from __future__ import annotations

import time
from dataclasses import replace

import gpytoolbox
import manifold3d
import numpy as np
import trimesh
from scipy import ndimage
from scipy.spatial import cKDTree

from physcan.geometry.carve import carve_free_space, free_depth_image
from physcan.geometry.filter import FilteredPoints, filter_scan, merge_filtered
from physcan.geometry.filter import quality_mask
from physcan.geometry.normals import estimate_normals
from physcan.geometry.simplify import as_manifold
from physcan.geometry.subdivide import unique_edges
from physcan.geometry.support import estimate_support_plane, leveling_transform
from physcan.parallel import ordered_map


def reconstruct_surface(
    scans: list,
    *,
    support_tol_m: float = 0.003,
    poisson_depth: int | None = None,
    poisson_cell_m: float = 0.001,
    screening: float = 8.0,
    carve: bool = True,
    carve_cell_m: float = 0.0015,
    snap_m: float = 0.006,
    snap_rounds: int = 2,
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
    carve : bool, carve the space the rays saw through out of the Poisson solid
    carve_cell_m : float, m, voxel size of the free-space grid
    snap_m : float, m, re-closing a carved solid, its surface is moved onto the measured
        samples within this distance (``_reclose``); 0 re-closes the carved surface as it is
    snap_rounds : int, rounds of snapping and re-closing
    progress : callable(fraction, message), optional
    timings : dict, optional, filled with seconds per stage (``filter``, ``poisson``,
        ``carve``, ``clean``), ``carved_m3`` (the volume carving removed) and
        ``support_plane`` (the measured plane: normal, offset m, tilt °, inliers, RMS m)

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
    fits = list(ordered_map(estimate_normals, scans))      # one view each, on a cluster if in one
    plane = estimate_support_plane(np.concatenate([
        s.world_points()[quality_mask(fit, np.asarray(s.points, dtype=np.float64))] for s, fit in zip(scans, fits)]))
    T = leveling_transform(plane)
    scans = [replace(s, pose=T @ np.asarray(s.pose, dtype=np.float64)) for s in scans]
    parts, free_depths = [], []
    for i, (s, fit) in enumerate(zip(scans, fits)):
        parts.append(filter_scan(s, view=i, support_tol_m=support_tol_m, fit=fit))
        if carve:  # an outlier has no gated neighbours; a stray patch lies in front and carves less
            free_depths.append(free_depth_image(s, fit.neighbors >= 5, fill_dropouts=5))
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
    # a handle (genus > 0) on a scanned object is almost always an artefact: of noise (one
    # retry one octree level coarser) or of carving where only a few rays entered (a
    # stronger opening, then no carving); else the first result is returned for the caller
    # to judge. Carving is tried first at each depth: the coarser depth loses detail
    # everywhere, carving less only where rays were few
    t_poisson = t_carve = t_clean = 0.0
    carve_stats, first = {}, None
    for depth in (int(poisson_depth), int(poisson_depth) - 1):
        ta = time.perf_counter()
        pv, pf = gpytoolbox.point_cloud_to_mesh(P, N, psr_depth=depth, psr_screening_weight=float(screening))
        pv, pf = np.asarray(pv, dtype=np.float64), np.asarray(pf, dtype=np.int64)
        t_poisson += time.perf_counter() - ta
        for opening in ((2, 3, 0) if carve else (0,)):
            tb = time.perf_counter()
            v, f = pv, pf
            if opening:
                report(0.8, "carving the space the rays saw through")
                v, f = carve_free_space(pv, pf, scans, free_depths, cell_m=carve_cell_m, opening_cells=opening, window=1,
                                        stats=carve_stats)
                v, f = _reclose(v, f, depth, screening, n_samples=max(len(P), 200_000),
                                points=P if snap_m > 0 else None, normals=N,
                                near_m=snap_m, rounds=snap_rounds)
            tc = time.perf_counter()
            v, f = close_on_support(v, f)
            t_carve, t_clean = t_carve + tc - tb, t_clean + time.perf_counter() - tc
            genus = (2 - (len(v) - len(unique_edges(f)[0]) + len(f))) // 2
            first = first or (v, f, depth, opening)
            # a Boolean can leave two vertices at one point (a pinch): merged by any
            # later cleaning, they make the surface non-manifold, so such a result fails too
            ok = genus == 0 and _survives_merging(v, f)
            if ok:
                break
        if ok:
            break
    else:
        v, f, depth, opening = first
    if not opening:
        carve_stats["carved_m3"] = 0.0
    Ti = np.linalg.inv(T)
    v = v @ Ti[:3, :3].T + Ti[:3, 3]
    if timings is not None:
        timings["support_plane"] = {"normal": list(plane.normal), "offset_m": plane.offset_m,
                                    "tilt_deg": plane.tilt_deg(), "inliers": plane.inliers,
                                    "rms_m": plane.rms_m, "measured": plane.measured}
        timings.update(filter=t1 - t0, poisson=t_poisson, carve=t_carve, clean=t_clean, samples=len(P),
                       poisson_depth=depth, carved_m3=carve_stats.get("carved_m3", 0.0), carve_opening=opening)
    report(1.0, f"raw mesh: {len(v)} vertices")
    return v, f


def floor_samples(pts: FilteredPoints, support_tol_m: float, spacing_m: float = 0.002) -> np.ndarray:
    """Samples (K, 3) m at z = 0 filling the footprint of the lowest band of wall samples
    (heights in [tol, 3 tol], normals off vertical), projected onto the support and hole-filled
    in a grid: where the object stands on the support, its unseen underside is the support.
    Between a tiger's legs the band has no samples, so nothing is claimed there."""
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
    if n > 1:  # every foot (a tiger's four legs) is closed; a few support samples that
        # slipped through make specks, which must not grow the footprint
        size = ndimage.sum(occ, lab, index=np.arange(1, n + 1))
        occ = np.isin(lab, 1 + np.nonzero(size >= max(0.1 * size.max(), 20))[0])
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
    # the floor samples put Poisson's bottom right at z = 0: a vertex on (or within a float32
    # step of) the cutting plane makes cut vertices a few nm apart, which any later vertex
    # merging pinches into a non-manifold point; so no vertex is left within 20 µm of it
    vin = np.array(mesh.vertices, dtype=np.float64)
    near = np.abs(vin[:, 2]) < 2e-5
    vin[near, 2] = np.where(vin[near, 2] >= 0.0, 2e-5, -2e-5)
    man = as_manifold(vin, mesh.faces)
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


def _reclose(v: np.ndarray, f: np.ndarray, depth: int, screening: float, n_samples: int,
             points: np.ndarray | None = None, normals: np.ndarray | None = None, near_m: float = 0.006,
             rounds: int = 2, k: int = 16):
    """Screened Poisson again, on area-uniform samples (seeded) of a carved surface: the
    Boolean leaves slivers and vertices a float32 step apart where the free-space surface
    grazes Poisson's; re-closing smooths them away at the octree's cell size.

    With the measured oriented samples ``points`` / ``normals`` (M, 3) given, each sample of
    the carved surface is moved along its normal onto the measured surface nearby
    (``snap_offsets``: the median offset of up to ``k`` measured samples within ``near_m``
    m whose normals agree), then re-closed; ``rounds`` times, each on the previous result.
    The carved surface stands a safety margin (``free_depth_image``'s 1.5 σ(Z) along the
    ray, the opening) short of the wall a ray stopped at — on the pot's inner wall, seen
    at grazing angles, 2.2 mm into the cavity (raw RMS 1.08 mm; snapped once 0.46, twice
    0.31) — so carving decides the topology (the cavity is open: its samples stay
    everywhere at uniform density; re-closing the measured samples alone sealed it
    again, the cavity full) while the measurements place the surface. Where nothing was
    measured within ``near_m`` the carved (or first-Poisson) surface stays.
    """
    mesh = trimesh.Trimesh(v, f, process=False)
    q, fi = trimesh.sample.sample_surface(mesh, int(n_samples), seed=0)
    q, qn = np.asarray(q, dtype=np.float64), mesh.face_normals[fi]
    rv, rf = v, f
    for it in range(int(rounds) if points is not None and len(points) else 1):
        if it:
            mesh = trimesh.Trimesh(rv, rf, process=False)
            q, fi = trimesh.sample.sample_surface(mesh, int(n_samples), seed=0)
            q, qn = np.asarray(q, dtype=np.float64), mesh.face_normals[fi]
        if points is not None and len(points):
            q = q + snap_offsets(q, qn, points, normals, near_m=near_m, k=k)[:, None] * qn
        rv, rf = gpytoolbox.point_cloud_to_mesh(q, qn, psr_depth=int(depth), psr_screening_weight=float(screening))
    return np.asarray(rv, dtype=np.float64), np.asarray(rf, dtype=np.int64)


def _survives_merging(v: np.ndarray, f: np.ndarray) -> bool:
    """Still a watertight surface with the same faces after merging coincident vertices
    and dropping degenerate faces (what ``simplify.clean_surface`` does)."""
    m = trimesh.Trimesh(v, f, process=True, validate=True)
    return len(m.faces) == len(f) and bool(m.is_watertight) and bool(m.is_winding_consistent)


def snap_offsets(q: np.ndarray, qn: np.ndarray, points: np.ndarray, normals: np.ndarray, *,
                 near_m: float = 0.004, k: int = 16, min_cos: float = 0.7) -> np.ndarray:
    """(Q,) m: for surface samples q (Q, 3) m with unit normals qn (Q, 3), the median signed
    distance along qn of the measured samples ``points`` (M, 3) m within ``near_m`` (the
    ``k`` nearest) whose unit ``normals`` (M, 3) agree with qn (cos > ``min_cos``); 0 where
    there are none (a wall's far side, facing the other way, never counts)."""
    dist, idx = cKDTree(points).query(q, k=int(k), distance_upper_bound=near_m)
    ok = np.isfinite(dist)
    j = np.where(ok, idx, 0)
    ok &= np.einsum("qkj,qj->qk", normals[j], qn) > min_cos
    t = np.einsum("qkj,qj->qk", points[j] - q[:, None, :], qn)
    t = np.where(ok, t, np.nan)
    out = np.zeros(len(q))
    has = ok.any(axis=1)
    out[has] = np.nanmedian(t[has], axis=1)
    return out
