"""Check a bundle and summarize it (``physcan bundle validate``); hash it for provenance."""
from __future__ import annotations

import hashlib
from pathlib import Path

from physcan.bundle.read import decode_bundle
from physcan.bundle.source import BundleSource


def bundle_hash(path: str | Path) -> str:
    """SHA-256 (hex, 64 characters) over the bundle's files in sorted path order.

    Each file contributes its bundle-relative POSIX path, a NUL byte, its size as 8 bytes
    little-endian, and its bytes, so a directory and a zip of it hash the same. The
    bundle is not validated.
    """
    h = hashlib.sha256()
    with BundleSource(path) as src:
        for name in src.names:
            data = src.read(name)
            h.update(name.encode("utf-8") + b"\0" + len(data).to_bytes(8, "little"))
            h.update(data)
    return h.hexdigest()


def validate_bundle(path: str | Path) -> dict:
    """Read and fully validate the bundle at ``path``; return a JSON-ready summary.

    Returns
    -------
    dict
        ``path``, ``format`` ("directory" | "zip"), ``schema_version``, ``object``,
        ``facility``, ``hash`` (:func:`bundle_hash`), ``files`` (count), ``size_bytes``,
        ``instruments`` (sorted names), ``geometry`` (source, levels, vertices and faces per
        level, range_scans, images), and per modality either None (not measured) or counts:
        ``deformation`` (probes, probed_vertices, flow_views, fixed_vertices, level,
        probe_level), ``contact_texture`` (rubs, rubbed_vertices, samples), ``sound``
        (pings, pinged_vertices, sample_rate_hz, background_s), ``extra_files``.

    Raises
    ------
    BundleError
        As :func:`physcan.bundle.read_bundle`.
    """
    with BundleSource(path) as src:
        b = decode_bundle(src)
        size = sum(src.size(n) for n in src.names)
        kind, n_files = src.kind, len(src.names)
    m, g = b.manifest, b.geometry
    summary = {
        "path": str(Path(path).absolute()), "format": kind,
        "schema_version": m["schema_version"], "object": m["object"]["name"],
        "facility": m["created_by"]["facility"], "hash": bundle_hash(path),
        "files": n_files, "size_bytes": size, "instruments": sorted(m["instruments"]),
        "geometry": {"source": g.source, "levels": len(g.level_faces),
                     "vertices": [int(f.max()) + 1 if len(f) else 0 for f in g.level_faces[:-1]]
                     + [len(g.level_vertices)],
                     "faces": [len(f) for f in g.level_faces],
                     "range_scans": len(m["geometry"].get("range_scans", [])),
                     "images": len(m["geometry"].get("images", []))},
        "deformation": None, "contact_texture": None, "sound": None,
        "extra_files": sorted(b.extra),
    }
    if b.deformation is not None:
        d = b.deformation
        summary["deformation"] = {
            "level": d.level, "probe_level": d.probe_level, "probes": len(d.probes),
            "probed_vertices": len({p.vertex for p in d.probes}),
            "flow_views": sorted({f.view for p in d.probes for f in p.flows}),
            "fixed_vertices": len(d.fixed_vertices)}
    if b.contact_texture is not None:
        rubs = b.contact_texture.rubs
        summary["contact_texture"] = {"rubs": len(rubs), "rubbed_vertices": len({r.vertex for r in rubs}),
                                      "samples": sum(len(r.t) for r in rubs)}
    if b.sound is not None:
        s = b.sound
        summary["sound"] = {"pings": len(s.pings), "pinged_vertices": len({p.vertex for p in s.pings}),
                            "sample_rate_hz": s.sample_rate,
                            "background_s": len(s.background) / s.sample_rate}
    return summary
