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
- **Near field refined (``encoding = "int8-near-refined"``, 1.3; what ``physcan scan``
  and ``physcan fit`` write).** int8 blocks of ``NEAR_BLOCK_ROWS`` = 96 rows, plus, for
  every stored block column j, the 3 × 3 blocks of the free vertices i within
  ``near.radius_m`` (``NEAR_RADIUS_EDGES`` = 4.5 mean edges of the model level, three
  default probe radii) of vertex j a second time: the int8 residual
  ``U − (int8 base)`` on a float32 scale per scalar column, read back as
  ``U_rc = q / 127 · s_{r // rows, c} + q' / 127 · s'_c``. The viewer's contact solver
  (James & Pai 1999) inverts C = U_SS over the touched vertices S, all within two probe
  radii of each other, so its force sees only these near entries, now within
  ``s'_c / 254`` (about 1/64 000 of the block scale); the far field keeps int8 (the
  displacement shown, 0.4–1.2 % of a point load's, benchmarks/compact_model). On the
  scanned tiger every 2 mm poke is within 0.1 % of the float32 model's at ~30 % of its
  bytes (docs/format.md).

Layout of the extension's ``deformation.U`` object (docs/format.md):
``{"shape": [3n, 3n], "encoding": ..., "columns": ARRAY (k,) uint32,
"values": ARRAY (3n, 3k) float32 or int8 (normalized accessor), with int8 also
"block_rows": 24 and "block_scale": ARRAY (ceil(3n / 24), 3k) float32, and
"max_abs_error": float (m/Pa, the largest error of any entry)}``; int8-near-refined adds
``"near": {"radius_m": float, "offsets": ARRAY (k + 1,) uint32, "rows": ARRAY (m,) uint16
(uint32 when n > 65535), "values": ARRAY (m, 9) int8 (normalized), "scale": ARRAY (3k,)
float32}``: the pairs p in ``offsets[s] … offsets[s+1]`` are the near vertices
``rows[p]`` (ascending) of stored column s, ``values[p, 3a + b]`` the residual of
``U[3 rows[p] + a, 3 columns[s] + b]``,
each ARRAY an ``{"accessor", "shape"}`` reference; 1.0/1.1 files hold a plain reference.
"""
from __future__ import annotations

import numpy as np

from ..errors import ModelFileError
from .fields import F32, U32

ENCODINGS = ("float32", "int8-block-scaled", "int8-near-refined")
#: The encoding ``physcan scan`` and ``physcan fit`` write (``write_model``'s default stays
#: the exact float32).
PRODUCT_ENCODING = "int8-near-refined"
I8, U16 = np.dtype(np.int8), np.dtype(np.uint16)
#: Rows per int8 scale block (8 vertices × 3 components).
BLOCK_ROWS = 24
#: Rows per scale block of the near-refined base: the far field only shows displacement.
NEAR_BLOCK_ROWS = 96
#: Near-field radius in mean edge lengths of the model level (the default probe radius is
#: 1.5 edges; a 2 mm poke on the scanned tiger touched vertices up to 4.1 edges apart).
NEAR_RADIUS_EDGES = 4.5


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


def near_pairs(positions: np.ndarray, columns: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """CSR of the near field: ``offsets`` (k + 1,) uint32 and ``rows`` (m,) int64, the free
    vertices i (ascending) within ``radius`` m of vertex ``columns[s]``, for ``positions``
    (n, 3) m of the free vertices."""
    from scipy.spatial import cKDTree

    X = np.asarray(positions, dtype=np.float64)
    hits = cKDTree(X).query_ball_point(X[np.asarray(columns, dtype=np.int64)], radius) if len(columns) else []
    rows = [np.sort(np.asarray(h, dtype=np.int64)) for h in hits]
    offsets = np.zeros(len(rows) + 1, dtype=np.uint32)
    offsets[1:] = np.cumsum([len(r) for r in rows])
    return offsets, (np.concatenate(rows) if rows else np.zeros(0, np.int64))


def _near_index(offsets: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(r (m, 9), c (m, 9)) indices into the stored values (3n, 3k) of each pair's 3 × 3 block."""
    s = np.repeat(np.arange(len(offsets) - 1), np.diff(offsets.astype(np.int64)))
    ab = np.arange(9)
    return 3 * rows[:, None] + ab // 3, 3 * s[:, None] + ab % 3


def _refine_near(values: np.ndarray, base: np.ndarray, near, chunk) -> tuple[dict, float]:
    """The ``near`` object (residual of ``values`` over ``base`` on the near pairs) and its
    largest entry error (m/Pa)."""
    positions, radius, cols = near
    offsets, rows = near_pairs(positions, cols, radius)
    r, c = _near_index(offsets, rows)
    residual = np.zeros(values.shape)
    residual[r, c] = values[r, c].astype(np.float64) - base[r, c]
    q, scale = quantize_blocks(residual, len(values) or 1)          # one block: a scale per column
    scale = scale.reshape(-1)
    row_dtype = U16 if len(values) // 3 <= np.iinfo(np.uint16).max + 1 else U32
    out = {"radius_m": float(radius), "offsets": chunk.ref(offsets), "rows": chunk.ref(rows.astype(row_dtype)),
           "values": chunk.ref(np.ascontiguousarray(q[r, c]), normalized=True), "scale": chunk.ref(scale)}
    return out, float(scale.max() / 254.0) if scale.size else 0.0


def encode_greens_U(U: np.ndarray, chunk, encoding: str = "float32", near=None) -> dict:
    """The extension object for ``U`` (3n, 3n) float32, its arrays added to ``chunk``.

    ``near`` (int8-near-refined only): (positions (n, 3) m of the free vertices, radius m)."""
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
        return out
    rows = NEAR_BLOCK_ROWS if encoding == "int8-near-refined" else BLOCK_ROWS
    q, scale = quantize_blocks(values, rows)
    out["values"] = chunk.ref(q, normalized=True)
    out["block_rows"] = rows
    out["block_scale"] = chunk.ref(scale)
    out["max_abs_error"] = float(scale.max() / 254.0) if scale.size else 0.0
    if encoding == "int8-near-refined":
        if near is None:
            raise ValueError("U encoding 'int8-near-refined' needs near=(free-vertex positions (n, 3) m, radius m)")
        out["near"], out["near_max_abs_error"] = _refine_near(values, dequantize_blocks(q, scale, rows),
                                                              (*near, cols), chunk)
    return out


def _add_near(values: np.ndarray, near, rd, field: str, n: int) -> np.ndarray:
    """``values`` (3n, 3k) float32 with the near-field residuals of ``near`` added."""
    if not isinstance(near, dict):
        raise ModelFileError(rd.file, field, near, "the near-field object of int8-near-refined (docs/format.md)")
    k = values.shape[1] // 3
    offsets = rd.array(near["offsets"], f"{field}.offsets", U32).astype(np.int64)
    if offsets.shape != (k + 1,) or offsets[0] != 0 or np.any(np.diff(offsets) < 0):
        raise ModelFileError(rd.file, f"{field}.offsets", f"shape {offsets.shape}",
                             f"{k + 1} non-decreasing pair offsets from 0")
    m = int(offsets[-1])
    dtype = U16 if rd.component_dtype(near["rows"]) == U16 else U32
    rows = rd.array(near["rows"], f"{field}.rows", dtype).astype(np.int64)
    q = rd.array(near["values"], f"{field}.values", I8, normalized=True)
    scale = rd.array(near["scale"], f"{field}.scale", F32)
    if rows.shape != (m,) or q.shape != (m, 9) or scale.shape != (3 * k,):
        raise ModelFileError(rd.file, field, f"rows {list(rows.shape)}, values {list(q.shape)}, scale {list(scale.shape)}",
                             f"rows ({m},), values ({m}, 9), scale ({3 * k},)")
    if m and (int(rows.max()) >= n or len(np.unique(rows + n * np.repeat(np.arange(k), np.diff(offsets)))) != m):
        raise ModelFileError(rd.file, f"{field}.rows", "an id ≥ n or a pair twice", f"distinct vertex ids below n = {n}")
    r, c = _near_index(offsets, rows)
    values[r, c] += q.astype(F32) * (scale / np.float32(127.0))[c]
    return values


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
        if encoding == "int8-near-refined":
            values = _add_near(values, ref.get("near"), rd, f"{field}.near", n)
    if values.shape != want:
        raise ModelFileError(rd.file, f"{field}.values.shape", list(values.shape), f"{list(want)} (3n × 3k)")
    U = np.zeros(shape, F32)
    if len(cols):
        U[:, (3 * cols[:, None].astype(np.int64) + np.arange(3)).ravel()] = values
    return U
