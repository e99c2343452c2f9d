"""File names of a scan bundle (docs/bundle.md, "File layout").

A reader follows the names written in ``bundle.json`` and the CSV tables, so a rig may
name its files freely (except flow files, whose view id is parsed from the name with
``FLOW_VIEW_PATTERN``); the writer always uses the names below.
"""
from __future__ import annotations

import re

MANIFEST = "bundle.json"
SCHEMA_NAME = "physcan-bundle"
SCHEMA_VERSIONS = ("1.0", "1.1")
SCHEMA_VERSION = "1.0"          # written when a manifest names no version
#: Versions whose range-flow and range scans may be compact arrays (``compact.py``).
COMPACT_VERSIONS = ("1.1",)
#: One schema file describes every 1.x version (1.1 adds compact files, see docs/bundle.md).
SCHEMA_FILE = "bundle-1.0.schema.json"

SI_UNITS = {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
            "pressure": "Pa", "mass": "kg", "angle": "rad"}

FIXED_VERTICES = "deformation/fixed_vertices.csv"
PROBES = "deformation/probes.csv"
RUBS = "contact_texture/rubs.csv"
PINGS = "sound/pings.csv"
BACKGROUND = "sound/background.wav"

PROBES_COLUMNS = ("probe_id", "vertex", "dir_x", "dir_y", "dir_z", "force_file",
                  "position_file", "flow_files")
RUBS_COLUMNS = ("rub_id", "vertex", "speed_m_s", "normal_force_n", "path_file", "samples_file")
PINGS_COLUMNS = ("ping_id", "vertex", "repeat", "impulse_n_s", "file")
FIXED_COLUMNS = ("vertex",)
FLOW_SEPARATOR = ";"

FORCE_COLUMNS = ("t", "Fx", "Fy", "Fz", "Tx", "Ty", "Tz")
POSITION_COLUMNS = ("t", "x", "y", "z")
FLOW_COLUMNS = ("x0", "y0", "z0", "dx", "dy", "dz")
PATH_COLUMNS = ("x", "y", "z")
RUB_SAMPLE_COLUMNS = ("t", "x", "y", "z", "Fx", "Fy", "Fz", "Tx", "Ty", "Tz", "stroke")

FLOW_VIEW_PATTERN = re.compile(r"view(\d+)\.(npy|pcz)$")

#: A WAV is clipped where at least this many consecutive samples sit at full scale
#: (int16 value 32767 or −32768).
CLIP_RUN = 3


def level_file(level: int) -> str:
    return f"geometry/level_{level}.ply"


def probe_force_file(probe_id: int) -> str:
    return f"deformation/probe_{probe_id:04d}_force.npy"


def probe_position_file(probe_id: int) -> str:
    return f"deformation/probe_{probe_id:04d}_position.npy"


def probe_flow_file(probe_id: int, view: int, compact: bool = False) -> str:
    return f"deformation/probe_{probe_id:04d}_flow_view{view}.{'pcz' if compact else 'npy'}"


def compact_name(name: str) -> str:
    """The compact (1.1) name of an NPY or PLY file: same stem, ``.pcz``."""
    return name[:-4] + ".pcz" if name.endswith((".ply", ".npy")) else name + ".pcz"


def flac_name(name: str) -> str:
    """The compact (1.1) name of a WAV recording: same stem, ``.flac`` (lossless FLAC)."""
    return name[:-4] + ".flac" if name.endswith(".wav") else name + ".flac"


def rub_path_file(rub_id: int) -> str:
    return f"contact_texture/rub_{rub_id:04d}_path.npy"


def rub_samples_file(rub_id: int) -> str:
    return f"contact_texture/rub_{rub_id:04d}_samples.npy"


def ping_file(ping_id: int) -> str:
    return f"sound/ping_{ping_id:04d}.wav"
