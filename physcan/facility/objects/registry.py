"""Ground-truth objects by name ("tiger", "pot", "block", "foam_block") or by mesh file path."""
from __future__ import annotations

import dataclasses
from pathlib import Path

from physcan.bundle.keys import manifest_key
from physcan.facility.objects.block import make_block
from physcan.facility.objects.foam_block import make_foam_block
from physcan.facility.objects.pot import make_pot
from physcan.facility.objects.tiger import make_tiger
from physcan.facility.objects.user_mesh import SUFFIXES, load_user_object
from physcan.facility.objects.virtual_object import VirtualObject

OBJECTS = {"tiger": make_tiger, "pot": make_pot, "block": make_block, "foam_block": make_foam_block}


def get_object(name_or_path, material=None, **params) -> VirtualObject:
    """The named built-in object (``params`` go to its maker, e.g. ``resolution``), or a user
    mesh file loaded with ``material`` (default "plastic"; ``params`` go to
    ``load_user_object``, e.g. ``units``, ``size``, ``progress``). Deterministic.

    Raises
    ------
    ValueError
        For an unknown name (the message lists the allowed names), or a ``material`` given
        for the tiger or pot (their materials are part of the truth).
    """
    key = str(name_or_path)
    if key in OBJECTS:
        if material is not None:
            if key != "block":
                raise ValueError(f"material={material!r} cannot be set for {key!r}; "
                                 "its material is fixed (use a mesh path or 'block')")
            params["material"] = material
        return dataclasses.replace(OBJECTS[key](**params), recipe={"object": key, "params": dict(params)})
    if Path(key).suffix.lower() in SUFFIXES:
        return load_user_object(key, "plastic" if material is None else material, **params)
    raise ValueError(f"unknown object {key!r}; allowed: {', '.join(OBJECTS)} or a mesh file "
                     f"path ending in {', '.join(SUFFIXES)}")


def truth_from_manifest(manifest: dict) -> VirtualObject | None:
    """The ground truth a virtual scan was made of (its manifest's ``object.truth_recipe``),
    for grading a model in reports and benchmarks; None for real rigs or when absent."""
    if manifest_key(manifest, "created_by.facility") != "virtual" \
            or not isinstance(manifest_key(manifest, "object.truth_recipe"), dict):
        return None
    name = manifest_key(manifest, "object.truth_recipe.object")
    if name not in OBJECTS:
        return None
    return get_object(name, **dict(manifest_key(manifest, "object.truth_recipe.params") or {}))
