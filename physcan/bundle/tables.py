"""CSV tables and NPY arrays of a bundle.

CSV: UTF-8, comma-separated, one header line, ``\\n`` line ends; floats are written with
``repr`` (shortest string that parses back to the same float64). NPY: float64
little-endian 2-D arrays (``numpy.save``, no pickles). Errors name the file, the line
(CSV, 1-based, the header is line 1) or row and column (NPY, 0-based), and the value.
"""
from __future__ import annotations

import csv
import io

import numpy as np

from physcan.errors import BundleError
from physcan.limits import first_implausible, magnitude_range


def encode_csv(columns: tuple, rows: list) -> bytes:
    """Header ``columns`` and ``rows`` (lists of int/float/str) → CSV bytes."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for row in rows:
        w.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else str(x) for x in row])
    return buf.getvalue().encode("utf-8")


def decode_csv(data: bytes, name: str, columns: tuple) -> list[tuple[int, dict]]:
    """CSV bytes → [(line number, {column: str})]; every column of ``columns`` must be in
    the header (extra columns are ignored)."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise BundleError(name, "(encoding)", str(exc), "UTF-8 text") from None
    reader = csv.DictReader(io.StringIO(text))
    header = reader.fieldnames or []
    missing = [c for c in columns if c not in header]
    if missing:
        raise BundleError(name, "header (line 1)", ",".join(header), ",".join(columns),
                          f"missing column(s) {', '.join(missing)}")
    rows = []
    for row in reader:
        if any(row.get(c) is None for c in columns):
            raise BundleError(name, f"line {reader.line_num}", list(row.values()),
                              f"{len(columns)} values per line")
        rows.append((reader.line_num, {c: row[c].strip() for c in columns}))
    return rows


def parse_int(text: str, name: str, line: int, column: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise BundleError(name, f"line {line}, column {column}", text, "an integer") from None


def parse_float(text: str, name: str, line: int, column: str) -> float:
    """A finite float, within ``physcan.limits.MAGNITUDES`` if ``column`` is declared there."""
    try:
        x = float(text)
    except ValueError:
        raise BundleError(name, f"line {line}, column {column}", text, "a number") from None
    if not np.isfinite(x):
        raise BundleError(name, f"line {line}, column {column}", text, "a finite number")
    if first_implausible([[x]], (column,)) is not None:
        raise BundleError(name, f"line {line}, column {column}", x, magnitude_range(column),
                          "check the unit (SI) and the file")
    return x


def encode_npy(array: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(array, dtype="<f8"), allow_pickle=False)
    return buf.getvalue()


def decode_array(data: bytes, name: str, columns: tuple, time_column: bool = True,
                 compact: bool = False, read=None, cache=None) -> np.ndarray:
    """An array file's bytes → float64 (N, len(columns)), checked as ``decode_npy``: a
    ``.npy`` file, or with ``compact`` (bundle format 1.1) a compact ``.pcz``
    (``physcan.bundle.compact``; ``read(path) -> bytes`` opens the base file it names)."""
    if not name.endswith(".pcz"):
        return decode_npy(data, name, columns, time_column)
    if not compact:
        raise BundleError(name, "(file type)", ".pcz", "a .npy file",
                          "compact .pcz arrays need schema_version \"1.1\"")
    from physcan.bundle.compact import decode_compact
    return check_array(decode_compact(data, name, len(columns), read, cache), name, columns, time_column)


def decode_npy(data: bytes, name: str, columns: tuple, time_column: bool = True) -> np.ndarray:
    """NPY bytes → float64 (N, len(columns)); every value finite; if ``time_column``,
    column 0 (t, s) strictly increasing."""
    try:
        a = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # numpy raises ValueError/OSError/EOFError on broken files
        raise BundleError(name, "(format)", f"{type(exc).__name__}: {exc}",
                          "a .npy array (numpy format, no pickles)") from None
    return check_array(a, name, columns, time_column)


def check_array(a: np.ndarray, name: str, columns: tuple, time_column: bool = True) -> np.ndarray:
    """A decoded array → float64 (N, len(columns)), every value finite, column 0 (t)
    strictly increasing if ``time_column``; BundleError naming row and column otherwise."""
    if a.ndim != 2 or a.shape[1] != len(columns) or a.dtype.kind not in "fiu":
        raise BundleError(name, "(shape)", f"{a.dtype}{a.shape}",
                          f"a numeric (N, {len(columns)}) array with columns {', '.join(columns)}")
    a = a.astype(np.float64)
    bad = np.argwhere(~np.isfinite(a))
    if len(bad):
        r, c = (int(i) for i in bad[0])
        raise BundleError(name, f"row {r}, column {c} ({columns[c]})", float(a[r, c]),
                          "a finite number", "NaN/inf means a dropped or saturated sample: "
                          "remove the row or re-record")
    if (where := first_implausible(a, columns)) is not None:
        r, c = where
        raise BundleError(name, f"row {r}, column {c} ({columns[c]})", float(a[r, c]),
                          magnitude_range(columns[c]), "check the unit (SI) and the file")
    if time_column and len(a) > 1:
        back = np.flatnonzero(np.diff(a[:, 0]) <= 0)
        if len(back):
            r = int(back[0]) + 1
            raise BundleError(name, f"row {r}, column 0 (t)", float(a[r, 0]),
                              f"a time greater than the previous row's {float(a[r - 1, 0])!r} s",
                              "sample times must strictly increase")
    return a
