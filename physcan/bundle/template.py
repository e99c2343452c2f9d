"""A kit for rig owners: a minimal valid bundle per modality, every field explained.

``write_template(modality, out)`` writes a small bundle (format 1.0, the exact NPY/PLY
files a rig writes by hand) on a subdivided octahedron of radius 5 cm resting on z = 0,
with made-up but plausible measurements that pass ``physcan bundle validate`` with no
error, plus ``README.md`` inside it explaining each file and field (carried along as an
extra file). Replace the numbers with your rig's; keep the shapes, units and signs.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from physcan.bundle.records import (ContactTextureRecords, DeformationRecords, FlowView,
                                    GeometryRecords, PingRecord, ProbeRecord, RubRecord,
                                    ScanBundle, SoundRecords)
from physcan.modalities import PARTS

#: What a template is made for: the geometry alone or with one modality (``physcan.modalities.PARTS``).
MODALITIES = PARTS
RADIUS_M = 0.05
FORCE_NOISE = [0.005, 0.005, 0.005, 2e-4, 2e-4, 2e-4]
POSITION_NOISE_M = 1e-5

README = """# A template scan bundle ({modality})

Written by `physcan bundle template --modality {modality}`; the format is docs/bundle.md.
Every number here is made up but plausible: replace them with your rig's, keep shapes,
units (SI) and signs. Check with `physcan bundle validate DIR`, then `physcan fit DIR --out M.glb`.

- `bundle.json`: the manifest. `units` must be exactly the SI strings; `frame` is z up with
  the object resting on z = `support_plane_z`; `created_by.facility` is `real` for a rig
  (`simulated` for another simulator); `instruments` holds each sensor's calibration:
  `force_sensor.gain`/`bias` (raw = gain · true + bias, 6 channels Fx Fy Fz Tx Ty Tz),
  `force_sensor.noise_std` (σ per channel, N and N·m), `probe_position.noise_std_m` (σ of a
  tip coordinate, m), `microphone.gain_pa_per_full_scale` (Pa at digital full scale).
- `geometry/level_0.ply`, `level_1.ply`: the mesh, coarsest first; level 1 is level 0
  subdivided 1:4, its first vertices are level 0's. Vertex ids everywhere are rows of the
  finest level.
{parts}"""

PARTS = {
    "deformation": """- `deformation/probes.csv`: one line per push: `vertex` pushed, unit push direction
  `dir_x..dir_z` (into the object), a force log `t, Fx..Tz` (raw sensor units at
  `force_sensor.rate_hz`; the force the probe applies to the object: pressing down gives
  Fz < 0): a rest at ~0 N, the push, then a steady hold to the end of the log (the fit finds
  the three from the force series itself; `instruments.probe.rest_s`/`ramp_s` are not read),
  tip positions `t, x, y, z` (m) on the same clock, and range-flow files (K, 6):
  `x0 y0 z0` on the undeformed surface and the displacement `dx dy dz` (m) at the hold.
- `deformation/fixed_vertices.csv`: vertex ids held by the fixture (here the bottom one).
""",
    "contact_texture": """- `contact_texture/rubs.csv`: one line per rub: `vertex` it is centred on, commanded
  `speed_m_s` and `normal_force_n`, the planned path polyline (P, 3) m and the samples
  (T, 11): `t, x, y, z, Fx..Tz, stroke` — the tip position (m), the raw wrench the probe
  applies to the object (pressing in: along the outward normal < 0), stroke +1 forward
  and −1 back along the same path. At least one sample per 0.1 mm of path per stroke
  (here 10 mm/s at 1 kHz: 10 per 0.1 mm).
""",
    "sound": """- `sound/pings.csv`: one line per strike: `vertex` struck, `repeat` index, nominal
  `impulse_n_s` (N·s) and a 16-bit mono PCM WAV at `sound.sample_rate_hz`, the strike
  starting at `instruments.pinger.trigger_s` (an error if it lies before it or more than
  10 ms after it); `sound/background.wav`: the room with no strike, same gain (required: a
  silent WAV if you have none).
