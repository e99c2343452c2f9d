"""The paper's validation step: predict a bundle's held-out measurements from a model.

Each modality's ``validate_<m>(model, bundle) -> dict`` predicts what its instruments
recorded for the measurements the plan held out of the fit, and reports the error.
"""
from __future__ import annotations

from .bundle.records import ScanBundle
from .modelfile.behavior import BehaviorModel


def _validators():
    from .contact_texture.validate import validate_contact_texture
    from .deformation.validate import validate_deformation
    from .sound.validate import validate_sound
    return {"deformation": validate_deformation, "contact_texture": validate_contact_texture,
            "sound": validate_sound}


def validate_model(model: BehaviorModel, bundle: ScanBundle, *, progress=None) -> dict:
    """Per modality: the validator's error figures, or ``None`` with a reason when the model
    or the bundle lacks that modality.

    Returns
    -------
    dict mapping "deformation", "contact_texture", "sound" to a dict of figures, each with
    ``"status"``: ``"validated"`` or ``"skipped"`` (and ``"reason"``).
    ``progress``: optional callable ``progress(fraction_done, message)``.
    """
    if model.mesh.level_vertex_counts[-1] != len(bundle.geometry.level_vertices):
        raise ValueError(
            f"model {model.name!r} has {model.mesh.level_vertex_counts[-1]} vertices but the bundle's "
            f"registration mesh has {len(bundle.geometry.level_vertices)}: they were not made from the "
            "same scan")
    out = {}
    validators = _validators()
    for i, (name, validate) in enumerate(validators.items()):
        if progress:
            progress(i / len(validators), name.replace("_", " "))
        part, records = getattr(model, name), getattr(bundle, name)
        if part is None or records is None:
            lacking = "model" if part is None else "bundle"
            out[name] = {"status": "skipped", "reason": f"the {lacking} has no {name.replace('_', ' ')}"}
        else:
            out[name] = {"status": "validated", **validate(model, bundle)}
    if progress:
        progress(1.0, "done")
    return out
