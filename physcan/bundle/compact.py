"""Compact arrays of bundle format 1.1: arrays on a stated grid, one deflate stream.

A compact array file (``.pcz``) is

1. the 8 bytes ``PHYSCAN\\x01``, then a little-endian uint32 H, then H bytes of UTF-8 JSON:
   ``{"rows": N, "columns": [...], "base": PATH, "based": [c, ...]}`` (``base``/``based``
   optional), one entry per column: ``{"step": s, "delta": bool, "int": "i1"|"i2"|"i4"|"i8"}``
   for a quantized column or ``{"step": 0, "float": "f8"}`` for an exact one;
2. one zlib (deflate) stream holding the columns one after the other, little-endian,
   N values each.

Column c is ``step · q`` (``step · cumsum(q)`` when ``delta``: row-to-row differences, for
columns that vary smoothly, e.g. time or scan points in pixel order), or the exact floats.
With ``base`` (the bundle path of another compact file with the same rows and steps and
no base of its own), the columns listed in ``based`` add that file's integers (after its
cumsum) to their own: flow starts seen from one view are the same for every probe on
physcan's rig, so they are stored once. Any language with zlib and JSON reads it.

Precision: a value is within ``step / 2`` of the one recorded. physcan's steps: flow
starts and displacements 1 µm (``FLOW_STEP_M``: error ≤ 0.5 µm, σ 0.29 µm, against a
range-flow noise of 200 µm on the virtual rig); range-scan points 10 µm (``SCAN_STEP_M``,
against 2.5 mm depth noise), confidence 1e-4, pixels exact; force logs and rub samples:
time 0.1 µs, positions 0.1 µm, forces 1e-5 and torques 1e-6 raw units (N and N·m at gain
1; the virtual sensor's noise is 5–10 mN and 0.2 mN·m). A rig whose noise is within
~100× of a step should keep 1.0's NPY/PLY files.
"""
from __future__ import annotations

import json
import zlib

import numpy as np

from physcan.errors import BundleError

FLOW_STEP_M = 1e-6
SCAN_STEP_M = 1e-5
CONFIDENCE_STEP = 1e-4
TIME_STEP_S = 1e-7
POSITION_STEP_M = 1e-7
FORCE_STEP = 1e-5              # raw force units (N at gain 1)
TORQUE_STEP = 1e-6             # raw torque units (N·m at gain 1)

#: Steps and row-differencing of the compact force log (t, Fx, Fy, Fz, Tx, Ty, Tz) and rub
#: samples (t, x, y, z, Fx … Tz, stroke) physcan writes in format 1.1.
FORCE_LOG = ([TIME_STEP_S] + [FORCE_STEP] * 3 + [TORQUE_STEP] * 3, [True] + [False] * 6)
RUB_SAMPLES = ([TIME_STEP_S] + [POSITION_STEP_M] * 3 + [FORCE_STEP] * 3 + [TORQUE_STEP] * 3 + [1.0],
               [True] * 4 + [False] * 7)


def _narrow(q: np.ndarray) -> np.ndarray:
    lo, hi = (int(q.min()), int(q.max())) if q.size else (0, 0)
    for dt in (np.int8, np.int16, np.int32):
        if np.iinfo(dt).min <= lo and hi <= np.iinfo(dt).max:
            return q.astype(dt)
    return q.astype(np.int64)


MAGIC = b"PHYSCAN\x01"


def encode_compact(array: np.ndarray, step, delta, base: np.ndarray | None = None,
                   base_name: str = "") -> bytes:
    """(N, C) float array → compact bytes on the grid ``step`` (C,) (0: exact),
    row-differenced where ``delta`` (C,) bool.

    ``base`` (N, C), optional: the values of the compact file ``base_name`` (same steps);
    columns that mostly repeat it are stored as differences from it (``based``)."""
    a = np.asarray(array, dtype=np.float64)
    a = a.reshape(len(a), -1)
    step = np.broadcast_to(np.asarray(step, dtype=np.float64), a.shape[1:]).copy()
    delta = np.broadcast_to(np.asarray(delta, dtype=bool), a.shape[1:]).copy()
    lossy = step > 0
    q = np.zeros(a.shape, dtype=np.int64)
    q[:, lossy] = np.rint(a[:, lossy] / step[lossy])
    header = {"rows": len(a), "columns": []}
    if base is not None and np.shape(base) == a.shape:
        qb = np.zeros(a.shape, dtype=np.int64)
        qb[:, lossy] = np.rint(np.asarray(base, dtype=np.float64)[:, lossy] / step[lossy])
        based = lossy & (np.mean(q == qb, axis=0) > 0.5)
        if based.any():
            q = q - qb * based
            header.update(base=base_name, based=np.flatnonzero(based).tolist())
    dq = np.where(delta & lossy, np.diff(q, axis=0, prepend=0), q)
    body = []
    for c in range(a.shape[1]):
        if lossy[c]:
            col = _narrow(dq[:, c])
            header["columns"].append({"step": float(step[c]), "delta": bool(delta[c]), "int": col.dtype.str[1:]})
        else:
            col = a[:, c]
            header["columns"].append({"step": 0, "float": "f8"})
        body.append(np.ascontiguousarray(col, dtype=col.dtype.newbyteorder("<")).tobytes())
    text = json.dumps(header, sort_keys=True, separators=(",", ":")).encode("utf-8")
    return MAGIC + len(text).to_bytes(4, "little") + text + zlib.compress(b"".join(body), 6)


