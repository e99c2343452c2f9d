"""Free-space carving of a reconstructed solid by the range scanner's rays (paper §4).

Every range sample says more than where the surface is: the segment from the sensor to
the sample is empty (the visibility constraint of VRIP, Curless & Levoy 1996 §4, "space
carving"). Screened Poisson knows only the oriented samples, so where a region is seen
through but its walls are partly unseen — a pot's cavity behind its neck — it may close
the region with a lid and leave the cavity as a sealed bubble. Carving removes from the
Poisson solid every point that some ray has seen through:

1. per scan, a free-depth image: the depth of each trusted sample (support samples
   included: they carve the space between a tiger's legs), less ``margin_sigmas`` · σ(Z)
   (so noise never carves the seen surface); isolated dropouts among trusted samples
   may take their neighbours' smallest depth (``fill_dropouts``);
2. on a voxel grid over the solid, the free slack s(x) = the largest over views of (the
   smallest free depth of the 2×2 pixels around x's projection − x's depth), m (s > 0:
   seen through; the 2×2 minimum keeps rays from carving past a silhouette or past a lone
   too-deep return; ``window=1``: the pixel x projects into, see ``free_slack``). ``min_views=2`` takes the second largest instead (no single view
   carves): more robust, but on the pot it carved too little (raw RMS 1.44 vs 1.09 mm);
3. a morphological opening of {s > 0} (free space thinner than a few voxels is not trusted:
   it would drill handles), then the free region's surface by marching cubes (scikit-image,
   Lewiner et al. 2003) on s;
4. the exact Boolean difference solid − free region (manifold3d).

What no ray passes through keeps Poisson's closure: the result is the largest solid
consistent with every measurement ("visual hull" of the range data).
"""
from __future__ import annotations

import manifold3d
import numpy as np
from scipy import ndimage
from skimage.measure import marching_cubes

from physcan.geometry.measure import enclosed_volume
from physcan.geometry.simplify import as_manifold


def free_depth_image(scan, trusted: np.ndarray, *, margin_sigmas: float = 1.5, min_support: int = 3,
                     fill_dropouts: int = 0) -> np.ndarray:
    """(H, W) float64 m: how deep along the optical axis each pixel's ray is known empty
    (NaN where the pixel has no trusted sample).

    Parameters
    ----------
    scan : RangeScan
    trusted : (N,) bool, samples whose depth is believed (e.g. ``neighbors ≥ 5``: an outlier
        has no gated neighbours, a stray patch lies in front and carves less)
    margin_sigmas : float, the free depth stops this many σ(Z) short of the measured depth
    min_support : int, trusted samples needed in the pixel's 3×3 window (its own included)
    fill_dropouts : int, a pixel with no trusted sample but at least this many of its 8
        neighbours trusted takes their smallest depth (0: no filling)
    """
    h, w = (int(x) for x in scan.image_shape)
    depth = np.full((h + 2, w + 2), np.nan)
    px = np.asarray(scan.pixels)[trusted]
    depth[px[:, 0] + 1, px[:, 1] + 1] = np.asarray(scan.points)[trusted, 2]
    valid = np.isfinite(depth)
    support = sum(valid[1 + dr:h + 1 + dr, 1 + dc:w + 1 + dc].astype(np.int64)
                  for dr in (-1, 0, 1) for dc in (-1, 0, 1))
    d = np.where(support >= min_support, depth[1:h + 1, 1:w + 1], np.nan)
    if fill_dropouts > 0:
        # a dropout among trusted samples (a grazing pixel with no stereo match) would veto
        # every voxel projecting near it (``free_slack``'s 2×2 rule): a sheet of uncarved
        # voxels in the free space that the opening then grows into a lump. The ray is
        # given its nearest valid neighbours' smallest depth (conservative: it carves less)
        nbr = np.stack([depth[1 + dr:h + 1 + dr, 1 + dc:w + 1 + dc]
                        for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc])
        hole = ~valid[1:h + 1, 1:w + 1] & (support >= fill_dropouts)
        d[hole] = np.nanmin(nbr[:, hole], axis=0)
    sigma = scan.noise_m * (d / scan.reference_distance_m) ** 2
    return d - margin_sigmas * sigma


