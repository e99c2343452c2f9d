"""Probe plans (paper §5): which vertices the contact probe pokes, in which directions, how
deep, and where the range-flow cameras stand — from the mesh alone.

A plan is JSON-serialisable data: what a contact probe executes (``physcan.rig.ContactProbe``;
the virtual facility's ``VirtualContactProbe`` or a real rig) and what the bundle's manifest
records under ``plan.deformation``. Nothing here reads an object's truth.
"""
from __future__ import annotations

import numpy as np

from physcan.deformation.topology import check_level, support_vertices
from physcan.geometry.model import MultiresMesh


def plan_views(mesh: MultiresMesh, n_views: int = 2, distance_factor: float = 2.5) -> list:
    """Range-flow camera poses [{"position": [3], "target": [3]}] m: ``n_views`` around the front,
    30° above, at ``distance_factor`` × the mesh's bounding-box diagonal from its centre."""
    if not isinstance(n_views, (int, np.integer)) or n_views < 1:
        raise ValueError(f"n_views={n_views!r}; allowed: an int ≥ 1")
    v = mesh.vertices.astype(np.float64)
    centre = 0.5 * (v.min(0) + v.max(0))
    radius = distance_factor * float(np.linalg.norm(v.max(0) - v.min(0)))
    views = []
    for k in range(n_views):
        az = np.radians(-60.0 + 120.0 * (k + 0.5) / n_views) - np.pi / 2
        el = np.radians(30.0)
        pos = centre + radius * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        views.append({"position": pos.tolist(), "target": centre.tolist()})
    return views



def _cone_directions(normal, m, half_angle, rng):
    """m unit directions around the inward normal −n, spanning 3-space (a cone)."""
    n = -np.asarray(normal, dtype=np.float64)
    t1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    phi = 2 * np.pi * (np.arange(m) + rng.uniform(0, 1)) / m
    th = half_angle * rng.uniform(0.8, 1.2, m)
    d = np.cos(th)[:, None] * n + np.sin(th)[:, None] * (np.cos(phi)[:, None] * t1 + np.sin(phi)[:, None] * t2)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def plan_probes(mesh: MultiresMesh, *, seed: int = 0, level: int = 1, probe_level: int = 0,
                repeats: int = 8, holdout_fraction: float = 0.1, depth: float | None = None,
                half_angle_deg: float = 40.0, spoil_rate: float = 0.05, n_views: int = 2,
                flow_density: float = 3.0, support_tol: float | None = None,
                probe_fraction: float = 1.0) -> dict:
    """Which vertices to poke, in which directions, how deep (JSON-serialisable).

    Parameters
    ----------
    level : mesh level the Green's function is estimated at
    probe_level : level whose free vertices are probed (≤ level), ``repeats`` times each
    holdout_fraction : extra probes, as a fraction of the planned ones, for validation:
        half at unprobed vertices of ``level``, half in new directions at probed ones
    depth : m, target tip displacement (default 1 % of the diameter, at most 4 mm)
    spoil_rate : probability that a (non-holdout) probe slips or makes bad contact (a plan
        may instead list ``"spoil_ids"``: exactly those probes are spoiled, for benchmarks)
    flow_density : flow features per level-``level`` triangle
    probe_fraction : fraction in (0, 1] of the probe level's free vertices probed (a random
        subset; the rest are left to inference, as a rig short of time would)

    Raises
    ------
    ValueError
        On levels out of range, ``probe_level > level``, ``repeats`` < 4, or fractions
        outside [0, 1).
    """
    level = check_level(mesh, level)
    probe_level = check_level(mesh, probe_level, "probe_level")
    if probe_level > level:
        raise ValueError(f"probe_level={probe_level} > level={level}; probe at or below the model level")
    if not isinstance(repeats, (int, np.integer)) or repeats < 4:
        raise ValueError(f"repeats={repeats!r}; allowed: an int ≥ 4 (directions must span 3-space "
                         "and LTS needs M > 3)")
    for name, val in (("holdout_fraction", holdout_fraction), ("spoil_rate", spoil_rate)):
        if not 0 <= val < 1:
            raise ValueError(f"{name}={val!r}; allowed: [0, 1)")
    rng = np.random.default_rng(seed)
    fixed = support_vertices(mesh, level, support_tol)
    normals = mesh.vertex_normals(level)
    diam = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    depth = float(min(0.01 * diam, 4e-3) if depth is None else depth)
    if not depth > 0:
        raise ValueError(f"depth={depth!r} m; must be > 0")
    ha = np.radians(half_angle_deg)
    targets = np.setdiff1d(np.arange(mesh.level_vertex_counts[probe_level]), fixed)
    if not 0 < probe_fraction <= 1:
        raise ValueError(f"probe_fraction={probe_fraction!r}; allowed: (0, 1]")
    unprobed = np.zeros(0, dtype=np.int64)
    if probe_fraction < 1:
        pick = np.sort(rng.choice(len(targets), max(1, int(round(probe_fraction * len(targets)))),
                              replace=False))
        unprobed, targets = np.setdiff1d(targets, targets[pick]), targets[pick]
    probes = []
    for j in targets:
        for d in _cone_directions(normals[j], repeats, ha, rng):
            probes.append({"id": len(probes), "vertex": int(j), "direction": d.tolist(), "holdout": False})
    n_hold = int(round(holdout_fraction * len(probes)))
    odd = np.setdiff1d(np.arange(mesh.level_vertex_counts[probe_level], mesh.level_vertex_counts[level]), fixed)
    odd = np.union1d(odd, unprobed)
    for k in range(n_hold):
        pool = odd if (k % 2 == 0 and len(odd)) else targets
        j = int(pool[rng.integers(len(pool))])
        d = _cone_directions(normals[j], 1, ha * rng.uniform(0, 1), rng)[0]
        probes.append({"id": len(probes), "vertex": j, "direction": d.tolist(), "holdout": True})
    faces = mesh.level_faces[level]
    v = mesh.vertices[: mesh.level_vertex_counts[level]].astype(np.float64)
    edge = float(np.mean(np.linalg.norm(v[faces[:, 0]] - v[faces[:, 1]], axis=1)))
    return {"level": level, "probe_level": probe_level, "repeats": int(repeats), "depth_m": depth,
            "spoil_rate": float(spoil_rate), "fixed_vertices": fixed.tolist(), "probes": probes,
            "holdout": [p["id"] for p in probes if p["holdout"]], "views": plan_views(mesh, n_views),
            "flow_features": int(flow_density * len(faces)), "patch_radius_m": 1.5 * edge,
            "seed": int(seed)}
