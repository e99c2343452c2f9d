"""Readers of the deformation, contact-texture and sound parts of a bundle (docs/bundle.md).

Each takes the open source, the checked manifest, the set of file names it consumes
(updated), and the finest level's vertex count that vertex ids must stay below.
"""
from __future__ import annotations

import numpy as np

from physcan.errors import BundleError
from physcan.bundle import layout
from physcan.bundle.records import (ContactTextureRecords, DeformationRecords, FlowView,
                                    PingRecord, ProbeRecord, RubRecord, SoundRecords)
from physcan.bundle.tables import decode_array, decode_csv, parse_float, parse_int
from physcan.bundle.wav import decode_wav

#: A probe direction must have unit length within this.
DIRECTION_NORM_TOL = 1e-3


def _vertex(text, n_vertices, name, line, column="vertex") -> int:
    v = parse_int(text, name, line, column)
    if not 0 <= v < n_vertices:
        raise BundleError(name, f"line {line}, column {column}", v,
                          f"a vertex id in [0, {n_vertices}) (the finest level's vertex count)",
                          "vertex ids are 0-based rows of the finest level PLY")
    return v


def _unique_id(text, seen, name, line, column) -> int:
    i = parse_int(text, name, line, column)
    if i in seen:
        raise BundleError(name, f"line {line}, column {column}", i, "an id not used on an earlier line")
    seen.add(i)
    return i


def _table(src, manifest_file, manifest_field, columns, used):
    used.add(manifest_file)
    return decode_csv(src.read(manifest_file, f"bundle.json: {manifest_field}"), manifest_file, columns)


def _npy(src, file, table, line, column, columns, used, time_column=True, manifest=None, cache=None):
    """An array file named in ``table``: NPY, or in format 1.1 also a compact ``.pcz``."""
    used.add(file)
    compact = manifest is not None and manifest.get("schema_version") in layout.COMPACT_VERSIONS
    return decode_array(src.read(file, f"{table} line {line}, column {column}"), file, columns,
                        time_column, compact, read=lambda base: src.read(base, f"{file}: base"),
                        cache=cache)


def read_deformation(src, manifest, used, n_vertices, n_levels) -> DeformationRecords:
    d = manifest["deformation"]
    for key in ("level", "probe_level"):
        if d[key] >= n_levels:
            raise BundleError(layout.MANIFEST, f"$.deformation.{key}", d[key],
                              f"a level in [0, {n_levels}) (geometry.levels)")
    fixed_name = d["fixed_vertices"]
    fixed = [_vertex(r["vertex"], n_vertices, fixed_name, line)
             for line, r in _table(src, fixed_name, "$.deformation.fixed_vertices",
                                   layout.FIXED_COLUMNS, used)]
    name, probes, seen, bases = d["probes"], [], set(), {}
    for line, r in _table(src, name, "$.deformation.probes", layout.PROBES_COLUMNS, used):
        probe_id = _unique_id(r["probe_id"], seen, name, line, "probe_id")
        vertex = _vertex(r["vertex"], n_vertices, name, line)
        direction = np.array([parse_float(r[c], name, line, c) for c in ("dir_x", "dir_y", "dir_z")])
        if abs(np.linalg.norm(direction) - 1.0) > DIRECTION_NORM_TOL:
            raise BundleError(name, f"line {line}, columns dir_x..dir_z", direction.tolist(),
                              f"a unit vector (|d| = 1 ± {DIRECTION_NORM_TOL})")
        force = _npy(src, r["force_file"], name, line, "force_file", layout.FORCE_COLUMNS, used,
                     manifest=manifest)
        pos = _npy(src, r["position_file"], name, line, "position_file", layout.POSITION_COLUMNS, used,
                   manifest=manifest)
        flows, views = [], set()
        for file in filter(None, (f.strip() for f in r["flow_files"].split(layout.FLOW_SEPARATOR))):
            m = layout.FLOW_VIEW_PATTERN.search(file)
            if m is None or int(m.group(1)) in views:
                raise BundleError(name, f"line {line}, column flow_files", file,
                                  "file names ending in view<N>.npy (or .pcz in format 1.1), one per view id N")
            views.add(int(m.group(1)))
            a = _npy(src, file, name, line, "flow_files", layout.FLOW_COLUMNS, used, False, manifest, bases)
            flows.append(FlowView(view=int(m.group(1)), start=np.ascontiguousarray(a[:, :3]),
                                  displacement=np.ascontiguousarray(a[:, 3:])))
        probes.append(ProbeRecord(
            probe_id=probe_id, vertex=vertex, direction=direction,
            force_t=np.ascontiguousarray(force[:, 0]), force_raw=np.ascontiguousarray(force[:, 1:]),
            position_t=np.ascontiguousarray(pos[:, 0]), position=np.ascontiguousarray(pos[:, 1:]),
            flows=tuple(flows)))
    return DeformationRecords(level=d["level"], probe_level=d["probe_level"],
                              fixed_vertices=np.array(fixed, dtype=np.int64), probes=tuple(probes))


