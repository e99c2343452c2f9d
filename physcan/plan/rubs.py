"""Rub plans (paper §6): where the rubbing probe strokes, from the mesh alone.

A plan is JSON-serialisable data — it is what the robot executes (``physcan.rig.RubbingProbe``)
and what the bundle's manifest records under ``plan.contact_texture``. Nothing here reads an
object's truth; the virtual facility's rubber and a real rig execute the same plans.
"""
from __future__ import annotations

import numpy as np

#: Points of a planned path polyline (a straight stroke through the vertex).
PLAN_POINTS = 21


def _tangent_directions(normals: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    ref = np.where(np.abs(normals[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    t1 = np.cross(normals, ref)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    t2 = np.cross(normals, t1)
    ang = rng.uniform(0, np.pi, len(normals))
    return np.cos(ang)[:, None] * t1 + np.sin(ang)[:, None] * t2


def plan_rubs_at(mesh, vertices, *, seed: int = 0, first_rub_id: int = 0, path_length=0.01,
                 speed=0.01, normal_force=0.5, holdout=(), directions=None) -> dict:
    """A rub plan for an arbitrary list of vertex ids (finest-level numbering; repeats allowed).

    ``directions`` (R, 3), optional: the wanted path direction per rub (e.g. across a
    suspected region boundary), projected onto the mesh tangent plane; rows of zeros (or a
    direction along the normal) keep the default random tangent direction.

    Returns the JSON-serialisable plan: ``rub_ids``, ``vertices``, ``paths`` (R, 21, 3) m
    (straight, centred on the vertex, in the mesh tangent plane), ``speed`` m/s,
    ``normal_force`` N, ``path_length`` m, ``holdout`` (rub ids).
    """
    verts = np.asarray(vertices, dtype=np.int64).ravel()
    nv = len(mesh.vertices)
    if len(verts) and (verts.min() < 0 or verts.max() >= nv):
        raise ValueError(f"vertices contain ids outside 0…{nv - 1}")
    for name, val in (("path_length", path_length), ("speed", speed), ("normal_force", normal_force)):
        if not (np.isfinite(val) and val > 0):
            raise ValueError(f"{name}={val!r}; must be a finite number > 0 (SI units)")
    normals = mesh.vertex_normals(-1)[verts]
    dirs = _tangent_directions(normals, np.random.default_rng([seed, first_rub_id]))
    if directions is not None:
        want = np.asarray(directions, dtype=np.float64).reshape(len(verts), 3)
        want = want - np.sum(want * normals, axis=1, keepdims=True) * normals
        size = np.linalg.norm(want, axis=1, keepdims=True)
        dirs = np.where(size > 1e-9, want / np.maximum(size, 1e-30), dirs)
    c = np.asarray(mesh.vertices, dtype=np.float64)[verts]
    u = np.linspace(-0.5, 0.5, PLAN_POINTS) * path_length
    paths = c[:, None, :] + u[None, :, None] * dirs[:, None, :]
    return {"rub_ids": list(range(first_rub_id, first_rub_id + len(verts))),
            "vertices": [int(v) for v in verts], "paths": paths.tolist(),
            "speed": float(speed), "normal_force": float(normal_force),
            "path_length": float(path_length), "holdout": [int(h) for h in holdout]}


def plan_rubs(mesh, *, seed=0, level=0, path_length=0.01, speed=0.01, normal_force=0.5,
              holdout_fraction=0.1) -> dict:
    """One rub at every vertex of mesh level ``level``; a random ``holdout_fraction`` of the
    rubs is held out for validation. See ``plan_rubs_at`` for the plan fields."""
    if not 0 <= holdout_fraction < 1:
        raise ValueError(f"holdout_fraction={holdout_fraction!r}; allowed: [0, 1)")
    nv = mesh.level_vertex_counts[level]
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout_fraction * nv))
    hold = np.sort(rng.choice(nv, n_hold, replace=False)) if n_hold else []
    plan = plan_rubs_at(mesh, np.arange(nv), seed=seed, path_length=path_length, speed=speed,
                        normal_force=normal_force, holdout=hold)
    plan["level"] = int(level)
    return plan


