"""The scan report: one HTML page with the paper's figures, for a person to judge a scan."""
from __future__ import annotations

import html
import json
from pathlib import Path

from .atomic import write_bytes_atomic
from .bundle.records import ScanBundle
from .modelfile.behavior import BehaviorModel


def _figure_makers():
    from .contact_texture.figure import figure_contact_texture
    from .deformation.figure import figure_deformation
    from .sound.figure import figure_sound
    return {"deformation": figure_deformation, "contact_texture": figure_contact_texture,
            "sound": figure_sound}


def _true_poke(model: BehaviorModel, bundle: ScanBundle | None):
    """For a virtual scan, the FEM truth's answer to a 1 N poke at a level vertex (grading only):
    callable(vertex, direction) → (V_level, 3) m; None without a bundle naming its truth."""
    if bundle is None or model.deformation is None:
        return None
    from .facility.objects.registry import truth_from_manifest
    from .facility.truth.elasticity import true_poke_displacement
    truth = truth_from_manifest(bundle.manifest)
    if truth is None:
        return None
    level = model.deformation.level
    return lambda vertex, direction: true_poke_displacement(truth, model.mesh, level, vertex, direction)


def write_report(model: BehaviorModel, bundle: ScanBundle | None, out_dir, *, progress=None) -> Path:
    """Write ``out_dir/index.html`` and its PNG figures; returns the HTML path.

    Figures: the geometry (paper Fig. 3: with a bundle of range scans the raw scan mesh, then
    the base mesh, the finest level and the textured model) and each present behavior's figure; with a
    bundle, the validation table (held-out measurements predicted from the model). A bundle
    of the virtual facility names its ground truth (``object.truth_recipe``); the deformation
    figure then shows the FEM's answer to the same poke next to the model's (grading only).
    """
    from .geometry.figure import figure_geometry
    from .modelfile.summary import summarize_model
    from .validation import validate_model
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = summarize_model(model)
    sections = []
    raw = None
    if bundle is not None and summary["geometry_source"] == "reconstructed":
        from .geometry.from_bundle import raw_mesh_from_bundle
        if progress:
            progress(0.0, "raw scan mesh")
        raw = raw_mesh_from_bundle(bundle)   # the scan's Poisson mesh, rebuilt (deterministic)
    figure_geometry(model.mesh, out_dir / "geometry.png", reference=raw, reference_label="raw scan mesh")
    sections.append(("Geometry (paper Fig. 3)", "geometry.png", summary["geometry_source"]))
    makers = _figure_makers()
    steps = [n for n in makers if getattr(model, n) is not None]
    true_poke = _true_poke(model, bundle)
    for i, name in enumerate(steps):
        png = f"{name}.png"
        extra = {"true_poke": true_poke} if name == "deformation" and true_poke is not None else {}
        makers[name](model, bundle, out_dir / png, **extra)
        sections.append((name.replace("_", " ").capitalize(), png, ""))
        if progress:
            progress((i + 1) / (len(steps) + 1), name)
    if model.sound is not None and bundle is not None and bundle.sound is not None:
        from .sound.figure import figure_mode_budget
        figure_mode_budget(model, bundle, out_dir / "sound_budget.png")
        sections.append(("Sound: error against the mode count", "sound_budget.png",
                         "LSD and EDC error of the first pinged vertex, modes in the budget's order"))
    validation = validate_model(model, bundle) if bundle is not None else None
    missing = [n for n in makers if getattr(model, n) is None]
    parts = [f"<h1>physcan scan report: {html.escape(model.name)}</h1>",
             f"<p>Levels (vertices): {summary['levels']}. Geometry: {html.escape(summary['geometry_source'])}.</p>"]
    if missing:
        parts.append(f"<p><b>Not in this model:</b> {', '.join(m.replace('_', ' ') for m in missing)}.</p>")
    for title, png, note in sections:
        parts.append(f"<h2>{html.escape(title)}</h2><p>{html.escape(note)}</p><img src='{png}' style='max-width:100%'>")
    if validation is not None:
        parts.append("<h2>Validation against held-out measurements</h2><pre>"
                     + html.escape(json.dumps(validation, indent=2, default=float)) + "</pre>")
    parts.append("<h2>Model summary</h2><pre>" + html.escape(json.dumps(summary, indent=2, default=float)) + "</pre>")
    page = "<!doctype html><meta charset='utf-8'><title>physcan report</title><body style='font-family:sans-serif;max-width:1100px;margin:auto'>" + "\n".join(parts) + "</body>"
    target = write_bytes_atomic(out_dir / "index.html", page.encode("utf-8"))
    if progress:
        progress(1.0, "done")
    return target