""",
}


def octahedron(radius: float = RADIUS_M):
    """Vertices (18, 3) m of a subdivided octahedron resting on z = 0, faces per level."""
    v0 = radius * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                           dtype=np.float64) + [0.0, 0.0, radius]
    f0 = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                   [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]], dtype=np.int64)
    edges = np.unique(np.sort(np.concatenate([f0[:, [0, 1]], f0[:, [1, 2]], f0[:, [2, 0]]]), 1), axis=0)
    mid = {tuple(e): 6 + i for i, e in enumerate(edges)}
    m = lambda a, b: mid[(min(a, b), max(a, b))]  # noqa: E731
    f1 = np.array([t for a, b, c in f0 for t in ([a, m(a, b), m(c, a)], [m(a, b), b, m(b, c)],
                                                  [m(c, a), m(b, c), c], [m(a, b), m(b, c), m(c, a)])])
    return np.vstack([v0, 0.5 * (v0[edges[:, 0]] + v0[edges[:, 1]])]), (f0, f1), mid


def _rub(rng, vertex, centre, normal, tangent):
    """One rub at ``centre``: 10 mm at 10 mm/s, 1 kHz, μ ≈ 0.3 with a little roughness."""
    n_s, fn = 1000, 0.5
    s = np.linspace(-0.005, 0.005, n_s)
    path = centre + np.linspace(-0.005, 0.005, 11)[:, None] * tangent
    pos = centre + np.concatenate([s, s[::-1]])[:, None] * tangent
    stroke = np.concatenate([np.ones(n_s), -np.ones(n_s)])
    mu = 0.3 + 0.01 * np.sin(2 * np.pi * np.concatenate([s, s[::-1]]) / 1e-3)
    on_object = -fn * normal + (fn * mu * stroke)[:, None] * tangent   # friction on the object: along the motion
    raw = np.hstack([on_object, np.zeros((2 * n_s, 3))]) + rng.standard_normal((2 * n_s, 6)) * FORCE_NOISE
    return RubRecord(rub_id=0, vertex=vertex, path=path, speed=0.01, normal_force=fn,
                     t=np.arange(2 * n_s) / 1000.0, position=pos + rng.standard_normal(pos.shape) * POSITION_NOISE_M,
                     force_raw=raw, stroke=stroke.astype(np.int8))


def _probe(rng, probe_id, vertex, x, direction, surface):
    """One 1 N push along the unit ``direction`` at ``x``: 0.1 s rest, 0.2 s ramp, 0.3 s
    hold (1 mm of travel); one flow view seeing the points ``surface`` (K, 3) m."""
    t = np.arange(600) / 1000.0
    load = np.clip((t - 0.1) / 0.2, 0, 1)
    force = np.hstack([load[:, None] * direction, np.zeros((600, 3))]) + rng.standard_normal((600, 6)) * FORCE_NOISE
    tp = np.arange(60) / 100.0
    tip = x + (np.clip((tp - 0.1) / 0.2, 0, 1) * 1e-3)[:, None] * direction
    start = surface + rng.standard_normal(surface.shape) * 1e-4
    disp = 1e-3 * np.exp(-np.sum((start - x) ** 2, axis=1) / 2e-4)[:, None] * direction
    return ProbeRecord(probe_id=probe_id, vertex=vertex, direction=direction, force_t=t, force_raw=force,
                       position_t=tp, position=tip, flows=(FlowView(view=0, start=start, displacement=disp),))


def template_bundle(modality: str, seed: int = 0) -> ScanBundle:
    """The template ScanBundle for ``modality`` (one of ``MODALITIES``; geometry is always in)."""
    if modality not in MODALITIES:
        raise ValueError(f"modality={modality!r}; allowed: {', '.join(MODALITIES)}")
    rng = np.random.default_rng(seed)
    v, faces, mid = octahedron()
    top = mid[(0, 4)]                                   # a vertex on an upper edge
    normal = np.array([1.0, 0.0, 1.0]) / np.sqrt(2)     # the outward normal there
    tangent = np.array([0.0, 1.0, 0.0])
    inst = {"force_sensor": {"rate_hz": 1000.0, "gain": [1.0] * 6, "bias": [0.0] * 6, "noise_std": FORCE_NOISE},
            "probe_position": {"rate_hz": 100.0, "noise_std_m": POSITION_NOISE_M}}
    man = {"schema": "physcan-bundle", "schema_version": "1.0",
           "object": {"name": f"template-{modality}", "description": "physcan bundle template"},
           "units": {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
                     "pressure": "Pa", "mass": "kg", "angle": "rad"},
           "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
           "created_by": {"software": "physcan bundle template", "facility": "real", "seed": None},
           "instruments": inst, "plan": {}}
    parts: dict = {}
    if modality == "contact_texture":
        parts["contact_texture"] = ContactTextureRecords(rubs=(_rub(rng, top, v[top], normal, tangent),))
    elif modality == "deformation":
        inst["probe"] = {"rest_s": 0.1, "ramp_s": 0.2}
        inst["range_flow"] = {"views": [0]}
        # eight pushes in a cone about the inward normal, as a rig would: the vertex's 3×3
        # response is identifiable, and an output needs rank + 2 = 5 kept pushes after the
        # robust fit drops up to 3 of 8 (with four, every output was filled and U came out 0)
        side = np.cross(normal, tangent)
        phi = 2 * np.pi * np.arange(8) / 8
        dirs = [-normal + 0.5 * (np.cos(a) * tangent + np.sin(a) * side) for a in phi]
        centroids = v[faces[1]].mean(axis=1)           # flow seen on every triangle
        probes = tuple(_probe(rng, i, top, v[top], d / np.linalg.norm(d), centroids) for i, d in enumerate(dirs))
        parts["deformation"] = DeformationRecords(level=1, probe_level=1, fixed_vertices=np.array([5]),
                                                  probes=probes)
    elif modality == "sound":
        fs, T = 8000, 4000
        t = np.arange(T) / fs
        ring = np.where(t >= 0.01, 0.3 * np.exp(-20 * (t - 0.01)) * np.sin(2 * np.pi * 700 * (t - 0.01)), 0)
        audio = lambda x: np.round(np.clip(x, -1, 1 - 2 ** -15) * 32768) / 32768  # noqa: E731
        inst["microphone"] = {"sample_rate_hz": float(fs), "bits": 16, "gain_pa_per_full_scale": 2.0}
        inst["pinger"] = {"trigger_s": 0.01, "pulse_width_s": 1e-4}
        pings = tuple(PingRecord(ping_id=i, vertex=top, repeat=i, impulse=1e-3,
                                 audio=audio(ring + 1e-3 * rng.standard_normal(T))) for i in range(2))
        parts["sound"] = SoundRecords(sample_rate=float(fs), pings=pings,
                                      background=audio(1e-3 * rng.standard_normal(T)))
    readme = README.format(modality=modality, parts=PARTS.get(modality, "")).encode("utf-8")
    return ScanBundle(manifest=man, geometry=GeometryRecords(level_vertices=v, level_faces=faces, source="user-mesh"),
                      extra={"README.md": readme}, **parts)


def write_template(modality: str, out: str | Path, seed: int = 0) -> Path:
    """Write the template bundle for ``modality`` to ``out`` (a directory or ``.zip``)."""
    from physcan.bundle.write import write_bundle
    return write_bundle(template_bundle(modality, seed), out)
