"""The rubbing probe: short forward-then-reverse strokes under force control (paper §6, Fig. 8).

The robot plans a straight path of ``path_length`` m through a mesh vertex in the mesh's
tangent plane (``physcan.plan.rubs``, which reads only the mesh). Executing it, the probe tip follows the TRUE surface (closest points to the
planned path, shifted by a per-rub registration error) at constant ``speed`` with the normal
force held near ``normal_force`` (a slow ripple of the force controller). The wrench on the
probe tip is, per sample,

    f = f_n [ n(x) − μ_e(x) u_m(x) ],   torque = 0,

with n the true surface normal and u_m the true direction of motion (the estimator only
knows the mesh normal, off by up to ~10° on a scanned mesh). Wrenches go through the 6-axis
``ForceSensor`` (1 kHz) with the bundle's sign convention (docs/bundle.md: the force the
probe applies to the object, i.e. −f); probe positions are recorded with encoder noise.

A rub whose true surface turns away from the commanded pressing axis (the planned mesh
normal) — a thin horn or fin of a scanned mesh, where the reconstructed normal is far from the
surface the tip finds — cannot be force-controlled: the force along the axis collapses and the
tip slides off. The probe reports it as not delivered (no record; ``not_delivered`` of the
instruments entry gives the rub id and why), as a rig that checks its contact would, instead of
writing a rub with ~0 N along the axis that the bundle check then refuses
(``contact_texture.preconditions``: median normal force within ×10 of the nominal).
"""
from __future__ import annotations

import numpy as np

from physcan.bundle.records import ContactTextureRecords, RubRecord
from physcan.facility.instruments.force_sensor import ForceSensor
from physcan.facility.truth.texture import true_mu_e, true_surface_frame
from physcan.plan.rubs import PLAN_POINTS as _PLAN_POINTS

REGISTRATION_STD_M = 3e-4      # per-rub contact-location error, tangential, m
POSITION_NOISE_M = 1e-5        # encoder noise of the recorded tip position, m
FORCE_RIPPLE = 0.03            # relative ripple of the normal-force controller
CONTACT_COS_MIN = 0.25         # median cos(true normal, commanded axis) below this: contact lost


def rubber_instruments(sensor: ForceSensor | None = None) -> dict:
    """The manifest ``instruments`` entries of the rubbing probe: the tip-position noise under
    its documented key ``probe_position.noise_std_m`` (docs/bundle.md; the older
    ``rubber.position_noise_m`` is still read, with a warning). A rub's positions share the
    samples file with its forces, whose ``t`` column is the clock (checked against
    ``force_sensor.rate_hz``), so no ``probe_position.rate_hz`` is claimed for them."""
    sensor = sensor or ForceSensor()
    return {"force_sensor": sensor.calibration(),
            "probe_position": {"noise_std_m": POSITION_NOISE_M},
            "rubber": {"sample_rate_hz": sensor.rate_hz, "tip": "rigid point probe"}}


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
    (ContactTextureRecords, instruments) : one RubRecord per delivered rub (forward then
        reverse stroke; t (T,) s, position (T, 3) m, force_raw (T, 6) raw sensor units,
        stroke (T,) ±1) and the manifest ``instruments`` entries. A planned rub whose true
        surface turns more than arccos(``CONTACT_COS_MIN``) from its commanded axis is not
        delivered (module docstring); ``instruments["rubber"]["not_delivered"]`` lists them.
    """
    sensor = sensor or ForceSensor()
    speed, fn0 = float(plan["speed"]), float(plan["normal_force"])
    rubs, lost = [], []
    n_rubs = len(plan["rub_ids"])

    def report(i):
        if progress is not None and (i % 10 == 0 or i == n_rubs - 1):
            progress((i + 1) / max(n_rubs, 1), f"rub {i + 1}/{n_rubs}")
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
        along = float(np.median(N @ mesh_normals[int(v)]))
        if not along >= CONTACT_COS_MIN:
            lost.append({"rub_id": int(rid), "vertex": int(v), "reason":
                         f"contact lost: median cos(surface normal, pressing axis) {along:.2f} "
                         f"< {CONTACT_COS_MIN:g}"})
            report(i)
            continue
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
        report(i)
    inst = rubber_instruments(sensor)
    if lost:
        inst["rubber"]["not_delivered"] = lost
    return ContactTextureRecords(rubs=tuple(rubs)), inst


class VirtualRubbingProbe:
    """The facility's rubbing probe on ``obj`` as a :class:`physcan.rig.RubbingProbe`:
    ``acquire(plan)`` runs :func:`acquire_rubs` with this probe's ``seed`` and ``sensor``;
    ``not_delivered`` collects the rubs it could not deliver over all its plans."""

    def __init__(self, obj, mesh, *, seed: int, sensor: ForceSensor | None = None, progress=None):
        self.obj, self.mesh, self.seed, self.sensor, self.progress = obj, mesh, int(seed), sensor, progress
        self.not_delivered: list[dict] = []

    def acquire(self, plan: dict) -> tuple[ContactTextureRecords, dict]:
        recs, inst = acquire_rubs(self.obj, self.mesh, plan, seed=self.seed, sensor=self.sensor,
                                  progress=self.progress)
        self.not_delivered += inst["rubber"].get("not_delivered", [])
        return recs, inst


def plan_and_acquire_explored(obj, mesh, *, seed: int, budget: int | None = None, progress=None,
                              holdout_fraction: float = 0.1, **options):
    """Active exploration as a drop-in for the scan pipeline's plan + acquire of rubs.

    Parameters
    ----------
    obj : VirtualObject (read only by the virtual rubber); mesh : MultiresMesh
    seed : int; budget : int, maximum number of rubs (default: the vertex count of mesh
        level 0, the same number of rubs as the default ``plan_rubs``)
    progress : callable(fraction, message) or None
    holdout_fraction : share of the rubs the plan holds out for ``validate_contact_texture``
    options : further keyword arguments of ``explore_contact_texture``

    Returns
    -------
    (ContactTextureRecords, plan dict (JSON-serialisable, ``mode = "active"``, with
    ``holdout``), instruments dict (the manifest entries of the rubbing probe))
    """
    from physcan.contact_texture.explore import explore_contact_texture, explored_plan

    budget = int(mesh.level_vertex_counts[0]) if budget is None else int(budget)
    rig = VirtualRubbingProbe(obj, mesh, seed=seed)
    recs = explore_contact_texture(mesh, rig, seed=seed, budget=budget, progress=progress, **options)
    plan = explored_plan(recs, seed=seed, holdout_fraction=holdout_fraction)
    plan["budget"] = budget
    inst = rubber_instruments()
    if rig.not_delivered:
        inst["rubber"]["not_delivered"] = rig.not_delivered
    return recs, plan, inst
