"""The length unit and size of a user's mesh: ``--units mm|cm|m|in`` and ``--size 15cm``.

Mesh files carry no unit. A file in millimetres read as metres is 1000× too large, and
the facility's physics then fails far from the cause (no vibration modes in band, a
Green's function below the probe's noise). So a mesh's size is checked once, here: with
neither a unit nor a size given, a longest side outside ``PLAUSIBLE_SIZE_M`` stops with a
message naming the measured extent and the two options.
"""
from __future__ import annotations

import re

import numpy as np

#: Metres per unit.
UNITS = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "in": 0.0254}

#: Longest side (m) of an object the virtual facility is made for when the unit is not
#: given: the paper's objects are 10–30 cm; a tabletop probe and microphone cover 1 cm–2 m.
PLAUSIBLE_SIZE_M = (0.01, 2.0)

_SIZE = re.compile(r"^\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(mm|cm|m|in)\s*$")


def parse_size(text: str) -> float:
    """The length (m) of a size such as "15cm", "0.2 m", "150mm" or "6in".

    Raises
    ------
    ValueError
        If the text is not a positive number followed by one of mm, cm, m, in.
    """
    m = _SIZE.match(str(text))
    if not m or float(m.group(1)) <= 0:
        raise ValueError(f"--size {text!r}: expected a positive length with a unit, e.g. 15cm, "
                         f"0.2m, 150mm or 6in (units: {', '.join(UNITS)})")
    return float(m.group(1)) * UNITS[m.group(2)]


def scale_factor(vertices: np.ndarray, *, units: str | None = None, size=None,
                 name: str = "mesh") -> float:
    """The factor that takes the mesh's coordinates to metres.

    Parameters
    ----------
    vertices : (V, 3) float, the file's coordinates (unit unknown)
    units : "mm", "cm", "m", "in" or None
    size : the wanted longest side: a float in m, a string such as "15cm", or None
    name : what to call the mesh in messages (its file name)

    Returns
    -------
    float, metres per file unit: ``size / longest side`` with a size, ``UNITS[units]`` with a
    unit, else 1.0 when the longest side is in ``PLAUSIBLE_SIZE_M``.

    Raises
    ------
    ValueError
        For an unknown unit, both ``units`` and ``size`` given, a flat or empty mesh, or —
        with neither given — a longest side outside ``PLAUSIBLE_SIZE_M``; the message names
        the measured extent and what it would be in each unit.
    """
    v = np.asarray(vertices, dtype=np.float64)
    extent = np.ptp(v, axis=0) if len(v) else np.zeros(3)
    longest = float(extent.max())
    if not longest > 0:
        raise ValueError(f"{name}: the mesh has no extent ({extent.tolist()}); nothing to scale")
    if units is not None and size is not None:
        raise ValueError(f"{name}: give --units or --size, not both (--size {size!r} sets the "
                         "longest side whatever the unit)")
    if size is not None:
        target = parse_size(size) if isinstance(size, str) else float(size)
        if not target > 0:
            raise ValueError(f"{name}: size {size!r}; must be a positive length")
        return target / longest
    if units is not None:
        if units not in UNITS:
            raise ValueError(f"{name}: --units {units!r}; allowed: {', '.join(UNITS)}")
        return UNITS[units]
    lo, hi = PLAUSIBLE_SIZE_M
    if lo <= longest <= hi:
        return 1.0
    dims = " × ".join(f"{x:.4g}" for x in extent)
    as_units = ", ".join(f"as {u} {longest * k * 1e3:.3g} mm" for u, k in UNITS.items() if u != "m")
    direction = "large" if longest > hi else "small"
    raise ValueError(
        f"{name}: the mesh is {dims} file units (longest side {longest:.4g}); read as metres it "
        f"is too {direction} for the facility ({lo * 100:g} cm – {hi:g} m). The file has no unit: "
        f"pass --units mm|cm|m|in (read {as_units} long) or --size with the real longest "
        "side, e.g. --size 15cm")
