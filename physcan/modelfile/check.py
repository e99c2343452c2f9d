"""Consistency checks of a BehaviorModel, shared by ``write_model`` and ``read_model``.

The writer refuses to write what the reader would refuse to read: every check here
raises :class:`~physcan.errors.ModelFileError` naming the file, the field (dotted, e.g.
``sound.decay_rates``), the bad value and what is allowed. Nothing is cast: a float64
array is an error, not a silent conversion.
"""
from __future__ import annotations

import numpy as np

from ..errors import ModelFileError
from .fields import ARRAY_FIELDS, COMPONENT_TYPE, MESH_SOURCES, OPTIONAL_ARRAYS, PNG_SIGNATURE, U32

_HINT_CAST = "cast explicitly, e.g. .astype(np.{})"


def check_array(file: str, field: str, a, dtype: np.dtype, ndim: int) -> np.ndarray:
    """Check that ``a`` is an ndarray of exactly ``dtype`` and ``ndim`` dimensions."""
    if not isinstance(a, np.ndarray):
        raise ModelFileError(file, field, type(a).__name__, f"a numpy array of dtype {dtype}")
    if a.dtype != dtype:
        allowed = f"{dtype} ({_HINT_CAST.format(dtype)}"
        if a.dtype not in COMPONENT_TYPE:
            allowed += "; glTF accessors hold only float32/uint32/uint16/uint8/int16/int8"
        raise ModelFileError(file, field, f"dtype {a.dtype}", allowed + ")")
    if a.ndim != ndim:
        raise ModelFileError(file, field, f"shape {a.shape}", f"{ndim} dimension(s)")
    return a


def _shape(file, field, a, shape, what):
    if a.shape != tuple(shape):
        raise ModelFileError(file, field, f"shape {a.shape}", f"shape {tuple(shape)} ({what})")


def _finite(file, field, a):
    bad = ~np.isfinite(a)
    if bad.any():
        i = np.unravel_index(int(np.argmax(bad)), a.shape)
        raise ModelFileError(file, field, f"{str(a[i])} at index {tuple(int(k) for k in i)}", "finite numbers")


def _range(file, field, a, lo=None, hi=None, lo_open=False, hi_open=False, hint=""):
    """Check lo (<|≤) a (<|≤) hi element-wise, naming the first offender."""
    _finite(file, field, a)
    bad = np.zeros(a.shape, bool)
    if lo is not None:
        bad |= (a <= lo) if lo_open else (a < lo)
    if hi is not None:
        bad |= (a >= hi) if hi_open else (a > hi)
    if bad.any():
        i = np.unravel_index(int(np.argmax(bad)), a.shape)
        lo_s = "" if lo is None else f"{lo} {'<' if lo_open else '≤'} "
        hi_s = "" if hi is None else f" {'<' if hi_open else '≤'} {hi}"
        allowed = f"{lo_s}value{hi_s}" + (f" ({hint})" if hint else "")
        raise ModelFileError(file, field, f"{str(a[i])} at index {tuple(int(k) for k in i)}", allowed)


def _ids(file, field, ids, count, what):
    if len(ids) and int(ids.max()) >= count:
        k = int(np.argmax(ids >= count))
        raise ModelFileError(file, field, f"vertex id {int(ids[k])} at index {k}",
                             f"ids < {count} (the vertex count of {what})")


def _scalar(file, field, x, kind, lo_open=0.0):
    ok = isinstance(x, (int, np.integer)) if kind is int else isinstance(x, (int, float, np.floating, np.integer))
    if not ok or isinstance(x, bool):
        raise ModelFileError(file, field, x, f"a {kind.__name__}")
    if kind is float and not (np.isfinite(x) and x > lo_open):
        raise ModelFileError(file, field, x, f"a finite number > {lo_open}")


