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
from ...geometry.model import MultiresMesh
from ..objects.virtual_object import VirtualObject
from ..truth.elasticity import _expand, fem_system, hat_load_matrix
from ..truth.fem import solve_static
from .force_sensor import ForceSensor
from .range_flow import flow_calibration, observe_flow, prepare_flow

REST_S, RAMP_S, HOLD_S = 0.1, 0.2, 0.3     # probe time series, s
POSITION_RATE_HZ = 100.0
POSITION_NOISE_M = 5e-5                     # per axis, CMS arm
LEVER_M = 0.12                              # sensor origin behind the tip, along −d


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
    """Execute ``plan`` (from ``physcan.plan.probes.plan_probes``) on the truth.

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


class VirtualContactProbe:
    """The facility's contact probe and range-flow cameras on ``obj`` as a
    :class:`physcan.rig.ContactProbe`: ``acquire(plan)`` runs :func:`acquire_probes` with this
    probe's ``seed``, ``progress`` and further keyword arguments (``force_sensor``, noise
    settings, ``truth_log``)."""

    def __init__(self, obj: VirtualObject, mesh: MultiresMesh, *, seed: int, progress=None, **options):
        self.obj, self.mesh, self.seed, self.progress, self.options = obj, mesh, int(seed), progress, options

    def acquire(self, plan: dict) -> tuple[DeformationRecords, dict]:
        return acquire_probes(self.obj, self.mesh, plan, seed=self.seed, progress=self.progress,
                              **self.options)
