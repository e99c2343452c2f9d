"""The rubbing probe: short forward-then-reverse strokes under force control (paper §6, Fig. 8).

The robot plans a straight path of ``path_length`` m through a mesh vertex in the mesh's
tangent plane. Executing it, the probe tip follows the TRUE surface (closest points to the
planned path, shifted by a per-rub registration error) at constant ``speed`` with the normal
force held near ``normal_force`` (a slow ripple of the force controller). The wrench on the
probe tip is, per sample,

    f = f_n [ n(x) − μ_e(x) u_m(x) ],   torque = 0,

with n the true surface normal and u_m the true direction of motion (the estimator only
knows the mesh normal, off by up to ~10° on a scanned mesh). Wrenches go through the 6-axis
``ForceSensor`` (1 kHz) with the bundle's sign convention (docs/bundle.md: the force the
probe applies to the object, i.e. −f); probe positions are recorded with encoder noise.
"""
from __future__ import annotations

import numpy as np

from physcan.bundle.records import ContactTextureRecords, RubRecord
from physcan.facility.instruments.force_sensor import ForceSensor
from physcan.facility.truth.texture import true_mu_e, true_surface_frame

REGISTRATION_STD_M = 3e-4      # per-rub contact-location error, tangential, m
POSITION_NOISE_M = 1e-5        # encoder noise of the recorded tip position, m
FORCE_RIPPLE = 0.03            # relative ripple of the normal-force controller
_PLAN_POINTS = 21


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
    u = np.linspace(-0.5, 0.5, _PLAN_POINTS) * path_length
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


def rubber_instruments(sensor: ForceSensor | None = None) -> dict:
    """The manifest ``instruments`` entries of the rubbing probe."""
    sensor = sensor or ForceSensor()
    return {"force_sensor": sensor.calibration(),
            "rubber": {"position_noise_m": POSITION_NOISE_M, "sample_rate_hz": sensor.rate_hz,
                       "tip": "rigid point probe"}}


def _stroke(obj, a, b, n_samples, registration, facing=None):
    """True contact positions and normals along the chord a → b (n_samples); the probe
    presses along −``facing`` (the planned mesh normal), so it touches the side of a thin
    wall that faces it, never the far side."""
    w = np.linspace(0.0, 1.0, max(_PLAN_POINTS, 41))
    chord = a[None] + w[:, None] * (b - a)[None] + registration[None]
    pts, nrm = true_surface_frame(obj, chord, facing)
    ws = np.linspace(0.0, 1.0, n_samples)
    P = np.stack([np.interp(ws, w, pts[:, j]) for j in range(3)], axis=1)
    N = np.stack([np.interp(ws, w, nrm[:, j]) for j in range(3)], axis=1)
    return P, N / np.linalg.norm(N, axis=1, keepdims=True)


def acquire_rubs(obj, mesh, plan: dict, *, seed: int, progress=None,
                 sensor: ForceSensor | None = None) -> tuple[ContactTextureRecords, dict]:
    """Execute ``plan`` (from ``plan_rubs`` / ``plan_rubs_at``) on the true object.

    Returns
    -------
    (ContactTextureRecords, instruments) : one RubRecord per planned rub (forward then
        reverse stroke; t (T,) s, position (T, 3) m, force_raw (T, 6) raw sensor units,
        stroke (T,) ±1) and the manifest ``instruments`` entries.
    """
    sensor = sensor or ForceSensor()
    speed, fn0 = float(plan["speed"]), float(plan["normal_force"])
    rubs = []
    n_rubs = len(plan["rub_ids"])
    mesh_normals = mesh.vertex_normals(-1)
    for i, (rid, v, path) in enumerate(zip(plan["rub_ids"], plan["vertices"], plan["paths"])):
        rng = np.random.default_rng([seed, int(rid), 17])
        path = np.asarray(path, dtype=np.float64)
        a, b = path[0], path[-1]
        length = float(np.linalg.norm(b - a))
        n_s = max(int(round(length / speed * sensor.rate_hz)), 8)
        d = (b - a) / length
        reg = rng.standard_normal(3) * REGISTRATION_STD_M
        P, N = _stroke(obj, a, b, n_s, reg, mesh_normals[int(v)])
        pos = np.concatenate([P, P[::-1]])
        nrm = np.concatenate([N, N[::-1]])
        stroke = np.concatenate([np.ones(n_s, np.int8), -np.ones(n_s, np.int8)])
        g = np.gradient(P, axis=0)
        vel = np.concatenate([g, -g[::-1]])
        um = vel - np.sum(vel * nrm, axis=1, keepdims=True) * nrm
        um /= np.maximum(np.linalg.norm(um, axis=1, keepdims=True), 1e-30)
        s = (pos - a) @ d
        mu_e = true_mu_e(obj, pos, s, seed=int(rng.integers(2 ** 31)))
        t = np.arange(2 * n_s) / sensor.rate_hz
        ripple = 1 + FORCE_RIPPLE * np.sin(2 * np.pi * 1.3 * t + rng.uniform(0, 2 * np.pi))
        f = (fn0 * ripple)[:, None] * (nrm - mu_e[:, None] * um)
        wrench = np.concatenate([-f, np.zeros_like(f)], axis=1)  # bundle convention: on the object
        raw = sensor.measure(wrench, rng)
        rec_pos = pos + rng.standard_normal(pos.shape) * POSITION_NOISE_M
        rubs.append(RubRecord(rub_id=int(rid), vertex=int(v), path=path, speed=speed,
                              normal_force=fn0, t=t, position=rec_pos, force_raw=raw,
                              stroke=stroke))
        if progress is not None and (i % 10 == 0 or i == n_rubs - 1):
            progress((i + 1) / max(n_rubs, 1), f"rub {i + 1}/{n_rubs}")
    return ContactTextureRecords(rubs=tuple(rubs)), rubber_instruments(sensor)
