"""The scan pipeline: plan → acquire → write bundle → estimate → write model (paper §2).

``acquire_bundle`` runs the virtual measurement facility against a ground-truth object
and returns exactly the scan bundle a real rig would write; ``fit_bundle`` turns any
bundle (virtual or real) into a BehaviorModel and never sees the truth; ``scan_object``
chains them with the files on disk in between, so the model is always estimated from
the bundle as read back from disk.
"""
from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import __version__
from .bundle.keys import manifest_key
from .bundle.records import ScanBundle, GeometryRecords
from .modalities import MODALITIES
from .modelfile.behavior import BehaviorModel
from .progress import null_progress

#: Where the geometric model comes from (see ``acquire_bundle``).
GEOMETRY_SOURCES = ("simplified-truth", "reconstructed")

#: Default mesh settings (levels above the base mesh, base vertex count).
DEFAULTS = {"levels": 2, "base_vertices": 150}

def default_geometry(obj) -> str:
    """Where ``obj``'s geometric model comes from when the caller does not choose: as the
    object declares (``VirtualObject.scan_geometry``: the demo tiger and pot are
    reconstructed from range scans; a user mesh, its own truth, gets a simplified copy)."""
    return getattr(obj, "scan_geometry", "simplified-truth")


def default_modalities(obj) -> tuple:
    """The modalities scanned for ``obj`` when the caller does not choose: as the object
    declares (``VirtualObject.scan_modalities``: the tiger's and pot's ``SCAN_DEFAULTS``, a
    user mesh those its material and size make measurable,
    ``user_mesh.measurable_modalities``), else every one."""
    return tuple(getattr(obj, "scan_modalities", None) or MODALITIES)


