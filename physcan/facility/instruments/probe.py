"""The contact probe of the virtual facility: poke vertices, record force and position (§5).

The robot pushes its probe into vertex j of the probe level along a planned direction d
until the tip has moved ``depth`` (a ramp, then a hold); the 6-axis wrist sensor records the
wrench at 1 kHz, the arm the tip position at 100 Hz, and the range-flow cameras the surface
at the hold. The probe's contact is the level-``level`` hat load of the vertex (the paper's
traction), so the truth it excites is exactly ``true_greens_function``. Spoiled probes
(slip, bad contact) record a force that is not the one the surface received.

Truth-side units: forces N, displacements m, tractions Pa.
"""
from __future__ import annotations

import numpy as np

from ...bundle.records import DeformationRecords, ProbeRecord
from ...deformation.topology import check_level, support_vertices
from ...geometry.model import MultiresMesh
from ..objects.virtual_object import VirtualObject
from ..truth.elasticity import _expand, fem_system, hat_load_matrix
from ..truth.fem import solve_static
from .force_sensor import ForceSensor
from .range_flow import flow_calibration, observe_flow, plan_views, prepare_flow

REST_S, RAMP_S, HOLD_S = 0.1, 0.2, 0.3     # probe time series, s
POSITION_RATE_HZ = 100.0
POSITION_NOISE_M = 5e-5                     # per axis, CMS arm
LEVER_M = 0.12                              # sensor origin behind the tip, along −d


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


_FIELDS: dict = {}


def _unit_fields(obj, mesh, level, verts, system, B, areas, report):
    """Per vertex: unit-force nodal fields (3Nn, 3) m/N and the hat-averaged tip response
    (3, 3) m/N. The last object/mesh's fields are kept, so repeated scans skip the solves."""
    key = (id(obj), id(mesh), level, verts)
    if key in _FIELDS:
        return _FIELDS[key][2]
    fields = {}
    for k, j in enumerate(verts):
        cols = _expand(B[:, [j]]).toarray() / areas[j]
        u = solve_static(system, cols)
        fields[j] = (u, (_expand(B[:, [j]]).T @ u) / areas[j])
        if k % 10 == 0:
            report(0.5 * k / len(verts), f"deformation: FEM responses {k}/{len(verts)}")
    _FIELDS.clear()
    _FIELDS[key] = (obj, mesh, fields)          # holding obj and mesh keeps their ids unique
    return fields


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


def _ramp(t):
    s = np.clip((t - REST_S) / RAMP_S, 0.0, 1.0)
    return s * s * (3 - 2 * s)


def _rotate(v, rng, lo, hi):
    axis = rng.standard_normal(3)
    axis /= np.linalg.norm(axis)
    a = rng.uniform(lo, hi)
    return v * np.cos(a) + np.cross(axis, v) * np.sin(a) + axis * axis.dot(v) * (1 - np.cos(a))


def acquire_probes(obj: VirtualObject, mesh: MultiresMesh, plan: dict, *, seed: int,
                   progress=None, force_sensor: ForceSensor | None = None,
                   flow_noise_std: float = 2e-4, patches_per_view: float = 0.1,
                   max_force: float = 20.0, truth_log: dict | None = None):
    """Execute ``plan`` (from ``plan_probes``) on the truth.

    truth_log : dict, optional
        Filled with ``spoiled`` (probe ids that slipped or made bad contact) for grading;
        this is truth and is not written to the bundle.

    Returns
    -------
    DeformationRecords, dict
        The raw records (force in raw sensor units, positions in m, flows float32 in m) and
        the manifest ``instruments`` entries ``force_sensor``, ``probe``, ``range_flow``.
    """
    sensor = force_sensor or ForceSensor()
    rng = np.random.default_rng(seed)
    level = int(plan["level"])
    report = progress or (lambda f, msg: None)
    report(0.0, "deformation: assembling FEM truth")
    system = fem_system(obj)
    B = hat_load_matrix(obj, mesh, level)
    areas = mesh.vertex_areas(level)
    verts = sorted({p["vertex"] for p in plan["probes"]})
    fields = _unit_fields(obj, mesh, level, tuple(verts), system, B, areas, report)
    setup = prepare_flow(obj, plan["views"], n_features=plan["flow_features"],
                         patch_radius=plan["patch_radius_m"], seed=int(seed) + 1)
    tf = np.arange(0.0, REST_S + RAMP_S + HOLD_S, 1.0 / sensor.rate_hz)
    tp = np.arange(0.0, REST_S + RAMP_S + HOLD_S, 1.0 / POSITION_RATE_HZ)
    x = mesh.vertices.astype(np.float64)
    records, spoiled = [], []
    forced = plan.get("spoil_ids")
    forced = None if forced is None else set(int(i) for i in forced)
    for k, pr in enumerate(plan["probes"]):
        j, d = pr["vertex"], np.asarray(pr["direction"], dtype=np.float64)
        u_nodes, C = fields[j]
        F = d * min(plan["depth_m"] / np.linalg.norm(C @ d), max_force)
        applied, slide = F, np.zeros(3)
        spoil = rng.random() < plan["spoil_rate"] if forced is None else int(pr["id"]) in forced
        if not pr["holdout"] and spoil:
            spoiled.append(int(pr["id"]))
            if rng.random() < 0.5:   # slip: the tip slides, the surface takes a different load
                applied = _rotate(F, rng, 0.6, 1.4) * rng.uniform(0.5, 1.5)
                slide = 0.5 * plan["depth_m"] * rng.standard_normal(3)
            else:                    # bad contact: the probe snags, the surface takes a fraction
                applied = F * rng.uniform(0.15, 0.5)
        wrench = np.concatenate([F, np.cross(LEVER_M * d, F)])
        force_raw = sensor.measure(_ramp(tf)[:, None] * wrench, rng)
        tip = C @ applied + slide
        pos = x[j] + _ramp(tp)[:, None] * tip + POSITION_NOISE_M * rng.standard_normal((len(tp), 3))
        flows = observe_flow(setup, u_nodes @ applied, rng, noise_std=flow_noise_std,
                             patches_per_view=patches_per_view, outlier_magnitude=plan["depth_m"])
        records.append(ProbeRecord(probe_id=int(pr["id"]), vertex=int(j), direction=d, force_t=tf,
                                   force_raw=force_raw, position_t=tp, position=pos, flows=flows))
        if k % 50 == 0:
            report(0.5 + 0.5 * k / len(plan["probes"]), f"deformation: probe {k}/{len(plan['probes'])}")
    if truth_log is not None:
        truth_log["spoiled"] = spoiled
    report(1.0, "deformation: acquired")
    recs = DeformationRecords(level=level, probe_level=int(plan["probe_level"]),
                              fixed_vertices=np.asarray(plan["fixed_vertices"], dtype=np.int64),
                              probes=tuple(records))
    instruments = {"force_sensor": sensor.calibration(),
                   "probe": {"position_rate_hz": POSITION_RATE_HZ, "position_noise_std_m": POSITION_NOISE_M,
                             "rest_s": REST_S, "ramp_s": RAMP_S, "hold_s": HOLD_S, "lever_m": LEVER_M},
                   "range_flow": flow_calibration(flow_noise_std, plan["views"])}
    return recs, instruments
