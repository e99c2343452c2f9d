"""Loader for the compiled contact force step (``_contact_kernel.c``), no build dependencies.

Built and cached by ``physcan.ckernel`` (system C compiler, ``~/.cache/physcan``, keyed by a
hash of source, compiler, flags and CPU; ``PHYSCAN_NO_KERNEL=1`` disables it). Without a
compiler ``load_kernel()`` returns None and warns once, and ``init_contact(backend="auto")``
uses the numpy step of ``contact.py``, which is also the reference the kernel is tested
against. The kernel works on the state's own arrays through their addresses, taken once in
``kernel_context``: a ContactState's arrays must not be replaced (they are only mutated).
"""
from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

from ..ckernel import load_compiled

_SRC = Path(__file__).with_name("_contact_kernel.c")
_cache: dict = {}
#: The C struct's pointers (``ctx_t`` of ``_contact_kernel.c``, in its order) and where each
#: lives in a ContactState: part and field.
_PTRS = (("X0", "model", "centroid"), ("P5", "model", "probe_test"), ("A", "model", "areas"),
         ("N", "model", "normals"), ("Cn", "model", "compliance"), ("CnR", "model", "compliance_rows"),
         ("W", "model", "response"), ("S", "live", "active"), ("in_S", "live", "in_active"),
         ("Cinv", "live", "inverse"), ("lam", "live", "traction"), ("target", "scratch", "target"),
         ("force", "live", "force"), ("u", "live", "displacement"), ("Gn", "live", "active_compliance"),
         ("GnR", "live", "active_compliance_rows"), ("Gu", "live", "active_response"),
         ("NAS", "live", "active_force"), ("disc", "scratch", "disc"), ("tlo", "scratch", "line_near"),
         ("thi", "scratch", "line_far"), ("z", "scratch", "normal_move"), ("pen", "scratch", "penetration"),
         ("w", "scratch", "w"), ("y", "scratch", "y"), ("row", "scratch", "gathered"),
         ("cand", "scratch", "candidates"))
_FORTRAN = ("Cn", "CnR", "W", "Gn", "GnR", "Gu")
_DTYPE = {"S": np.int64, "in_S": np.bool_, "cand": np.int64}


class _Ctx(ctypes.Structure):
    _fields_ = [("n", ctypes.c_int64), ("smax", ctypes.c_int64)] + [(c, ctypes.c_void_p) for c, _, _ in _PTRS]


class ContactKernel:
    """The loaded kernel: ``step(ctx, probe, radius, s, saturated, displacement, max_changes)
    → 2 s' + saturated'`` with ctx and probe raw addresses. See ``_contact_kernel.c``."""

    def __init__(self, lib: ctypes.CDLL, path: Path):
        self.path = path
        f = lib.contact_step
        f.restype = ctypes.c_int64
        f.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_double, ctypes.c_int64,
                      ctypes.c_int, ctypes.c_int, ctypes.c_int]
        self.step = f
        self._lib = lib


def load_kernel() -> ContactKernel | None:
    """The compiled contact kernel, built on first use; None (one warning per process) if it
    is disabled or cannot be built or loaded."""
    return load_compiled(_SRC, "contact_kernel", _cache, ContactKernel,
                         lambda why: f"physcan.deformation: compiled contact kernel unavailable "
                                     f"({why}); using the numpy contact step")


def kernel_context(st) -> tuple[_Ctx, np.ndarray]:
    """The C view of ContactState ``st`` (its array addresses) and a (3,) probe buffer.

    Raises
    ------
    ValueError
        If an array of ``st`` is not float64 (active: int64, in_active: bool) in the layout
        the kernel reads (see ``_contact_kernel.c``).
    """
    arrays = []
    for c_name, part, name in _PTRS:
        a = getattr(getattr(st, part), name)
        ok = a.flags.f_contiguous if c_name in _FORTRAN else a.flags.c_contiguous
        if a.dtype != _DTYPE.get(c_name, np.float64) or not ok:
            raise ValueError(f"ContactState.{part}.{name}: dtype {a.dtype}, "
                             f"{'F' if c_name in _FORTRAN else 'C'}-contiguous={ok}; the kernel needs "
                             f"{np.dtype(_DTYPE.get(c_name, np.float64))} in that layout")
        arrays.append(a.ctypes.data)
    ctx = _Ctx(len(st.model.positions), st.model.max_contacts, *arrays)
    return ctx, np.zeros(3)


def kernel_step(st, probe_position, displacement: bool, max_changes: int) -> np.ndarray:
    """``step_contact`` on the compiled path (``st.model.backend == "c"``)."""
    lv, sc = st.live, st.scratch
    np.copyto(sc.probe_xyz, probe_position, casting="unsafe")
    r = st.model.kernel.step(sc.kernel_view_addr, sc.probe_xyz_addr, st.model.radius, lv.n_active,
                             lv.saturated, displacement, max_changes)
    lv.n_active = r >> 1
    lv.saturated = bool(r & 1)
    return lv.force
