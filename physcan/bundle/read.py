"""Read a scan bundle (directory or .zip) into a :class:`ScanBundle`, validating it once.

Every problem raises :class:`physcan.errors.BundleError` naming the file, the field
(JSON path, CSV line and column, or NPY row and column), the bad value and what is
allowed. Reading never writes anything. Format: docs/bundle.md.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from physcan.errors import BundleError
from physcan.bundle import layout
from physcan.bundle.manifest import check_manifest, parse_manifest
from physcan.bundle.ply import decode_ply
from physcan.bundle.read_scans import read_images, read_range_scans
from physcan.bundle.read_modalities import read_contact_texture, read_deformation, read_sound
from physcan.bundle.records import GeometryRecords, ScanBundle
from physcan.bundle.source import BundleSource

#: Coarser level positions must equal the finest level's first rows within this (m).
LEVEL_PREFIX_ATOL = 1e-6


def read_bundle(path: str | Path) -> ScanBundle:
    """Read and validate the bundle at ``path``.

    Parameters
    ----------
    path : str or Path
        A bundle directory, or a ``.zip`` holding it (at the root or in one top folder).

    Returns
    -------
    ScanBundle
        Raw measurements (calibration recorded, not applied); ``extra`` maps the
        bundle-relative path of every file no record holds (range scans, images, …) to
        its bytes.

    Raises
    ------
    BundleError
        A missing file, a non-SI unit, an unknown ``schema_version``, a schema violation,
        a non-finite or out-of-order sample, a vertex id out of range, a WAV that is not
        16-bit mono PCM at ``sound.sample_rate_hz`` or that clipped, a range scan with no
        points or a non-rigid pose, or an image whose size does not match its camera.
    """
    with BundleSource(path) as src:
        return decode_bundle(src)


def decode_bundle(src: BundleSource) -> ScanBundle:
    """The ScanBundle held by an open :class:`BundleSource` (see :func:`read_bundle`)."""
    manifest = parse_manifest(src.read(layout.MANIFEST, f"the bundle root {src.path}"))
    check_manifest(manifest)
    used = {layout.MANIFEST}
    geometry = read_geometry(src, manifest, used)
    n_vertices = len(geometry.level_vertices)
    n_levels = len(geometry.level_faces)
    deformation = contact_texture = sound = None
    if "deformation" in manifest:
        deformation = read_deformation(src, manifest, used, n_vertices, n_levels)
    if "contact_texture" in manifest:
        contact_texture = read_contact_texture(src, manifest, used, n_vertices)
    if "sound" in manifest:
        sound = read_sound(src, manifest, used, n_vertices)
    extra = {name: src.read(name) for name in src.names if name not in used}
    return ScanBundle(manifest=manifest, geometry=geometry, deformation=deformation,
                      contact_texture=contact_texture, sound=sound, extra=extra)


def read_geometry(src: BundleSource, manifest: dict, used: set) -> GeometryRecords:
    """The level meshes; checks nesting (level l = first V_l vertices of the finest), and
    the range scans and images named in the manifest (``read_scans``: point-cloud PLY,
    finite points, rigid poses, known camera ids, image size = calibration)."""
    g = manifest["geometry"]
    meshes = []
    for l, name in enumerate(g["levels"]):
        meshes.append(decode_ply(src.read(name, f"bundle.json: $.geometry.levels[{l}]"), name))
        used.add(name)
    finest = meshes[-1][0]
    previous = 0
    for l, (v, f, _) in enumerate(meshes):
        name = g["levels"][l]
        if len(v) < previous or len(v) > len(finest):
            raise BundleError(name, "element vertex", len(v),
                              f"between {previous} (level {l - 1}) and {len(finest)} (finest)",
                              "levels are listed coarsest first")
        if not np.allclose(v, finest[: len(v)], rtol=0.0, atol=LEVEL_PREFIX_ATOL):
            row = int(np.flatnonzero(np.any(np.abs(v - finest[: len(v)]) > LEVEL_PREFIX_ATOL, 1))[0])
            raise BundleError(name, f"vertex {row}", v[row].tolist(),
                              f"the finest level's vertex {row} {finest[row].tolist()} (±{LEVEL_PREFIX_ATOL} m)",
                              "level l must hold the first V_l vertices of the finest level")
        if len(f) and (f.min() < 0 or f.max() >= len(v)):
            bad = int(np.flatnonzero((f < 0).any(1) | (f >= len(v)).any(1))[0])
            raise BundleError(name, f"face {bad}", f[bad].tolist(), f"vertex ids in [0, {len(v)})")
        previous = len(v)
    # raw measurements: decoded and checked here, kept in ScanBundle.extra (read_scans.py)
    read_range_scans(src, manifest)
    read_images(src, manifest)
    colors = meshes[-1][2]
    return GeometryRecords(level_vertices=finest, level_faces=tuple(m[1] for m in meshes),
                           source=g["source"], vertex_colors=colors)
