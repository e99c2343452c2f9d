"""Compact storage of the Green's function U in a model file (PHYSCAN_behavior 1.2).

U is (3n, 3n) float32 — 36·n² bytes, most of a model file. Two things make it smaller:

- **No stored zeros.** Only the free vertices' block columns j (``U[:, 3j:3j+3]``) with a
  non-zero entry are stored, listed in ``U.columns``; the others read as zeros. An all-zero
  U (a fit that measured nothing) stores no values at all.
- **Reduced precision (``encoding = "int8-block-scaled"``).** The rows are cut into blocks
  of ``block_rows`` = 24 (8 vertices); each block b of each stored scalar column c keeps its
  largest magnitude ``s_bc`` (float32, ``U.block_scale``, shape (ceil(3n / 24), 3k)) and
  its entries as normalized int8 ``q = round(127 · U_rc / s_bc)``, read back as
  ``U_rc = q / 127 · s_{r // 24, c}``: every entry is within ``s_bc / 254`` — 0.4 % of the
  largest response of its 8 vertices to that load, so the small far-field responses keep
  their precision too (one scale per whole column gave 0.9 % median, 2.6 % worst error on
  tiger point loads; per 24 rows 0.5 %, benchmarks/compact_model). Far below the fit's own
  error (multiresolution inference 20–30 % in the load's one-ring, Laplace fill 5–17 %:
  FIELD-NOTES). Size: 9·n² + 1.5·n² bytes instead of 36·n².
  ``encoding = "float32"`` stores the columns exactly (as a plain 1.1 array reference
  when no column is zero).

Layout of the extension's ``deformation.U`` object (docs/format.md):
``{"shape": [3n, 3n], "encoding": ..., "columns": ARRAY (k,) uint32,
"values": ARRAY (3n, 3k) float32 or int8 (normalized accessor), with int8 also
"block_rows": 24 and "block_scale": ARRAY (ceil(3n / 24), 3k) float32, and
"max_abs_error": float (m/Pa, the largest error of any entry)}``,
each ARRAY an ``{"accessor", "shape"}`` reference; 1.0/1.1 files hold a plain reference.
"""
from __future__ import annotations

import numpy as np

from ..errors import ModelFileError
from .fields import F32, U32

ENCODINGS = ("float32", "int8-block-scaled")
I8 = np.dtype(np.int8)
#: Rows per int8 scale block (8 vertices × 3 components).
BLOCK_ROWS = 24


def compact_columns(U: np.ndarray) -> np.ndarray:
    """Block-column ids j (uint32, ascending) of ``U`` (3n, 3n) with a non-zero entry."""
    n = U.shape[1] // 3
    nonzero = np.any(U.reshape(U.shape[0], n, 3) != 0, axis=(0, 2))
    return np.flatnonzero(nonzero).astype(np.uint32)


def quantize_blocks(values: np.ndarray, rows: int = BLOCK_ROWS) -> tuple[np.ndarray, np.ndarray]:
    """(int8 q (R, C), float32 scale (ceil(R / rows), C)) with
    ``values[r, c] ≈ q[r, c] / 127 · scale[r // rows, c]``, |error| ≤ scale / 254."""
    R, C = values.shape
    nb = -(-R // rows)
    padded = np.zeros((nb * rows, C))
    padded[:R] = values
    blocks = padded.reshape(nb, rows, C)
    scale = np.abs(blocks).max(axis=1).astype(np.float32)
    safe = np.where(scale > 0, scale, 1.0).astype(np.float64)[:, None, :]
    q = np.rint(blocks * (127.0 / safe)).clip(-127, 127).astype(np.int8).reshape(nb * rows, C)[:R]
    return np.ascontiguousarray(q), scale


def dequantize_blocks(q: np.ndarray, scale: np.ndarray, rows: int = BLOCK_ROWS) -> np.ndarray:
    """float32 ``q[r, c] / 127 · scale[r // rows, c]`` (the reader's and the viewer's rule)."""
    per_row = np.repeat(scale / np.float32(127.0), rows, axis=0)[:len(q)]
    return (q.astype(np.float32) * per_row).astype(np.float32)


def encode_greens_U(U: np.ndarray, chunk, encoding: str = "float32") -> dict:
    """The extension object for ``U`` (3n, 3n) float32, its arrays added to ``chunk``."""
    if encoding not in ENCODINGS:
        raise ValueError(f"U encoding={encoding!r}; allowed: {', '.join(ENCODINGS)}")
    cols = compact_columns(U)
    if encoding == "float32" and len(cols) == U.shape[1] // 3:
        return chunk.ref(U)                     # nothing to leave out: the plain 1.1 layout
    scalar_cols = (3 * cols[:, None] + np.arange(3)).ravel()
    values = np.ascontiguousarray(U[:, scalar_cols], dtype=F32)
    out = {"shape": [int(s) for s in U.shape], "encoding": encoding, "columns": chunk.ref(cols)}
    if encoding == "float32":
        out["values"] = chunk.ref(values)
        out["max_abs_error"] = 0.0
    else:
        q, scale = quantize_blocks(values)
        out["values"] = chunk.ref(q, normalized=True)
        out["block_rows"] = BLOCK_ROWS
        out["block_scale"] = chunk.ref(scale)
        out["max_abs_error"] = float(scale.max() / 254.0) if scale.size else 0.0
    return out


def decode_greens_U(ref: dict, rd, field: str = "deformation.U") -> np.ndarray:
    """U (3n, 3n) float32 from a 1.2 compact object or a 1.0/1.1 plain reference."""
    if "encoding" not in ref:
        return rd.array(ref, field, F32)
    encoding, shape = ref["encoding"], tuple(ref["shape"])
    if encoding not in ENCODINGS:
        raise ModelFileError(rd.file, f"{field}.encoding", encoding, ", ".join(ENCODINGS))
    if len(shape) != 2 or shape[0] != shape[1] or shape[0] % 3:
        raise ModelFileError(rd.file, f"{field}.shape", list(shape), "[3n, 3n]")
    n = shape[0] // 3
    cols = rd.array(ref["columns"], f"{field}.columns", U32)
    if cols.ndim != 1 or (len(cols) and (int(cols.max()) >= n or np.any(np.diff(cols.astype(np.int64)) <= 0))):
        raise ModelFileError(rd.file, f"{field}.columns", f"shape {cols.shape}",
                             f"ascending block-column ids below n = {n}")
    want = (shape[0], 3 * len(cols))
    if encoding == "float32":
        values = rd.array(ref["values"], f"{field}.values", F32)
    else:
        rows = ref.get("block_rows")
        if not isinstance(rows, int) or isinstance(rows, bool) or rows < 1:
            raise ModelFileError(rd.file, f"{field}.block_rows", rows, "a positive integer")
        q = rd.array(ref["values"], f"{field}.values", I8, normalized=True).reshape(want)
        scale = rd.array(ref["block_scale"], f"{field}.block_scale", F32)
        nb = -(-want[0] // rows)
        if scale.shape != (nb, want[1]):
            raise ModelFileError(rd.file, f"{field}.block_scale.shape", list(scale.shape), f"[{nb}, {want[1]}]")
        values = dequantize_blocks(q, scale, rows)
    if values.shape != want:
        raise ModelFileError(rd.file, f"{field}.values.shape", list(values.shape), f"{list(want)} (3n × 3k)")
    U = np.zeros(shape, F32)
    if len(cols):
        U[:, (3 * cols[:, None].astype(np.int64) + np.arange(3)).ravel()] = values
    return U