def check_mesh(file: str, mesh) -> None:
    """Check the MultiresMesh: dtypes, shapes, id ranges, nesting, texture."""
    v = check_array(file, "mesh.vertices", mesh.vertices, np.dtype(np.float32), 2)
    if v.shape[1] != 3 or len(v) < 3:
        raise ModelFileError(file, "mesh.vertices", f"shape {v.shape}", "(V, 3) with V ≥ 3")
    _finite(file, "mesh.vertices", v)
    if not isinstance(mesh.level_faces, tuple) or not mesh.level_faces:
        raise ModelFileError(file, "mesh.level_faces", type(mesh.level_faces).__name__,
                             "a non-empty tuple of (F_l, 3) uint32 arrays")
    prev = 0
    for l, f in enumerate(mesh.level_faces):
        name = f"mesh.level_faces[{l}]"
        check_array(file, name, f, U32, 2)
        if f.shape[1] != 3 or len(f) == 0:
            raise ModelFileError(file, name, f"shape {f.shape}", "(F, 3) with F ≥ 1")
        _ids(file, name, f.ravel(), len(v), "mesh.vertices")
        n = mesh.level_vertex_counts[l]
        if n < prev:
            raise ModelFileError(file, name, f"{n} vertices after {prev} at level {l - 1}",
                                 "non-decreasing vertex counts (level-l vertices are the first of level l+1)")
        prev = n
    if mesh.source not in MESH_SOURCES:
        raise ModelFileError(file, "mesh.source", mesh.source, " | ".join(MESH_SOURCES))
    if mesh.vertex_colors is not None:
        c = check_array(file, "mesh.vertex_colors", mesh.vertex_colors, np.dtype(np.float32), 2)
        _shape(file, "mesh.vertex_colors", c, (len(v), 3), "one linear RGB per vertex")
        _range(file, "mesh.vertex_colors", c, 0.0, 1.0)
    if mesh.uv is not None:
        uv = check_array(file, "mesh.uv", mesh.uv, np.dtype(np.float32), 2)
        _shape(file, "mesh.uv", uv, (len(v), 2), "one (u, v) per vertex")
        _finite(file, "mesh.uv", uv)
    if getattr(mesh, "corner_uv", None) is not None:
        cuv = check_array(file, "mesh.corner_uv", mesh.corner_uv, np.dtype(np.float32), 3)
        _shape(file, "mesh.corner_uv", cuv, (len(mesh.level_faces[-1]), 3, 2),
               "one (u, v) per corner of the finest level's triangles")
        _finite(file, "mesh.corner_uv", cuv)
    if mesh.texture_png is not None:
        t = mesh.texture_png
        if not isinstance(t, bytes) or not t.startswith(PNG_SIGNATURE):
            shown = t[:8] if isinstance(t, (bytes, bytearray)) else type(t).__name__
            raise ModelFileError(file, "mesh.texture_png", shown, "bytes of a PNG image (signature \\x89PNG)")


def check_deformation(file: str, g, mesh) -> None:
    """Check a GreensFunction against the mesh (paper §5)."""
    _arrays(file, "deformation", g)
    _scalar(file, "deformation.level", g.level, int)
    if not 0 <= g.level < mesh.levels:
        raise ModelFileError(file, "deformation.level", g.level, f"0 … {mesh.levels - 1} (the mesh levels)")
    count = mesh.level_vertex_counts[g.level]
    n = len(g.free_ids)
    _ids(file, "deformation.free_ids", g.free_ids, count, f"level {g.level}")
    _ids(file, "deformation.fixed_ids", g.fixed_ids, count, f"level {g.level}")
    both = np.intersect1d(g.free_ids, g.fixed_ids)
    if len(both):
        raise ModelFileError(file, "deformation.fixed_ids", f"vertex {int(both[0])} also in free_ids",
                             "disjoint free and fixed vertex sets")
    if len(np.unique(g.free_ids)) != n:
        raise ModelFileError(file, "deformation.free_ids", "repeated vertex ids", "distinct ids")
    _shape(file, "deformation.vertex_areas", g.vertex_areas, (n,), "one area per free vertex")
    _range(file, "deformation.vertex_areas", g.vertex_areas, 0.0, lo_open=True, hint="m²")
    _shape(file, "deformation.U", g.U, (3 * n, 3 * n), "3n × 3n for n free vertices")
    _finite(file, "deformation.U", g.U)
    _shape(file, "deformation.measured", g.measured, (n,), "one flag per free vertex")
    _range(file, "deformation.measured", g.measured, 0, 2, hint="2 measured, 1 inferred, 0 no response")