def stage_seed(seed: int, stage: str) -> int:
    """A stable, independent 32-bit seed for one stage, derived from the scan's seed."""
    digest = hashlib.sha256(f"{int(seed)}:{stage}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


def _plan_and_acquire(plan_fn, rig_class):
    """Wrap a planner (``physcan.plan``) and a virtual rig (a ``physcan.rig`` protocol class)
    into one ``(obj, mesh, seed, options, progress) -> (records, plan, instruments)`` step."""
    def run(obj, mesh, seed, options, progress):
        plan = plan_fn(mesh, seed=stage_seed(seed, "plan"), **options)
        records, used = rig_class(obj, mesh, seed=seed, progress=progress).acquire(plan)
        return records, plan, used
    return run


def _acquire_contact_texture(obj, mesh, seed, options, progress):
    """Active exploration (paper §6) by default; ``{"mode": "uniform"}`` rubs every vertex of
    one level instead. At the same number of rubs exploration measured a lower friction-map
    error on the pot (benchmarks/contact_texture_fit)."""
    from .facility.instruments import rubber
    from .plan.rubs import plan_rubs
    options = dict(options)
    if options.pop("mode", "active") == "uniform":
        return _plan_and_acquire(plan_rubs, rubber.VirtualRubbingProbe)(obj, mesh, seed, options, progress)
    return rubber.plan_and_acquire_explored(obj, mesh, seed=seed, progress=progress, **options)


def _acquirers():
    from .facility.instruments.pinger import VirtualPinger
    from .facility.instruments.probe import VirtualContactProbe
    from .plan.pings import plan_pings
    from .plan.probes import plan_probes
    return {
        "deformation": _plan_and_acquire(plan_probes, VirtualContactProbe),
        "contact_texture": _acquire_contact_texture,
        "sound": _plan_and_acquire(plan_pings, VirtualPinger),
    }


def _fitters():
    from .contact_texture.fit import fit_contact_texture
    from .deformation.fit import fit_deformation
    from .sound.fit import fit_sound
    return {"deformation": fit_deformation, "contact_texture": fit_contact_texture, "sound": fit_sound}


def build_geometric_model(obj, *, levels: int = DEFAULTS["levels"],
                          base_vertices: int = DEFAULTS["base_vertices"]):
    """The multiresolution mesh every measurement is registered to, as a simplified copy of
    the true surface (the bundle says so: ``geometry.source = "simplified-truth"``).

    The default for a user mesh, which is its own truth; the demo objects are reconstructed
    from range scans (``VirtualObject.scan_geometry``).
    """
    from .geometry.multires import build_multires
    return build_multires(obj.surface_vertices, obj.surface_faces, base_vertices=base_vertices,
                          levels=levels, source="simplified-truth", vertex_color_fn=obj.maps.albedo)


def acquire_bundle(obj, *, seed: int = 0, modalities=None, levels: int = DEFAULTS["levels"],
                   base_vertices: int = DEFAULTS["base_vertices"], plan_options: dict | None = None,
                   geometry: str | None = None, stage=None) -> ScanBundle:
    """Plan and acquire every modality on the virtual facility.

    Parameters
    ----------
    obj : VirtualObject
    seed : int, the scan's seed; each stage derives its own (``stage_seed``)
    modalities : iterable of "deformation", "contact_texture", "sound", or None for
        ``default_modalities(obj)``
    levels, base_vertices : the geometric model's subdivision levels and base vertex count
    plan_options : dict mapping a modality to keyword arguments of its plan function
        (e.g. ``{"sound": {"repeats": 2}}``; ``{"contact_texture": {"mode": "uniform"}}``
        replaces active exploration by one rub per level-0 vertex)
    geometry : None for ``default_geometry(obj)``, "simplified-truth" (a simplified copy of
        the true surface) or "reconstructed"
        (range scans and colour images → screened Poisson → multiresolution mesh, paper §4;
        the scans and images are stored in the bundle)
    stage : callable ``stage(name) -> Progress`` or None

    A modality whose instrument raises ``facility.outcome.ModalityFailed`` (sound on an
    object with no mode in the band) is left out of the bundle, its reason kept as
    ``plan[name]["failed"]`` (see ``failed_modalities``); the others are acquired as usual.
    """
    stage = stage or (lambda name: null_progress)
    modalities = default_modalities(obj) if modalities is None else tuple(modalities)
    geometry = default_geometry(obj) if geometry is None else geometry
    unknown = sorted(set(modalities) - set(MODALITIES))
    if unknown:
        raise ValueError(f"modalities {unknown} unknown; allowed: {list(MODALITIES)}")
    plans, records, instruments, extra, geometry_fields = {}, {}, {}, {}, {}
    if geometry == "reconstructed":
        from .facility.acquire_geometry import acquire_geometry_records
        from .geometry.fit import fit_geometry
        records_g, extra, geometry_fields, used, plans["geometry"] = acquire_geometry_records(
            obj, seed=stage_seed(seed, "acquire:geometry"), levels=levels, base_vertices=base_vertices,
            progress=stage("geometry: scan + reconstruct"))
        instruments.update(used)
        mesh = fit_geometry(records_g)
    elif geometry == "simplified-truth":
        report = stage("geometry: model")
        mesh = build_geometric_model(obj, levels=levels, base_vertices=base_vertices)
        report(1.0, f"{mesh.level_vertex_counts} vertices")
        records_g = GeometryRecords(level_vertices=mesh.vertices.astype(np.float64),
                                    level_faces=tuple(f.astype(np.int64) for f in mesh.level_faces),
                                    source=mesh.source,
                                    vertex_colors=None if mesh.vertex_colors is None
                                    else mesh.vertex_colors.astype(np.float64))
    else:
        raise ValueError(f"geometry={geometry!r}; allowed: {list(GEOMETRY_SOURCES)}")
    from .facility.outcome import ModalityFailed
    acquirers = _acquirers()
    for name in MODALITIES:
        if name not in modalities:
            continue
        try:
            records[name], plans[name], used = acquirers[name](
                obj, mesh, stage_seed(seed, f"acquire:{name}"), (plan_options or {}).get(name, {}),
                stage(f"{name.replace('_', ' ')}: acquire"))
        except ModalityFailed as err:   # this modality alone (e.g. no mode in band): the others go on
            plans[name] = {"failed": err.as_items()}
            continue
        instruments.update(used)
    manifest = {
        "schema": "physcan-bundle",
        "schema_version": "1.1",          # compact range-flow and range scans (docs/bundle.md)
        "object": {"name": obj.name, "description": f"virtual {obj.name} ({obj.material})",
                   **({"truth_recipe": obj.recipe} if obj.recipe else {}),
                   **({"preparation": obj.preparation} if getattr(obj, "preparation", None) else {})},
        "units": {"length": "m", "force": "N", "torque": "N*m", "time": "s", "frequency": "Hz",
                  "pressure": "Pa", "mass": "kg", "angle": "rad"},
        "frame": {"handedness": "right", "up": "+z", "support_plane_z": 0.0},
        "created_by": {"software": f"physcan {__version__}", "facility": "virtual", "seed": int(seed)},
        "instruments": instruments,
        "plan": plans,
    }
    if geometry_fields:
        manifest["geometry"] = geometry_fields
    return ScanBundle(manifest=manifest, geometry=records_g, deformation=records.get("deformation"),
                      contact_texture=records.get("contact_texture"), sound=records.get("sound"),
                      extra=extra)


def fit_bundle(bundle: ScanBundle, *, stage=None, bundle_id: dict | None = None,
               texture: bool = True, fit_options: dict | None = None) -> BehaviorModel:
    """Estimate a BehaviorModel from a scan bundle (any rig's); reads no truth.

    ``bundle_id`` (e.g. ``{"name": ..., "sha256": ...}``) is recorded in the provenance.
    With colour images in the bundle, vertex colours are projected from them (paper §4,
    texture mapping) and, with ``texture`` (the default), the per-corner texture atlas is
    packed into the model too. ``fit_options`` maps a modality to keyword arguments of its
    fit (e.g. ``{"sound": {"max_modes": 50}}``).
    """
    import dataclasses

    from .geometry.fit import fit_geometry
    stage = stage or (lambda name: null_progress)
    mesh = fit_geometry(bundle.geometry)
    if manifest_key(bundle.manifest, "geometry.images"):
        from .geometry.from_bundle import texture_from_bundle
        report = stage("geometry: texture map")
        mesh = texture_from_bundle(bundle, mesh)
        if not texture:
            mesh = dataclasses.replace(mesh, corner_uv=None, texture_png=None)
        report(1.0, "projected from the colour images")
    # No timings here: a model must be bit-identical for the same bundle.
    parts, residuals = {}, {}
    fitters = _fitters()
    for name in MODALITIES:
        if getattr(bundle, name) is None:
            continue
        parts[name] = fitters[name](bundle, mesh, progress=stage(f"{name.replace('_', ' ')}: fit"),
                                    **(fit_options or {}).get(name, {}))
        residuals[name] = parts[name].diagnostics
    provenance = {"bundle": bundle_id or {"name": bundle.name},
                  "software": f"physcan {__version__}",
                  "geometry_source": mesh.source,
                  "residuals": residuals,
                  "created_by": manifest_key(bundle.manifest, "created_by", {}),
                  **({"preparation": prep} if (prep := manifest_key(bundle.manifest, "object.preparation")) else {})}
    return BehaviorModel(name=bundle.name, mesh=mesh, provenance=provenance, **parts)


def failed_modalities(bundle: ScanBundle) -> dict:
    """{modality: [{"item", "why"}]} of the modalities the acquisition could not measure
    (``acquire_bundle``), in the form ``facility.outcome.merge_into_status`` takes."""
    plan = manifest_key(bundle.manifest, "plan") or {}
    return {k: v["failed"] for k, v in plan.items() if isinstance(v, dict) and v.get("failed")}


@dataclass(frozen=True)
class ScanResult:
    model_path: Path
    bundle_path: Path
    model: BehaviorModel
    seconds: dict
    #: Modalities the acquisition could not measure, with reasons (``failed_modalities``).
    failed: dict = None


def scan_object(obj, out_dir, *, seed: int = 0, modalities=None, levels: int = DEFAULTS["levels"],
                base_vertices: int = DEFAULTS["base_vertices"], plan_options: dict | None = None,
                geometry: str | None = None, texture: bool = True, stage=None,
                display_mesh=None) -> ScanResult:
    """Scan ``obj`` into ``out_dir/NAME.bundle/`` and ``out_dir/NAME.glb``.

    The model is fitted from the bundle as read back from disk, exactly as
    ``physcan fit`` would do it. Both files are written atomically. ``out_dir`` is claimed
    first (``physcan.outdir.claim_output``): an OutputError before any work if it cannot be
    written or another run holds it; a failed scan removes the ``out_dir`` it created while
    empty (a complete bundle written before a failed fit stays, for ``physcan fit``).

    ``display_mesh``: the user's mesh file ``obj`` was made from; its own detail and look
    become the model's display surface (``geometry.appearance``, ≤ 100k triangles).
    """
    from .bundle import bundle_hash, read_bundle, write_bundle
    from .modelfile import write_model
    from .modelfile.greens import PRODUCT_ENCODING
    from .outdir import claim_output
    out_dir = Path(out_dir)
    # Checked, locked and cleaned of killed runs' leftovers before acquiring (physcan.outdir).
    with claim_output(out_dir, is_dir=True, names=(f"{obj.name}.bundle", f"{obj.name}.glb")):
        t0 = time.perf_counter()
        bundle = acquire_bundle(obj, seed=seed, modalities=modalities, levels=levels,
                                base_vertices=base_vertices, plan_options=plan_options,
                                geometry=geometry, stage=stage)
        t1 = time.perf_counter()
        bundle_path = write_bundle(bundle, out_dir / f"{obj.name}.bundle")
        on_disk = read_bundle(bundle_path)
        model = fit_bundle(on_disk, stage=stage, texture=texture,
                           bundle_id={"name": bundle_path.name, "sha256": bundle_hash(bundle_path)})
        t2 = time.perf_counter()
        if display_mesh is not None:
            from .geometry.appearance import attach_display
            model = attach_display(model, display_mesh, obj.preparation or {}, stage=stage)
        t3 = time.perf_counter()
        model_path = write_model(model, out_dir / f"{obj.name}.glb", u_encoding=PRODUCT_ENCODING)
    return ScanResult(model_path=Path(model_path), bundle_path=Path(bundle_path), model=model,
                      seconds={"acquire": round(t1 - t0, 2), "fit": round(t2 - t1, 2),
                               **({"display": round(t3 - t2, 2)} if display_mesh is not None else {})},
                      failed=failed_modalities(on_disk))
