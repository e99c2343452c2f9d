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

Version 2 (magic ``PHYSCAN\x02``) adds the header key ``ray`` {fx, fy, cx, cy, skew}: a
range scan's x and y columns are then residuals from the pixel's ray through the stored z
(``encode_compact_scan``); version-1 readers refuse such a file instead of misreading it.

Precision: a value is within ``step / 2`` of the one recorded. physcan's steps: flow
starts and displacements 1 µm (``FLOW_STEP_M``: error ≤ 0.5 µm, σ 0.29 µm, against a
range-flow noise of 200 µm on the virtual rig); range-scan points 20 µm (``SCAN_STEP_M``:
σ 5.8 µm against a depth noise of 2.5 mm at 0.8 m, 0.45 mm at the nearest 0.34 m),
confidence 1e-3, pixels exact; force logs: time 0.1 µs, forces 1e-5 and torques 1e-6 raw
units (N and N·m at gain 1; the virtual sensor's noise is 5–10 mN and 0.2 mN·m); rub
samples: time 0.1 µs, positions 1 µm (noise 10 µm), forces 1e-4 and torques 1e-5 raw
units. A rig whose noise is within ~30× of a step should keep 1.0's NPY/PLY files.
"""
from __future__ import annotations

import json
import zlib

import numpy as np

from physcan.errors import BundleError

FLOW_STEP_M = 1e-6
SCAN_STEP_M = 2e-5
CONFIDENCE_STEP = 1e-3
TIME_STEP_S = 1e-7
POSITION_STEP_M = 1e-7
FORCE_STEP = 1e-5              # raw force units (N at gain 1)
TORQUE_STEP = 1e-6             # raw torque units (N·m at gain 1)
#: A rub's tip position, force and torque steps (1 µm against the rubber's 10 µm position
#: noise, 1e-4 and 1e-5 raw units against the sensor's 5–10 mN and 0.2 mN·m: σ of the
#: rounding 1/35, 1/170 and 1/70 of the noise; the contact-texture fit reads no torque).
RUB_POSITION_STEP_M = 1e-6
RUB_FORCE_STEP = 1e-4
RUB_TORQUE_STEP = 1e-5

#: Steps and row-differencing of the compact force log (t, Fx, Fy, Fz, Tx, Ty, Tz) and rub
#: samples (t, x, y, z, Fx … Tz, stroke) physcan writes in format 1.1.
FORCE_LOG = ([TIME_STEP_S] + [FORCE_STEP] * 3 + [TORQUE_STEP] * 3, [True] + [False] * 6)
RUB_SAMPLES = ([TIME_STEP_S] + [RUB_POSITION_STEP_M] * 3 + [RUB_FORCE_STEP] * 3 + [RUB_TORQUE_STEP] * 3 + [1.0],
               [True] * 4 + [False] * 7)


def _narrow(q: np.ndarray) -> np.ndarray:
    lo, hi = (int(q.min()), int(q.max())) if q.size else (0, 0)
    for dt in (np.int8, np.int16, np.int32):
        if np.iinfo(dt).min <= lo and hi <= np.iinfo(dt).max:
            return q.astype(dt)
    return q.astype(np.int64)


MAGIC = b"PHYSCAN\x01"
#: A compact file whose header may hold ``ray`` (a range scan's x, y as residuals from the
#: pixel ray, ``encode_compact_scan``); readers of version 1 refuse it rather than misread it.
MAGIC_RAY = b"PHYSCAN\x02"


def encode_compact(array: np.ndarray, step, delta, base: np.ndarray | None = None,
                   base_name: str = "", extra_header: dict | None = None) -> bytes:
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
    header = {"rows": len(a), "columns": [], **(extra_header or {})}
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
    magic = MAGIC_RAY if "ray" in header else MAGIC
    return magic + len(text).to_bytes(4, "little") + text + zlib.compress(b"".join(body), 6)


#: deflate's largest expansion (RFC 1951: 258 bytes from 2 bits) is ~1032:1.
_MAX_RATIO = 1032


def _inflate(payload: bytes, expected: int, n: int) -> bytes:
    """The deflate stream ``payload`` decompressed to exactly ``expected`` bytes, never more
    (a header that claims more rows than its stream can hold, or a stream that holds more
    than its rows, is refused before anything is allocated for it)."""
    if n < 0 or expected > _MAX_RATIO * len(payload) + 1024:
        raise ValueError(f"{n} rows cannot come from {len(payload)} compressed bytes")
    d = zlib.decompressobj()
    body = d.decompress(payload, expected)
    if len(body) != expected:
        raise ValueError(f"{len(body)} bytes of data for {n} rows ({expected} expected)")
    if d.unconsumed_tail and d.decompress(d.unconsumed_tail, 1):
        raise ValueError(f"more data than {n} rows ({expected} bytes)")
    return body


def _ints(data: bytes, name: str, n_columns: int, all_ints: bool = False) -> dict:
    """A compact file's header fields, its values ``out`` (N, C) float64 (based columns
    still without their base) and the integers (cumsum applied) of its based columns —
    of every quantized column with ``all_ints`` (a base file)."""
    allowed = f"a compact array file (docs/bundle.md, format 1.1) with {n_columns} columns"
    try:
        if data[:8] not in (MAGIC, MAGIC_RAY):
            raise ValueError(f"starts with {data[:8]!r}, not {MAGIC!r} or {MAGIC_RAY!r}")
        h = int.from_bytes(data[8:12], "little")
        header = json.loads(data[12:12 + h].decode("utf-8"))
        n, cols = int(header["rows"]), header["columns"]
        if len(cols) != n_columns:
            raise ValueError(f"{len(cols)} columns")
        widths = [np.dtype("<" + (c["int"] if c["step"] else c["float"])) for c in cols]
        if any(w.kind not in ("i" if c["step"] else "f") for w, c in zip(widths, cols)):
            raise ValueError("column types must be i1/i2/i4/i8 (quantized) or f8 (exact)")
        step = np.array([float(c["step"]) for c in cols])
        if not np.all(np.isfinite(step)) or np.any(step < 0):
            raise ValueError(f"steps {step.tolist()} must be finite and ≥ 0")
        body = _inflate(data[12 + h:], n * sum(w.itemsize for w in widths), n)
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
    return {"n": n, "step": step, "out": out, "ints": ints, "base": header.get("base"), "based": based,
            "ray": header.get("ray") if data[:8] == MAGIC_RAY else None}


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


def _ray_slopes(ray: dict, pixels: np.ndarray) -> np.ndarray:
    """(N, 2) x/z and y/z of each pixel's ray for pinhole ``ray`` {fx, fy, cx, cy, skew}
    (u = fx x/z + skew y/z + cx, v = fy y/z + cy; pixels (N, 2) row v, column u)."""
    v, u = pixels[:, 0].astype(np.float64), pixels[:, 1].astype(np.float64)
    sy = (v - ray["cy"]) / ray["fy"]
    return np.column_stack([(u - ray["cx"] - ray["skew"] * sy) / ray["fx"], sy])


def encode_compact_scan(points: np.ndarray, confidence: np.ndarray, pixels: np.ndarray,
                        intrinsics: np.ndarray | None = None) -> bytes:
    """A range scan (points (N, 3) m sensor frame, confidence (N,), pixels (N, 2) row, col)
    → compact bytes: z on ``SCAN_STEP_M`` and confidence on ``CONFIDENCE_STEP``, pixels
    exact, all row-differenced (scans come in pixel order). With the scanner's pinhole
    ``intrinsics`` (3, 3), x and y are stored as their residuals from the pixel's ray through
    the stored z (``_ray_slopes``; a scanner's points lie on their rays, so the residuals are
    round-off and deflate to almost nothing) on the same step, else as they are. Every
    coordinate reads back within ``SCAN_STEP_M / 2``."""
    P = np.asarray(points, dtype=np.float64)
    px = np.asarray(pixels)
    header, cols = None, P
    if intrinsics is not None:
        K = np.asarray(intrinsics, dtype=np.float64)
        header = {"ray": {"fx": float(K[0, 0]), "fy": float(K[1, 1]), "cx": float(K[0, 2]),
                          "cy": float(K[1, 2]), "skew": float(K[0, 1])}}
        z = np.rint(P[:, 2] / SCAN_STEP_M) * SCAN_STEP_M       # the z the reader will see
        cols = np.column_stack([P[:, :2] - _ray_slopes(header["ray"], px) * z[:, None], P[:, 2]])
    a = np.column_stack([cols, confidence, px]).astype(np.float64)
    return encode_compact(a, [SCAN_STEP_M] * 3 + [CONFIDENCE_STEP, 1.0, 1.0], [True, True, True, False, True, True],
                          extra_header=header)


def decode_compact_scan(data: bytes, name: str) -> dict:
    """Compact range-scan bytes → ``points``, ``confidence``, ``pixels`` as ``ply.decode_scan_ply``."""
    m = _ints(data, name, len(SCAN_COLUMNS))
    if m["base"] is not None:
        raise BundleError(name, "base", m["base"], "no base (a range scan is stored on its own)")
    a = m["out"]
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
    points = np.ascontiguousarray(a[:, :3])
    ray = m["ray"]
    if ray is not None:
        try:
            ray = {k: float(ray[k]) for k in ("fx", "fy", "cx", "cy", "skew")}
            if not (np.isfinite(list(ray.values())).all() and ray["fx"] > 0 and ray["fy"] > 0):
                raise ValueError
        except (KeyError, TypeError, ValueError):
            raise BundleError(name, "(header) ray", ray, "{fx, fy > 0, cx, cy, skew}: finite numbers (pixels)") from None
        points[:, :2] += _ray_slopes(ray, pix) * points[:, 2:3]
    return {"points": points, "confidence": a[:, 3].copy(), "pixels": pix.astype(np.int32)}
