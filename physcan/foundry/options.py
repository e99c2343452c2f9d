"""The options of each job kind, checked once when a job is submitted (the public boundary).

``check_options(kind, options)`` returns the options with every default filled in, or raises
PhyscanError naming the option, its value and what is allowed. The kinds mirror the command
line: ``fit`` is ``physcan fit`` on an uploaded bundle, ``scan`` is ``physcan scan`` on an
uploaded mesh, ``virtual`` is ``physcan scan tiger|pot|block`` on the virtual facility.
"""
from __future__ import annotations

from ..errors import PhyscanError
from ..modalities import MODALITIES

MODALITY_NAMES = MODALITIES
VIRTUAL_OBJECTS = ("tiger", "pot", "block", "foam_block")
UNITS = ("mm", "cm", "m", "in")

_SCAN = {"seed": (int, 0), "modalities": (list, None), "levels": (int, 2), "base_vertices": (int, 150),
         "geometry": (str, None), "texture": (bool, True), "plan_options": (dict, None)}
SPECS = {
    "fit": {"texture": (bool, True), "max_modes": (int, 100)},
    "scan": {**_SCAN, "material": (str, None), "units": (str, None), "size": (str, None),
             "young": (float, None), "poisson": (float, None), "density": (float, None)},
    "virtual": {**_SCAN, "object": (str, None)},
}
_RANGES = {"levels": (1, 4), "base_vertices": (20, 20000), "max_modes": (0, 100000), "seed": (0, 2 ** 63 - 1)}
_CHOICES = {"units": UNITS, "object": VIRTUAL_OBJECTS, "geometry": ("simplified-truth", "reconstructed")}


def _check_value(kind: str, key: str, value, want):
    where = f"{kind} option {key!r}"
    if want is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if want is int and isinstance(value, bool) or not isinstance(value, want):
        raise PhyscanError(f"{where} has value {value!r}; allowed: a {want.__name__} (or null)")
    if key in _RANGES and not _RANGES[key][0] <= value <= _RANGES[key][1]:
        raise PhyscanError(f"{where} has value {value!r}; allowed: {_RANGES[key][0]}…{_RANGES[key][1]}")
    if key in _CHOICES and value not in _CHOICES[key]:
        raise PhyscanError(f"{where} has value {value!r}; allowed: {', '.join(_CHOICES[key])}")
    if key == "modalities":
        bad = [m for m in value if m not in MODALITY_NAMES]
        if bad or not value:
            raise PhyscanError(f"{where} has value {value!r}; allowed: a non-empty list of {', '.join(MODALITY_NAMES)}")
    if want is float and not value > 0:
        raise PhyscanError(f"{where} has value {value!r}; allowed: > 0")
    return value


def check_options(kind: str, options: dict | None) -> dict:
    """``options`` of a ``kind`` job, checked, with defaults filled in."""
    if kind not in SPECS:
        raise PhyscanError(f"job kind {kind!r}; allowed: {', '.join(SPECS)}")
    options = dict(options or {})
    spec = SPECS[kind]
    unknown = sorted(set(options) - set(spec))
    if unknown:
        raise PhyscanError(f"{kind} options {unknown} unknown; allowed: {', '.join(sorted(spec))}")
    out = {}
    for key, (want, default) in spec.items():
        value = options.get(key)
        out[key] = default if value is None else _check_value(kind, key, value, want)
    if kind == "virtual" and out["object"] is None:
        raise PhyscanError(f"virtual option 'object' is required; allowed: {', '.join(VIRTUAL_OBJECTS)}")
    return out
