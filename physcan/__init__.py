"""physcan: scan the physical interaction behavior of 3-D objects (Pai et al., SIGGRAPH 2001).

The public API, grouped by stage (paper §2: model structure, measurement, estimation,
rendering). Names load on first use, so ``import physcan`` and the CLI start quickly.

Objects (the virtual facility's ground truth)
    get_object, make_tiger, make_pot, make_block, load_user_object, get_material, VirtualObject
Measurement (plan → acquire → scan bundle)
    acquire_bundle, ScanBundle, read_bundle, write_bundle, validate_bundle, bundle_hash
    rigs (physcan.rig): RangeScanner, ColorCamera, ContactProbe, RubbingProbe, Pinger,
    ReplayRubbingProbe; planners (physcan.plan, mesh only): plan_range_scans, plan_probes,
    plan_rubs, plan_rubs_at, plan_pings; explore_contact_texture
Estimation (bundle → behavior model; never reads the truth)
    fit_bundle, fit_geometry, build_multires, fit_deformation, fit_contact_texture, fit_sound
Model (one .glb file)
    BehaviorModel, MultiresMesh, GreensFunction, ContactTexture, ModalModel,
    write_model, read_model, summarize_model
    display surface (a user mesh's own detail and look, format 1.4): DisplaySurface,
    display_surface_from_file, display_displacement, display_friction, display_gains
Rendering (the contract of physcan.realtime: init → state, block(state, input, out), clear)
    sound:            init_synth, synth_block, clear_synth, render_impact
    deformation:      init_contact, contact_block, clear_contact, step_contact, render_deformation
    contact texture:  init_texture, texture_block, scrape_block, clear_texture, step_texture,
                      friction_force
Validation and reports
    validate_model, write_report, scan_object, serve_viewer
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

_API = {
    "get_object": "facility.objects.registry", "make_tiger": "facility.objects.tiger",
    "make_pot": "facility.objects.pot", "make_block": "facility.objects.block",
    "load_user_object": "facility.objects.user_mesh", "get_material": "facility.objects.materials",
    "VirtualObject": "facility.objects.virtual_object",
    "acquire_bundle": "scan", "fit_bundle": "scan", "scan_object": "scan",
    "ScanBundle": "bundle.records", "read_bundle": "bundle", "write_bundle": "bundle",
    "validate_bundle": "bundle", "bundle_hash": "bundle",
    "RangeScanner": "rig", "ColorCamera": "rig", "ContactProbe": "rig", "RubbingProbe": "rig",
    "Pinger": "rig", "ReplayRubbingProbe": "rig", "plan_rubs": "plan.rubs", "plan_rubs_at": "plan.rubs",
    "plan_range_scans": "plan.range_scans", "plan_probes": "plan.probes", "plan_pings": "plan.pings",
    "explore_contact_texture": "contact_texture.explore",
    "fit_geometry": "geometry.fit", "build_multires": "geometry.multires",
    "fit_deformation": "deformation.fit", "fit_contact_texture": "contact_texture.fit",
    "fit_sound": "sound.fit",
    "BehaviorModel": "modelfile.behavior", "MultiresMesh": "geometry.model",
    "GreensFunction": "deformation.model", "ContactTexture": "contact_texture.model",
    "ModalModel": "sound.model",
    "DisplaySurface": "geometry.display", "display_surface_from_file": "geometry.appearance",
    "display_displacement": "geometry.display_fields", "display_friction": "geometry.display_fields",
    "display_gains": "geometry.display_fields",
    "write_model": "modelfile", "read_model": "modelfile", "summarize_model": "modelfile",
    "init_synth": "sound.synth", "synth_block": "sound.synth", "clear_synth": "sound.synth",
    "render_impact": "sound.synth",
    "init_contact": "deformation.contact", "step_contact": "deformation.contact",
    "contact_block": "deformation.contact", "clear_contact": "deformation.contact",
    "render_deformation": "deformation.render",
    "init_texture": "contact_texture.render", "step_texture": "contact_texture.render",
    "texture_block": "contact_texture.render", "scrape_block": "contact_texture.render",
    "clear_texture": "contact_texture.render", "friction_force": "contact_texture.render",
    "validate_model": "validation", "write_report": "report", "serve_viewer": "viewer",
}

__all__ = sorted(_API) + ["__version__"]


def __getattr__(name: str):
    if name not in _API:
        raise AttributeError(f"module 'physcan' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_API[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