def free_slack(points: np.ndarray, scans: list, free_depths: list, min_views: int = 1,
               window: int = 2) -> np.ndarray:
    """(P,) float64 m: for points (P, 3) m in the world frame, the margin by which at least
    ``min_views`` views saw past them (the ``min_views``-th largest over views of free depth
    − the point's depth: no single view's error carves); −inf where fewer views did. A view's free depth at a point is the smallest over the 2×2 pixels around its
    projection (a voxel covers about a pixel), and counts only if all four are valid: no
    ray is trusted past a silhouette, nor a lone too-deep return.

    ``window=1`` takes the one pixel the point projects into instead (the ray through the
    voxel, as VRIP's range surface does not join samples across a depth discontinuity):
    the 2×2 minimum keeps a 1.5 mm voxel about two pixel footprints (at 0.8 m, 1.6 mm
    each) away from every silhouette, so the space under a body seen edge-on, between a
    tiger's legs, stayed uncarved 4–5 mm below its belly. Lone bad returns must then be
    kept out by ``free_depth_image``'s ``trusted`` and support tests and the opening; a
    cut up to half a pixel into a seen surface at a silhouette is undone by the samples
    (``reconstruct._reclose`` snaps the carved surface to them)."""
    if min_views not in (1, 2):
        raise ValueError(f"min_views={min_views!r}; allowed: 1 or 2")
    if window not in (1, 2):
        raise ValueError(f"window={window!r}; allowed: 1 (the pixel) or 2 (the 2×2 minimum)")
    p = np.asarray(points, dtype=np.float64)
    out = np.full(len(p), -np.inf)
    second = np.full(len(p), -np.inf) if min_views == 2 else None
    for scan, D in zip(scans, free_depths):
        pose = np.asarray(scan.pose, dtype=np.float64)
        K = np.asarray(scan.intrinsics, dtype=np.float64)
        q = (p - pose[:3, 3]) @ pose[:3, :3]
        z = q[:, 2]
        ok = z > 1e-6
        zs = np.where(ok, z, 1.0)
        u = K[0, 0] * q[:, 0] / zs + K[0, 1] * q[:, 1] / zs + K[0, 2]
        v = K[1, 1] * q[:, 1] / zs + K[1, 2]
        h, w = D.shape
        if window == 1:
            col, row = np.rint(u).astype(np.int64), np.rint(v).astype(np.int64)
            ok &= (row >= 0) & (row < h) & (col >= 0) & (col < w)
            r, c = row[ok], col[ok]
            d4 = D[r, c][None]
        else:
            col, row = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
            ok &= (row >= 0) & (row < h - 1) & (col >= 0) & (col < w - 1)
            r, c = row[ok], col[ok]
            d4 = np.stack([D[r, c], D[r + 1, c], D[r, c + 1], D[r + 1, c + 1]])
        s = np.full(len(p), -np.inf)
        with np.errstate(invalid="ignore"):
            dmin = d4.min(axis=0)  # NaN if any of the four is invalid
        s[ok] = np.where(np.isnan(dmin), -np.inf, dmin - z[ok])
        if min_views == 2:
            np.maximum(second, np.minimum(out, s), out=second)
        np.maximum(out, s, out=out)
    return out if min_views == 1 else second


def carve_free_space(v: np.ndarray, f: np.ndarray, scans: list, free_depths: list, *,
                     cell_m: float = 0.0015, opening_cells: int = 2, min_views: int = 1,
                     window: int = 2,
                     stats: dict | None = None):
    """The solid (v, f) less the space the scans saw through.

    Parameters
    ----------
    v : (V, 3) float m; f : (F, 3) int
        A closed, consistently oriented surface (it may have several shells, e.g. a sealed
        cavity as an inward-facing shell).
    scans : list of RangeScan; free_depths : their ``free_depth_image`` s
    cell_m : float, m, voxel size of the free-space grid
    opening_cells : int, free space thinner than about 2 · this many cells is not carved
    min_views : int, 1 or 2, views that must have seen through a point (see ``free_slack``)
    window : int, 1 or 2, pixels a view's free depth is taken over (see ``free_slack``)
    stats : dict, optional, filled with ``carved_m3`` (the volume removed) and ``free_voxels``

    Returns
    -------
    vertices (V', 3) float64 m, faces (F', 3) int64, the carved solid (all its shells),
    or the input unchanged when nothing inside the solid was seen through.
    """
    h = float(cell_m)
    lo = v.min(0) - 3 * h
    n = np.ceil((v.max(0) + 3 * h - lo) / h).astype(int) + 1
    axes = [lo[i] + h * np.arange(n[i]) for i in range(3)]
    X = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    s = free_slack(X, scans, free_depths, min_views, window).reshape(n)
    free = s > 0
    if opening_cells > 0:
        free = ndimage.binary_opening(free, iterations=int(opening_cells))
    free[[0, -1]] = free[:, [0, -1]] = free[:, :, [0, -1]] = False
    solid = _manifold(v, f)
    if stats is not None:
        stats.update(free_voxels=int(free.sum()), carved_m3=0.0)
    if not free.any():
        return v, f
    field = np.where(free, np.clip(s, h * 1e-3, 2 * h), -np.clip(-s, h * 1e-3, 2 * h))
    field[~free & (s > 0)] = -h  # opened away
    mv, mf, _, _ = marching_cubes(field, level=0.0, spacing=(h, h, h))
    mv = mv + lo
    region = _manifold(mv, mf[:, ::-1] if enclosed_volume(mv, mf) < 0 else mf)
    carved = solid - region
    out = carved.to_mesh()
    vv = np.asarray(out.vert_properties, dtype=np.float64)[:, :3]
    ff = np.asarray(out.tri_verts, dtype=np.int64)
    if stats is not None:
        stats["carved_m3"] = float(solid.volume() - carved.volume())
    return vv, ff


def _manifold(v, f) -> manifold3d.Manifold:
    man = as_manifold(v, f)
    if man.status() != manifold3d.Error.NoError:
        raise ValueError(f"carving needs a closed manifold surface; got {man.status()}")
    return man
