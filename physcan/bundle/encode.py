"""ScanBundle → the bundle's files as ``{bundle-relative name: bytes}`` (docs/bundle.md).

Deterministic: the same ScanBundle gives the same bytes (sorted JSON keys, ``repr``
floats in CSV, no timestamps in PLY/NPY/WAV headers or compact files). Format 1.1
(``schema_version: "1.1"``) writes range-flow and range scans as compact arrays
(``compact``). The manifest's file sections
(``geometry.levels``/``source``, ``deformation``, ``contact_texture``, ``sound``) are
rebuilt from the records with the names of ``layout``; the rest is kept as given.
"""
from __future__ import annotations

from pathlib import PurePosixPath

import numpy as np

from physcan.errors import BundleError
from physcan.bundle import layout
from physcan.bundle.compact import (FLOW_STEP_M, FORCE_LOG, RUB_SAMPLES, decode_compact_scan,
                                    encode_compact, encode_compact_scan)
from physcan.bundle.manifest import check_manifest, encode_manifest, manifest_to_plain
from physcan.bundle.ply import decode_scan_ply, encode_ply, encode_scan_ply
from physcan.bundle.records import ScanBundle
from physcan.bundle.tables import encode_csv, encode_npy
from physcan.bundle.wav import encode_wav
from physcan.modalities import MODALITIES


def _columns(file: str, arrays: list, widths: list) -> np.ndarray:
    """Stack 1-D/2-D arrays of one time series column-wise, checking their shapes."""
    cols = []
    for a, w in zip(arrays, widths):
        a = np.asarray(a, dtype=np.float64)
        a = a.reshape(-1, 1) if a.ndim == 1 and w == 1 else a
        if a.ndim != 2 or a.shape[1] != w or (cols and len(a) != len(cols[0])):
            raise BundleError(file, "(record arrays)", f"shape {np.shape(a)}",
                              f"(N, {w}) with the same N as the other columns")
        cols.append(a)
    return np.hstack(cols)


def _audio(file: str, samples: np.ndarray, rate: float, compact: bool = False) -> tuple[str, bytes]:
    """(file name, bytes) of one recording: lossless FLAC (``.flac``) in format 1.1 when the
    samples are 16/24-bit PCM (about a third of the WAV's bytes; pings only, their names are
    in pings.csv and every reader decodes them through libsndfile), else WAV."""
    x = np.asarray(samples, dtype=np.float64)
    if x.ndim != 1 or not np.all(np.isfinite(x)) or np.any(np.abs(x) > 1.0):
        raise BundleError(file, "audio", f"shape {x.shape}, max |x| {np.max(np.abs(x), initial=0):g}",
                          "finite mono samples (T,) in [-1, 1] (full scale of the 16-bit WAV)")
    if compact:
        try:
            return layout.flac_name(file), encode_wav(x, rate, container="FLAC")
        except ValueError:      # 32-bit or float samples: FLAC holds integer PCM only
            pass
    return file, encode_wav(x, rate)


def build_manifest(bundle: ScanBundle, check: bool = True) -> dict:
    """The bundle.json that ``bundle`` is written with (checked against the schema unless
    ``check`` is False)."""
    m = manifest_to_plain(bundle.manifest)
    m.setdefault("schema", layout.SCHEMA_NAME)
    m.setdefault("schema_version", layout.SCHEMA_VERSION)
    geo = bundle.geometry
    m["geometry"] = {**m.get("geometry", {}), "source": geo.source,
                     "levels": [layout.level_file(l) for l in range(len(geo.level_faces))]}
    for key in MODALITIES:
        m.pop(key, None)
    if bundle.deformation is not None:
        m["deformation"] = {"level": int(bundle.deformation.level),
                            "probe_level": int(bundle.deformation.probe_level),
                            "fixed_vertices": layout.FIXED_VERTICES, "probes": layout.PROBES}
    if bundle.contact_texture is not None:
        m["contact_texture"] = {"rubs": layout.RUBS}
    if bundle.sound is not None:
        m["sound"] = {"sample_rate_hz": float(bundle.sound.sample_rate), "pings": layout.PINGS,
                      "background": layout.BACKGROUND}
    if check:
        check_manifest(m)
    return m


