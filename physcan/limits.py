"""The one place where physcan's input limits are declared: sizes, depths and magnitudes.

Readers check what a file *says* (a declared size, a nesting depth, a number) against these
limits before trusting it, so a hostile or broken input ends in a clear error (exit 2) and
never in a traceback, a 6 GB allocation or a silent drop.

Every limit can be raised for a legitimate large input through an environment variable
named in its docstring (read when the check runs, so a test or a script may set it):

==============================  ==============  ==================================================
environment variable            default         what it bounds
==============================  ==============  ==================================================
``PHYSCAN_JSON_MAX_BYTES``      64 MiB          a JSON document (bundle.json, a model's JSON chunk)
``PHYSCAN_JSON_MAX_DEPTH``      64              nesting of arrays and objects in a JSON document
``PHYSCAN_ZIP_MAX_ENTRY_BYTES`` 1 GiB           one zip member's uncompressed size
``PHYSCAN_ZIP_MAX_TOTAL_BYTES`` 4 GiB           the sum of a zip's uncompressed sizes
``PHYSCAN_ZIP_MAX_RATIO``       200             uncompressed/compressed size of a member over 1 MiB
``PHYSCAN_ZIP_MAX_ENTRIES``     100000          members in one zip
==============================  ==============  ==================================================

The zip limits bound what reading a bundle can allocate: a member is read whole, so the peak
memory of a read is at most ``PHYSCAN_ZIP_MAX_ENTRY_BYTES`` above the reader's own needs,
and a member whose declared size passes the limits is still never decompressed past that
size (``zipfile`` stops at the declared size and checks the CRC).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass

MiB = 1 << 20
GiB = 1 << 30


def _env_int(name: str, default: int) -> int:
    text = os.environ.get(name)
    if text is None or not text.strip():
        return default
    try:
        value = int(text)
    except ValueError:
        raise ValueError(f"environment variable {name}={text!r}; allowed: a positive integer") from None
    if value <= 0:
        raise ValueError(f"environment variable {name}={text!r}; allowed: a positive integer")
    return value


def json_max_bytes() -> int:
    """Largest JSON document read, in bytes (``PHYSCAN_JSON_MAX_BYTES``, default 64 MiB)."""
    return _env_int("PHYSCAN_JSON_MAX_BYTES", 64 * MiB)


def json_max_depth() -> int:
    """Deepest nesting of arrays/objects read (``PHYSCAN_JSON_MAX_DEPTH``, default 64;
    bundle.json and glTF need fewer than 10)."""
    return _env_int("PHYSCAN_JSON_MAX_DEPTH", 64)


@dataclass(frozen=True)
class ZipLimits:
    """Limits on a zip bundle, checked on the central directory before any member is read.

    Attributes
    ----------
    max_entry_bytes : int, one member's uncompressed size (bytes)
    max_total_bytes : int, all members' uncompressed sizes together (bytes)
    max_ratio : float, uncompressed / compressed size of a member larger than
        ``ratio_floor_bytes`` (deflate reaches ~1030 on all-zero data; real bundle members,
        NPY floats and 16-bit WAV, compress 1–10×)
    ratio_floor_bytes : int, members up to this size are not ratio-checked (small files of
        zeros compress well and are harmless)
    max_entries : int, members in the archive
    """

    max_entry_bytes: int = GiB
    max_total_bytes: int = 4 * GiB
    max_ratio: float = 200.0
    ratio_floor_bytes: int = MiB
    max_entries: int = 100_000


def zip_limits() -> ZipLimits:
    """The zip limits in force: the defaults overridden by the ``PHYSCAN_ZIP_*`` variables."""
    d = ZipLimits()
    return ZipLimits(max_entry_bytes=_env_int("PHYSCAN_ZIP_MAX_ENTRY_BYTES", d.max_entry_bytes),
                     max_total_bytes=_env_int("PHYSCAN_ZIP_MAX_TOTAL_BYTES", d.max_total_bytes),
                     max_ratio=float(_env_int("PHYSCAN_ZIP_MAX_RATIO", int(d.max_ratio))),
                     ratio_floor_bytes=d.ratio_floor_bytes,
                     max_entries=_env_int("PHYSCAN_ZIP_MAX_ENTRIES", d.max_entries))


class JSONLimitError(ValueError):
    """A JSON document over a declared limit; ``field`` says which ("size" or "depth")."""

    def __init__(self, field: str, value, allowed: str):
        self.field, self.value, self.allowed = field, value, allowed
        super().__init__(f"{field} {value}; allowed: {allowed}")


def json_depth(obj) -> int:
    """Nesting depth of a parsed JSON value (a scalar is 0, ``[]`` is 1), without recursion."""
    deepest, stack = 0, [(obj, 0)]
    while stack:
        value, depth = stack.pop()
        if isinstance(value, dict):
            value = list(value.values())
        if isinstance(value, list):
            depth += 1
            deepest = max(deepest, depth)
            stack.extend((v, depth) for v in value if isinstance(v, (dict, list)))
    return deepest


def loads_json_limited(data: bytes, **kw):
    """``json.loads`` of ``data`` (UTF-8 bytes) under the size and depth limits.

    Raises
    ------
    JSONLimitError
        If ``data`` is longer than ``json_max_bytes()`` or nests deeper than
        ``json_max_depth()``; the size is checked before parsing, and a nesting too deep for
        Python's parser (a ``RecursionError``) is reported as the depth limit too.
    UnicodeDecodeError, json.JSONDecodeError
        As ``json.loads`` does.
    """
    max_bytes, max_depth = json_max_bytes(), json_max_depth()
    if len(data) > max_bytes:
        raise JSONLimitError("size", f"{len(data)} bytes", f"≤ {max_bytes} bytes (PHYSCAN_JSON_MAX_BYTES)")
    try:
        obj = json.loads(data.decode("utf-8"), **kw)
    except RecursionError:
        raise JSONLimitError("depth", "too deep to parse", f"≤ {max_depth} levels of nesting "
                             "(PHYSCAN_JSON_MAX_DEPTH)") from None
    depth = json_depth(obj)
    if depth > max_depth:
        raise JSONLimitError("depth", f"{depth} levels", f"≤ {max_depth} levels of nesting (PHYSCAN_JSON_MAX_DEPTH)")
    return obj


#: Plausible magnitudes of the measured columns at the bundle boundary, SI units: column
#: name → (largest |value|, unit). Far outside any rig physcan models (the virtual probe
#: pushes ≤ 5 N, rubs at ≤ 1 m/s, pings with ≤ 1 N·s) yet far inside float64, so a value
#: past them is a unit mix-up or a corrupt file, never a measurement; the fit would
#: otherwise drop the record silently or overflow.
MAGNITUDES = {
    "t": (1e10, "s"),          # Unix-epoch timestamps pass
    "x": (100.0, "m"), "y": (100.0, "m"), "z": (100.0, "m"),
    "x0": (100.0, "m"), "y0": (100.0, "m"), "z0": (100.0, "m"),
    "dx": (100.0, "m"), "dy": (100.0, "m"), "dz": (100.0, "m"),
    "Fx": (1e4, "N"), "Fy": (1e4, "N"), "Fz": (1e4, "N"),
    "Tx": (1e3, "N*m"), "Ty": (1e3, "N*m"), "Tz": (1e3, "N*m"),
    "speed_m_s": (100.0, "m/s"),
    "normal_force_n": (1e4, "N"),
    "impulse_n_s": (1e3, "N*s"),
}


def magnitude_range(column: str) -> str:
    """The documented range of ``column``, e.g. ``"|Fz| ≤ 1e+04 N"``."""
    limit, unit = MAGNITUDES[column]
    return f"|{column}| ≤ {limit:g} {unit} (physcan.limits.MAGNITUDES)"


def first_implausible(values, columns) -> tuple[int, int] | None:
    """(row, column index) of the first value of the (N, len(columns)) float array
    ``values`` outside ``MAGNITUDES``, or None. Columns without a declared range pass."""
    import numpy as np
    values = np.asarray(values, dtype=np.float64).reshape(len(values), -1)
    for c, column in enumerate(columns):
        if column in MAGNITUDES:
            bad = np.flatnonzero(~(np.abs(values[:, c]) <= MAGNITUDES[column][0]))
            if len(bad):
                return int(bad[0]), c
    return None