def _ints(data: bytes, name: str, n_columns: int, all_ints: bool = False) -> dict:
    """A compact file's header fields, its values ``out`` (N, C) float64 (based columns
    still without their base) and the integers (cumsum applied) of its based columns —
    of every quantized column with ``all_ints`` (a base file)."""
    allowed = f"a compact array file (docs/bundle.md, format 1.1) with {n_columns} columns"
    try:
        if data[:8] != MAGIC:
            raise ValueError(f"starts with {data[:8]!r}, not {MAGIC!r}")
        h = int.from_bytes(data[8:12], "little")
        header = json.loads(data[12:12 + h].decode("utf-8"))
        body = zlib.decompress(data[12 + h:])
        n, cols = int(header["rows"]), header["columns"]
        if len(cols) != n_columns:
            raise ValueError(f"{len(cols)} columns")
        widths = [np.dtype("<" + (c["int"] if c["step"] else c["float"])) for c in cols]
        if any(w.kind not in ("i" if c["step"] else "f") for w, c in zip(widths, cols)):
            raise ValueError("column types must be i1/i2/i4/i8 (quantized) or f8 (exact)")
        step = np.array([float(c["step"]) for c in cols])
        if not np.all(np.isfinite(step)) or np.any(step < 0):
            raise ValueError(f"steps {step.tolist()} must be finite and ≥ 0")
        if len(body) != n * sum(w.itemsize for w in widths):
            raise ValueError(f"{len(body)} bytes of data for {n} rows")
        based = [int(c) for c in header.get("based", [])]
        if any(not 0 <= c < n_columns for c in based):
            raise ValueError(f"based columns {based}")
        out, ints, at = np.empty((n, n_columns)), {}, 0
        for k, (w, c) in enumerate(zip(widths, cols)):
            x = np.frombuffer(body, dtype=w, count=n, offset=at)
            at += n * w.itemsize
            if c["step"] and c.get("delta"):
                x = np.cumsum(x, dtype=np.int64)
            if c["step"] and (all_ints or k in based):
                ints[k] = x.astype(np.int64)
            np.multiply(x, step[k], out=out[:, k]) if c["step"] else out.__setitem__((slice(None), k), x)
    except (ValueError, KeyError, TypeError, IndexError, zlib.error) as exc:
        raise BundleError(name, "(format)", f"{type(exc).__name__}: {exc}", allowed) from None
    return {"n": n, "step": step, "out": out, "ints": ints, "base": header.get("base"), "based": based}


def decode_compact(data: bytes, name: str, n_columns: int, read=None, cache: dict | None = None) -> np.ndarray:
    """Compact bytes → (N, ``n_columns``) float64 (BundleError naming ``name``).

    ``read(path) -> bytes`` opens the base file a file names (another compact file of the
    same bundle); ``cache`` (a dict) keeps decoded base files across calls."""
    m = _ints(data, name, n_columns)
    out, step = m["out"], m["step"]
    if m["base"] is not None:
        base = m["base"]
        if read is None:
            raise BundleError(name, "base", base, "a compact file of this bundle (read with the bundle)")
        b = cache.get(base) if cache is not None else None
        if b is None:
            b = _ints(read(base), base, n_columns, all_ints=True)
            if cache is not None:
                cache[base] = b
        cols = m["based"]
        if (b["base"] is not None or b["n"] != m["n"] or not np.array_equal(b["step"][cols], step[cols])
                or any(c not in b["ints"] for c in cols)):
            raise BundleError(name, "base", base, f"a compact file with {m['n']} rows, the same steps "
                              "and no base of its own")
        for c in cols:
            out[:, c] = (m["ints"][c] + b["ints"][c]) * step[c]
    return out


#: Columns of a compact range scan (the 1.0 PLY's properties, one per column).
SCAN_COLUMNS = ("x", "y", "z", "confidence", "row", "col")


def encode_compact_scan(points: np.ndarray, confidence: np.ndarray, pixels: np.ndarray) -> bytes:
    """A range scan (points (N, 3) m sensor frame, confidence (N,), pixels (N, 2) row, col)
    → compact bytes: points on ``SCAN_STEP_M`` and confidence on ``CONFIDENCE_STEP``,
    pixels exact, all row-differenced (scans come in pixel order)."""
    a = np.column_stack([points, confidence, pixels]).astype(np.float64)
    return encode_compact(a, [SCAN_STEP_M] * 3 + [CONFIDENCE_STEP, 1.0, 1.0], [True, True, True, False, True, True])


def decode_compact_scan(data: bytes, name: str) -> dict:
    """Compact range-scan bytes → ``points``, ``confidence``, ``pixels`` as ``ply.decode_scan_ply``."""
    a = decode_compact(data, name, len(SCAN_COLUMNS))
    if len(a) == 0:
        raise BundleError(name, "q", 0, "at least one point",
                          "a range scan with no points carries no measurement; leave it out")
    bad = ~np.isfinite(a)
    if bad.any():
        r, c = (int(i) for i in np.argwhere(bad)[0])
        raise BundleError(name, f"row {r}, column {c} ({SCAN_COLUMNS[c]})", float(a[r, c]), "a finite number")
    pix = a[:, 4:6]
    if not np.all(pix == np.round(pix)):
        raise BundleError(name, "row/col", "non-integer pixels", "integer pixel indices (step 1)")
    return {"points": np.ascontiguousarray(a[:, :3]), "confidence": a[:, 3].copy(),
            "pixels": pix.astype(np.int32)}