def encode_bundle(bundle: ScanBundle) -> dict[str, bytes]:
    """All files of ``bundle``; BundleError for a manifest the schema rejects or a record
    that cannot be written (see docs/bundle.md)."""
    manifest = build_manifest(bundle, check=False)
    compact = manifest.get("schema_version") in layout.COMPACT_VERSIONS
    extra = _convert_scans(manifest, bundle.extra, compact)
    check_manifest(manifest)
    files = {layout.MANIFEST: encode_manifest(manifest)}
    geo = bundle.geometry
    vertices = np.asarray(geo.level_vertices, dtype=np.float64)
    for l, faces in enumerate(geo.level_faces):
        finest = l == len(geo.level_faces) - 1
        n = len(vertices) if finest else int(np.max(faces)) + 1
        colors = geo.vertex_colors if finest else None
        files[layout.level_file(l)] = encode_ply(vertices[:n], faces, colors)
    if bundle.deformation is not None:
        _encode_deformation(bundle.deformation, files, compact)
    if bundle.contact_texture is not None:
        rows = []
        for r in bundle.contact_texture.rubs:
            path_file, samples_file = layout.rub_path_file(r.rub_id), layout.rub_samples_file(r.rub_id)
            files[path_file] = encode_npy(_columns(path_file, [r.path], [3]))
            samples_file = layout.compact_name(samples_file) if compact else samples_file
            cols = _columns(samples_file, [r.t, r.position, r.force_raw, r.stroke], [1, 3, 6, 1])
            files[samples_file] = encode_compact(cols, *RUB_SAMPLES) if compact else encode_npy(cols)
            rows.append([int(r.rub_id), int(r.vertex), float(r.speed), float(r.normal_force),
                         path_file, samples_file])
        files[layout.RUBS] = encode_csv(layout.RUBS_COLUMNS, rows)
    if bundle.sound is not None:
        s, rows = bundle.sound, []
        if float(s.sample_rate) != int(s.sample_rate):
            raise BundleError(layout.MANIFEST, "$.sound.sample_rate_hz", s.sample_rate,
                              "an integer number of Hz (a WAV header stores an integer rate)")
        for p in s.pings:
            file, data = _audio(layout.ping_file(p.ping_id), p.audio, s.sample_rate, compact)
            files[file] = data
            rows.append([int(p.ping_id), int(p.vertex), int(p.repeat), float(p.impulse), file])
        files[layout.PINGS] = encode_csv(layout.PINGS_COLUMNS, rows)
        files[layout.BACKGROUND] = _audio(layout.BACKGROUND, s.background, s.sample_rate)[1]   # WAV: the schema's name
    _add_extra(extra, files)
    return files


def _convert_scans(manifest: dict, extra: dict, compact: bool) -> dict:
    """The range scans of ``extra`` listed in ``manifest`` (edited in place) in the format
    written: PLY → compact ``.pcz`` for 1.1 (``compact.encode_compact_scan``), ``.pcz`` →
    PLY for 1.0 (a bundle read as 1.1 written as 1.0); the new extra dict."""
    extra = dict(extra)
    for entry in manifest.get("geometry", {}).get("range_scans", []):
        name = entry["file"]
        if not isinstance(extra.get(name), bytes) or name.endswith(".pcz") == compact:
            continue
        if compact:
            scan = decode_scan_ply(extra.pop(name), name)
            entry["file"] = layout.compact_name(name)
            K = manifest.get("instruments", {}).get("range_scanner", {}).get("intrinsics")
            extra[entry["file"]] = encode_compact_scan(scan["points"], scan["confidence"], scan["pixels"],
                                                       K if np.shape(K) == (3, 3) else None)
        elif name.endswith(".pcz"):
            scan = decode_compact_scan(extra.pop(name), name)
            entry["file"] = name[:-4] + ".ply"
            extra[entry["file"]] = encode_scan_ply(scan["points"], scan["confidence"], scan["pixels"])
    return extra


def _encode_deformation(d, files: dict, compact: bool = False) -> None:
    files[layout.FIXED_VERTICES] = encode_csv(
        layout.FIXED_COLUMNS, [[int(v)] for v in np.asarray(d.fixed_vertices).ravel()])
    rows, bases = [], {}
    for p in d.probes:
        force_file, pos_file = layout.probe_force_file(p.probe_id), layout.probe_position_file(p.probe_id)
        force_file = layout.compact_name(force_file) if compact else force_file
        cols = _columns(force_file, [p.force_t, p.force_raw], [1, 6])
        files[force_file] = encode_compact(cols, *FORCE_LOG) if compact else encode_npy(cols)
        files[pos_file] = encode_npy(_columns(pos_file, [p.position_t, p.position], [1, 3]))
        flow_files = []
        for fv in p.flows:
            name = layout.probe_flow_file(p.probe_id, int(fv.view), compact)
            cols = _columns(name, [fv.start, fv.displacement], [3, 3])
            if not compact:
                files[name] = encode_npy(cols)
            else:   # a view's starts repeat from probe to probe: stored once, in its first file
                base_name, base = bases.setdefault(int(fv.view), (name, cols))
                files[name] = encode_compact(cols, FLOW_STEP_M, False, *((base, base_name) if base_name != name else ()))
            flow_files.append(name)
        direction = np.asarray(p.direction, dtype=np.float64).ravel()
        rows.append([int(p.probe_id), int(p.vertex), *map(float, direction), force_file, pos_file,
                     layout.FLOW_SEPARATOR.join(flow_files)])
    files[layout.PROBES] = encode_csv(layout.PROBES_COLUMNS, rows)


def _add_extra(extra: dict, files: dict) -> None:
    """``ScanBundle.extra`` maps bundle-relative POSIX paths to file bytes, written verbatim."""
    for name in sorted(extra):
        data = extra[name]
        parts = PurePosixPath(str(name)).parts
        if (not isinstance(name, str) or not name or name.startswith("/") or ".." in parts
                or "\\" in name or ":" in name):
            raise BundleError("ScanBundle.extra", "(key)", name, "a relative POSIX path inside the bundle")
        if not isinstance(data, (bytes, bytearray)):
            raise BundleError("ScanBundle.extra", name, type(data).__name__, "bytes (the file's content)")
        if name in files:
            raise BundleError("ScanBundle.extra", name, name, "a path the records do not already use",
                              "the writer names record files itself (physcan/bundle/layout.py)")
        files[name] = bytes(data)
