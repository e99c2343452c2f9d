"""Check a bundle and summarize it (``physcan bundle validate``); hash it for provenance."""
from __future__ import annotations

import hashlib
import importlib
from pathlib import Path

from physcan.bundle.findings import Finding
from physcan.bundle.read import decode_bundle
from physcan.bundle.source import BundleSource
from physcan.modalities import PARTS

#: Every part (``physcan.modalities.PARTS``) states its fit's preconditions as
#: ``physcan.<part>.preconditions.check_<part>``.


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


def check_preconditions(bundle) -> tuple[list[Finding], dict]:
    """Every fit precondition of ``bundle``: the very functions the fits call.

    Returns
    -------
    (findings, checked) : the findings of ``check_<part>`` of every part present (geometry
        always), and ``checked`` {part: "checked" | "absent" (not in the bundle) |
        "no checks" (this physcan has no ``physcan.<part>.preconditions``)}.
    """
    findings, checked = [], {}
    for part in PARTS:
        if part != "geometry" and getattr(bundle, part, None) is None:
            checked[part] = "absent"
            continue
        try:
            module = importlib.import_module(f"physcan.{part}.preconditions")
        except ModuleNotFoundError as err:
            if err.name != f"physcan.{part}.preconditions":
                raise
            checked[part] = "no checks"
            continue
        findings.extend(getattr(module, f"check_{part}")(bundle))
        checked[part] = "checked"
    return findings, checked


def validate_bundle(path: str | Path) -> dict:
    """Read and fully validate the bundle at ``path``, run every fit's preconditions
    (``check_preconditions``); return a JSON-ready summary.

    Returns
    -------
    dict
        ``path``, ``format`` ("directory" | "zip"), ``schema_version``, ``object``,
        ``facility``, ``hash`` (:func:`bundle_hash`), ``files`` (count), ``size_bytes``,
        ``instruments`` (sorted names), ``geometry`` (source, levels, vertices and faces per
        level, range_scans, images), and per modality either None (not measured) or counts:
        ``deformation`` (probes, probed_vertices, flow_views, fixed_vertices, level,
        probe_level), ``contact_texture`` (rubs, rubbed_vertices, samples), ``sound``
        (pings, pinged_vertices, sample_rate_hz, background_s), ``extra_files``;
        ``findings`` (list of ``Finding.to_json()``: level, file, field, value, allowed, hint,
        code, message), ``errors`` and ``warnings`` (counts; an error means the fit would fail
        or mis-fit), ``checked`` (per part, see ``check_preconditions``).

    Raises
    ------
    BundleError
        As :func:`physcan.bundle.read_bundle` (a bundle that cannot be read at all).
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
    findings, checked = check_preconditions(b)
    summary.update(findings=[f.to_json() for f in findings], checked=checked,
                   errors=sum(f.level == "error" for f in findings),
                   warnings=sum(f.level == "warning" for f in findings))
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


def format_validation(summary: dict) -> str:
    """``validate_bundle``'s summary as the text ``physcan bundle validate`` prints: a verdict,
    each finding (errors first), then the counts."""
    n_err, n_warn = summary["errors"], summary["warnings"]
    verdict = ("valid" if not n_err else "NOT fit-ready") + f": {n_err} error(s), {n_warn} warning(s)"
    lines = [f"{summary['path']}: {verdict}"]
    for level in ("error", "warning"):
        lines += [f"  {level}: {f['message']} [{f['code']}]" for f in summary["findings"] if f["level"] == level]
    skip = {"findings", "errors", "warnings", "path"}
    lines += [f"  {key}: {value}" for key, value in summary.items() if key not in skip]
    return "\n".join(lines)