def check_contact_texture(file: str, c, mesh) -> None:
    """Check a ContactTexture: stable AR models, friction ≥ 0 (paper §6)."""
    _arrays(file, "contact_texture", c)
    k = len(c.vertex_ids)
    _ids(file, "contact_texture.vertex_ids", c.vertex_ids, len(mesh.vertices), "mesh.vertices")
    for name in ("mu", "order", "sigma", "measured"):
        _shape(file, f"contact_texture.{name}", getattr(c, name), (k,), "one per vertex_ids entry")
    if c.reflection.shape[0] != k:
        raise ModelFileError(file, "contact_texture.reflection", f"shape {c.reflection.shape}", f"({k}, P)")
    p = c.reflection.shape[1]
    _range(file, "contact_texture.mu", c.mu, 0.0, hint="Coulomb coefficient")
    _range(file, "contact_texture.reflection", c.reflection, -1.0, 1.0, True, True,
           hint="reflection coefficients must stay in (−1, 1) for a stable filter")
    _range(file, "contact_texture.order", c.order, 0, p, hint="the AR order is at most P, the reflection columns")
    padded = np.arange(p)[None, :] >= c.order[:, None]
    if (c.reflection[padded] != 0).any():
        i = np.argwhere(padded & (c.reflection != 0))[0]
        raise ModelFileError(file, "contact_texture.reflection",
                             f"{str(c.reflection[tuple(i)])} at index {tuple(int(x) for x in i)}",
                             "0 past each vertex's AR order (zero padding)")
    _range(file, "contact_texture.sigma", c.sigma, 0.0)
    _range(file, "contact_texture.measured", c.measured, 0, 1, hint="1 rubbed, 0 interpolated")
    _scalar(file, "contact_texture.step", c.step, float)


def check_sound(file: str, s, mesh) -> None:
    """Check a ModalModel (paper §7): positive frequencies and decay rates, gains N × K."""
    _arrays(file, "sound", s)
    n, k = len(s.frequencies), len(s.vertex_ids)
    _range(file, "sound.frequencies", s.frequencies, 0.0, lo_open=True, hint="Hz")
    _shape(file, "sound.decay_rates", s.decay_rates, (n,), "one per mode")
    _range(file, "sound.decay_rates", s.decay_rates, 0.0, lo_open=True,
           hint="positive, in 1/s, not dB/s")
    _shape(file, "sound.gains", s.gains, (n, k), "N modes × K sampled vertices")
    _finite(file, "sound.gains", s.gains)
    if s.phases is not None:
        _shape(file, "sound.phases", s.phases, (n, k), "one phase per gain (N × K)")
        _range(file, "sound.phases", s.phases, -np.pi, np.pi, hint="rad, the phase of each mode's complex residue")
    _ids(file, "sound.vertex_ids", s.vertex_ids, len(mesh.vertices), "mesh.vertices")
    _scalar(file, "sound.sample_rate", s.sample_rate, float)
    res = [getattr(s, a, None) for a in ("residual_edges_hz", "residual_rates", "residual_envelopes")]
    if any(r is not None for r in res):
        if any(r is None for r in res):
            raise ModelFileError(file, "sound.residual_*", "partly given",
                                 "all of residual_edges_hz, residual_rates, residual_envelopes or none")
        edges, rates, env = res
        if len(edges) < 2 or not np.all(np.diff(edges.astype(np.float64)) > 0):
            raise ModelFileError(file, "sound.residual_edges_hz", f"shape {edges.shape}", "≥ 2 increasing band edges, Hz")
        _range(file, "sound.residual_rates", rates, 0.0, lo_open=True, hint="envelope decay rates, 1/s")
        _shape(file, "sound.residual_envelopes", env, (len(edges) - 1, len(rates), k), "bands × rates × K vertices")
        _range(file, "sound.residual_envelopes", env, 0.0, hint="band RMS coefficients, Pa/(N·s)")


def _arrays(file, behavior, obj):
    for name, dtype, ndim in ARRAY_FIELDS[behavior]:
        if getattr(obj, name) is None and name in OPTIONAL_ARRAYS.get(behavior, ()):
            continue
        check_array(file, f"{behavior}.{name}", getattr(obj, name), dtype, ndim)


def check_model(file: str, model) -> None:
    """Check every part of a BehaviorModel; raise ModelFileError on the first problem."""
    if not isinstance(model.name, str) or not model.name:
        raise ModelFileError(file, "name", model.name, "a non-empty string")
    if not isinstance(model.provenance, dict):
        raise ModelFileError(file, "provenance", type(model.provenance).__name__, "a dict")
    check_mesh(file, model.mesh)
    for behavior, fn in (("deformation", check_deformation), ("contact_texture", check_contact_texture),
                         ("sound", check_sound)):
        part = getattr(model, behavior)
        if part is not None:
            fn(file, part, model.mesh)
    if getattr(model, "display", None) is not None:
        from .display import check_display
        check_display(file, model.display, model.mesh)
