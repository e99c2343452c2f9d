"""The in-memory scan bundle: raw measurements, exactly as a rig recorded them.

Calibration is recorded, not applied: readers return raw sensor values and each
estimator applies ``instruments`` calibration (see ``calibration.py``). Vertex ids refer
to the bundle's registration mesh (the finest level in ``geometry``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class GeometryRecords:
    """level_vertices (V_L, 3) float64 m; level_faces: tuple of (F_l, 3) int64, coarsest first;
    source: "reconstructed" | "simplified-truth" | "user-mesh"; vertex_colors (V_L, 3) or None."""

    level_vertices: np.ndarray
    level_faces: tuple
    source: str
    vertex_colors: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class FlowView:
    """Range-flow vectors seen from one viewpoint: start (K, 3) m on the undeformed
    surface, displacement (K, 3) m."""

    view: int
    start: np.ndarray
    displacement: np.ndarray


@dataclass(frozen=True, eq=False)
class ProbeRecord:
    """One probe action: vertex id, planned unit direction (3,), force/torque sensor
    samples at its rate (force_t (T,) s, force_raw (T, 6) raw sensor units: Fx Fy Fz Tx Ty Tz),
    probe tip positions (position_t (S,) s, position (S, 3) m), flows at steady state."""

    probe_id: int
    vertex: int
    direction: np.ndarray
    force_t: np.ndarray
    force_raw: np.ndarray
    position_t: np.ndarray
    position: np.ndarray
    flows: tuple = ()


@dataclass(frozen=True, eq=False)
class DeformationRecords:
    """level: mesh level the Green's function is estimated at; probe_level: level probed;
    fixed_vertices (n_f,) int64; probes: tuple of ProbeRecord."""

    level: int
    probe_level: int
    fixed_vertices: np.ndarray
    probes: tuple


@dataclass(frozen=True, eq=False)
class RubRecord:
    """One rub: vertex id, planned path (P, 3) m, speed m/s, nominal normal force N;
    samples t (T,) s, probe position (T, 3) m, force_raw (T, 6) raw sensor units,
    stroke (T,) int8: +1 forward, −1 reverse."""

    rub_id: int
    vertex: int
    path: np.ndarray
    speed: float
    normal_force: float
    t: np.ndarray
    position: np.ndarray
    force_raw: np.ndarray
    stroke: np.ndarray


@dataclass(frozen=True, eq=False)
class ContactTextureRecords:
    rubs: tuple


@dataclass(frozen=True, eq=False)
class PingRecord:
    """One ping: vertex id, repeat index, audio (T,) float64 raw samples in [−1, 1]
    (the WAV's full scale), nominal impulse N·s; ``file``: the bundle path it was read from
    ("" for records not read from a bundle), for messages."""

    ping_id: int
    vertex: int
    repeat: int
    audio: np.ndarray
    impulse: float
    file: str = ""


@dataclass(frozen=True, eq=False)
class SoundRecords:
    """sample_rate Hz; pings: tuple of PingRecord; background (T,) raw samples in [−1, 1]."""

    sample_rate: float
    pings: tuple
    background: np.ndarray


@dataclass(frozen=True, eq=False)
class ScanBundle:
    """A whole scan bundle. ``manifest`` is the parsed ``bundle.json`` (object, units, frame,
    instruments with calibration, plan); a modality not measured is None."""

    manifest: dict
    geometry: GeometryRecords
    deformation: DeformationRecords | None = None
    contact_texture: ContactTextureRecords | None = None
    sound: SoundRecords | None = None
    extra: dict = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.manifest["object"]["name"]
