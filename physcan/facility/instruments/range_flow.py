"""Stereo range-flow of the virtual facility (paper §5, "Measurement").

Surface features are fixed points on the true surface (texture); a camera sees a feature if
it faces the camera (back-face test) and the line of sight is free (ray cast against the
true surface). Each observed flow vector is (start on the undeformed surface, 3-D
displacement) with Gaussian noise; mismatches in stereo or optical flow appear as
*consistent outlier patches*: every vector in a disc of the image gets the same wrong vector.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from ...bundle.records import FlowView
from ..objects.virtual_object import VirtualObject
from ..truth.elasticity import surface_weights


@dataclass(frozen=True, eq=False)
class FlowSetup:
    """Features seen by each view: ``starts[v]`` (K_v, 3) m and interpolation ``weights[v]``
    (K_v, Nn) csr from tet nodes; ``patch_radius`` m of an outlier patch."""

    starts: tuple
    weights: tuple
    patch_radius: float


def prepare_flow(obj: VirtualObject, views: list, *, n_features: int, patch_radius: float,
                 seed: int) -> FlowSetup:
    """Scatter ``n_features`` texture features on the true surface and find what each view sees."""
    surf = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
    rng = np.random.default_rng(seed)
    # area-weighted uniform samples with an explicit generator (bit-identical per seed)
    a = surf.area_faces / surf.area
    tri = rng.choice(len(a), size=int(n_features), p=a)
    r = rng.random((int(n_features), 2))
    flip = r.sum(1) > 1
    r[flip] = 1 - r[flip]
    t = surf.triangles[tri]
    pts = t[:, 0] + r[:, :1] * (t[:, 1] - t[:, 0]) + r[:, 1:] * (t[:, 2] - t[:, 0])
    nrm = surf.face_normals[tri]
    scale = float(np.linalg.norm(np.ptp(obj.surface_vertices, axis=0)))
    starts, weights = [], []
    for view in views:
        cam = np.asarray(view["position"], dtype=np.float64)
        to_cam = cam - pts
        dist = np.linalg.norm(to_cam, axis=1)
        dirs = to_cam / dist[:, None]
        facing = np.einsum("ij,ij->i", nrm, dirs) > 0.15
        idx = np.flatnonzero(facing & (pts[:, 2] > 1e-3 * scale))
        origins = pts[idx] + 1e-4 * scale * nrm[idx]
        hit = surf.ray.intersects_any(origins, dirs[idx])
        vis = idx[~hit]
        starts.append(pts[vis])
        weights.append(surface_weights(obj, pts[vis]))
    return FlowSetup(tuple(starts), tuple(weights), float(patch_radius))


def observe_flow(setup: FlowSetup, u_nodes: np.ndarray, rng: np.random.Generator, *,
                 noise_std: float = 2e-4, patches_per_view: float = 0.1,
                 outlier_magnitude: float = 3e-3) -> tuple:
    """Flow vectors of one deformed state.

    Parameters
    ----------
    u_nodes : (3Nn,) m, true nodal displacement (node-major)
    noise_std : m, per component
    patches_per_view : mean number (Poisson) of outlier patches per view
    outlier_magnitude : m, typical size of a patch's wrong displacement

    Returns
    -------
    tuple of FlowView, float32 arrays
    """
    U = np.asarray(u_nodes, dtype=np.float64).reshape(-1, 3)
    out = []
    for k, (start, W) in enumerate(zip(setup.starts, setup.weights)):
        disp = W @ U + noise_std * rng.standard_normal((len(start), 3))
        for _ in range(rng.poisson(patches_per_view) if len(start) else 0):
            c = start[rng.integers(len(start))]
            inside = np.linalg.norm(start - c, axis=1) < setup.patch_radius
            wrong = rng.standard_normal(3)
            wrong *= outlier_magnitude * rng.uniform(0.5, 2.0) / np.linalg.norm(wrong)
            disp[inside] = wrong + noise_std * rng.standard_normal((int(inside.sum()), 3))
        out.append(FlowView(view=k, start=start.astype(np.float32), displacement=disp.astype(np.float32)))
    return tuple(out)


def flow_calibration(noise_std: float, views: list) -> dict:
    """The manifest entry ``instruments.range_flow``."""
    return {"noise_std": float(noise_std), "views": views, "model": "trinocular stereo range-flow"}


__all__ = ["prepare_flow", "observe_flow", "flow_calibration", "FlowSetup"]