def read_contact_texture(src, manifest, used, n_vertices) -> ContactTextureRecords:
    name = manifest["contact_texture"]["rubs"]
    rubs, seen = [], set()
    for line, r in _table(src, name, "$.contact_texture.rubs", layout.RUBS_COLUMNS, used):
        rub_id = _unique_id(r["rub_id"], seen, name, line, "rub_id")
        vertex = _vertex(r["vertex"], n_vertices, name, line)
        speed = parse_float(r["speed_m_s"], name, line, "speed_m_s")
        normal_force = parse_float(r["normal_force_n"], name, line, "normal_force_n")
        for column, value in (("speed_m_s", speed), ("normal_force_n", normal_force)):
            if value <= 0:
                raise BundleError(name, f"line {line}, column {column}", value, "a positive number")
        path = _npy(src, r["path_file"], name, line, "path_file", layout.PATH_COLUMNS, used, False, manifest)
        s = _npy(src, r["samples_file"], name, line, "samples_file", layout.RUB_SAMPLE_COLUMNS, used,
                 manifest=manifest)
        bad = np.flatnonzero((s[:, 10] != 1.0) & (s[:, 10] != -1.0))
        if len(bad):
            raise BundleError(r["samples_file"], f"row {bad[0]}, column 10 (stroke)",
                              float(s[bad[0], 10]), "+1 (forward) or -1 (reverse)")
        rubs.append(RubRecord(
            rub_id=rub_id, vertex=vertex, path=path, speed=speed, normal_force=normal_force,
            t=np.ascontiguousarray(s[:, 0]), position=np.ascontiguousarray(s[:, 1:4]),
            force_raw=np.ascontiguousarray(s[:, 4:10]), stroke=s[:, 10].astype(np.int8)))
    return ContactTextureRecords(rubs=tuple(rubs))


def read_sound(src, manifest, used, n_vertices) -> SoundRecords:
    s = manifest["sound"]
    rate = float(s["sample_rate_hz"])
    mic_rate = manifest["instruments"]["microphone"].get("sample_rate_hz", rate)
    if float(mic_rate) != rate:
        raise BundleError(layout.MANIFEST, "$.instruments.microphone.sample_rate_hz", mic_rate,
                          f"{rate:g} (= $.sound.sample_rate_hz)")
    name, pings, seen = s["pings"], [], set()
    for line, r in _table(src, name, "$.sound.pings", layout.PINGS_COLUMNS, used):
        ping_id = _unique_id(r["ping_id"], seen, name, line, "ping_id")
        vertex = _vertex(r["vertex"], n_vertices, name, line)
        repeat = parse_int(r["repeat"], name, line, "repeat")
        impulse = parse_float(r["impulse_n_s"], name, line, "impulse_n_s")
        if repeat < 0 or impulse <= 0:
            column, value = ("repeat", repeat) if repeat < 0 else ("impulse_n_s", impulse)
            raise BundleError(name, f"line {line}, column {column}", value,
                              "repeat ≥ 0 and impulse_n_s > 0")
        used.add(r["file"])
        audio = decode_wav(src.read(r["file"], f"{name} line {line}, column file"), r["file"], rate)
        pings.append(PingRecord(ping_id=ping_id, vertex=vertex, repeat=repeat, audio=audio,
                                impulse=impulse, file=r["file"]))
    used.add(s["background"])
    background = decode_wav(src.read(s["background"], "bundle.json: $.sound.background"),
                            s["background"], rate)
    return SoundRecords(sample_rate=rate, pings=tuple(pings), background=background)
