"""What each job kind does: the same Python API as the command line, in a work directory.

``run_job`` is called in a worker's job process (``worker``) with the job's checked options
(``options.check_options``) and a copy of its input, verified against its sha256. ``fit``
runs ``physcan.scan.fit_bundle`` on the uploaded bundle (what ``physcan fit`` does),
``scan`` and ``virtual`` run ``physcan.scan.scan_object`` (what ``physcan scan`` does). The
model is written into ``work_dir``; the worker stores it as a blob.
"""
from __future__ import annotations

from pathlib import Path


def _scan(target, work_dir: Path, options: dict, stage, display_mesh: Path | None = None):
    from ..scan import scan_object
    modalities = tuple(options["modalities"]) if options["modalities"] else None
    result = scan_object(target, work_dir / "out", seed=options["seed"], modalities=modalities,
                         levels=options["levels"], base_vertices=options["base_vertices"],
                         plan_options=options["plan_options"], geometry=options["geometry"],
                         texture=options["texture"], stage=stage, display_mesh=display_mesh)
    return result.model_path, result.model


def run_job(kind: str, options: dict, input_path: Path | None, input_name: str, work_dir: Path,
            stage) -> tuple[Path, str, dict]:
    """Run one job; ``(model_path, model_name, summary)``. ``stage(name) -> progress`` as in
    ``physcan.progress``. Raises PhyscanError / ValueError / OSError for a bad input."""
    from ..fit_status import fit_status
    from ..modelfile.summary import summarize_model
    work_dir = Path(work_dir)
    if kind == "fit":
        from ..bundle import bundle_hash, read_bundle
        from ..modelfile import write_model
        from ..modelfile.greens import PRODUCT_ENCODING
        from ..scan import fit_bundle
        records = read_bundle(input_path)
        model = fit_bundle(records, stage=stage, texture=options["texture"],
                           bundle_id={"name": input_name, "sha256": bundle_hash(input_path)},
                           fit_options={"sound": {"max_modes": options["max_modes"] or None}})
        model_path = write_model(model, work_dir / "model.glb", u_encoding=PRODUCT_ENCODING)  # as `physcan fit`
        name = Path(input_name).stem
        status = fit_status(model, records)
    elif kind == "scan":
        from ..facility.objects.registry import get_object
        from ..facility.objects.user_mesh import mesh_options
        params = {k: options[k] for k in ("young", "poisson", "density") if options[k] is not None}
        target = get_object(str(input_path), material=options["material"], **params,
                            **mesh_options(str(input_path), options["units"], options["size"], stage))
        model_path, model = _scan(target, work_dir, options, stage,   # the upload's own detail and look
                                  display_mesh=input_path if target.preparation else None)  # as `physcan scan`
        name, status = Path(input_name).stem, fit_status(model)
    elif kind == "virtual":
        from ..facility.objects.registry import get_object
        model_path, model = _scan(get_object(options["object"]), work_dir, options, stage)
        name, status = options["object"], fit_status(model)
    else:
        raise ValueError(f"job kind {kind!r}; allowed: fit, scan, virtual")
    return Path(model_path), name, {**summarize_model(model), "fit_status": status}
