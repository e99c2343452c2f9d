"""Loader for the compiled modal-synthesis kernel (``_modal_kernel.c``), no build dependencies.

On first use the C file is compiled with the system C compiler (``$CC``, else ``cc``) into a
shared library cached under ``$PHYSCAN_CACHE`` (default ``$XDG_CACHE_HOME/physcan`` or
``~/.cache/physcan``), named by a hash of the source, compiler, flags and CPU (``-march=native``
code must not be reused on another CPU). The library is written to a temporary file and
renamed into place, so concurrent first uses never load a half-written file. It is loaded with
ctypes (the generic build/load code is ``physcan.ckernel``). Without a working compiler ``load_kernel()`` returns None and warns once; the numpy
path in ``synth.py`` is then used (it is also the reference the kernel is tested against).

Set ``PHYSCAN_NO_KERNEL=1`` to disable the kernel. ``kernel_poles`` and ``kernel_block`` are
the compiled path of ``synth.init_synth`` / ``synth.synth_block``.
"""
from __future__ import annotations

import ctypes
import shutil  # noqa: F401  (kept: callers patch kernel.shutil.which)
from pathlib import Path

import numpy as np

from ..ckernel import cache_dir, load_compiled  # noqa: F401  (cache_dir: public here too)

_SRC = Path(__file__).with_name("_modal_kernel.c")
_cache: dict = {}


class ModalKernel:
    """The loaded kernel: ``tile`` (modes per tile; pole arrays are padded to a multiple of
    it) and ``block(n_modes, n_samples, q_re, q_im, e_re, e_im, a, z, x, out, phase, gate)`` taking raw
    addresses (ints; x may be 0 for no input). See ``_modal_kernel.c`` for the contract."""

    def __init__(self, lib: ctypes.CDLL, path: Path):
        self.path = path
        lib.modal_tile.restype = ctypes.c_int
        lib.modal_tile.argtypes = []
        f = lib.modal_block
        f.restype = None
        vp = ctypes.c_void_p
        f.argtypes = [ctypes.c_int, ctypes.c_int, vp, vp, vp, vp, vp, vp, vp, vp, vp, ctypes.c_float]
        self.tile = int(lib.modal_tile())
        self.block = f
        self._lib = lib


def load_kernel() -> ModalKernel | None:
    """The compiled kernel, building it on first use; None (with one warning per process)
    if it is disabled or cannot be built or loaded (``physcan.ckernel.load_compiled``)."""
    return load_compiled(_SRC, "modal_kernel", _cache, ModalKernel,
                         lambda why: f"physcan.sound: compiled modal kernel unavailable ({why}); "
                                     "using the numpy synthesizer")


def _pole_minus_one(d: np.ndarray, f: np.ndarray, fs: float) -> np.ndarray:
    """q = p − 1 = e^{(−d + 2πif)/fs} − 1 in float64 without cancellation, (2, N) float64."""
    sig, th = -d / fs, 2.0 * np.pi * f / fs
    re = np.expm1(sig) * np.cos(th) - 2.0 * np.sin(0.5 * th) ** 2
    return np.stack([re, np.exp(sig) * np.sin(th)])


def _split(c: np.ndarray) -> np.ndarray:
    return np.stack([c.real, c.imag])


def kernel_poles(kern: ModalKernel, d: np.ndarray, f: np.ndarray, fs: float) -> np.ndarray:
    """The compiled path's poles: q = p − 1 and the drift correction
    e = log(p / (1 + fl32(q))), (4, N padded to the tile) float32 rows q_re, q_im, e_re, e_im."""
    n = len(f)
    npad = -(-max(n, 1) // kern.tile) * kern.tile
    q = np.zeros((4, npad), np.float32)
    q64 = _pole_minus_one(d, f, fs)
    q[:2, :n] = q64
    q32 = q[0, :n].astype(np.float64) + 1j * q[1, :n]
    q[2:, :n] = _split(np.log1p((q64[0] + 1j * q64[1] - q32) / (1.0 + q32)))
    return q


def kernel_block(state, x, out) -> np.ndarray:
    """``synth_block`` on the compiled path (``state.model.backend == "c"``): direct pointers
    when x and out are contiguous float32 (x at least as long as out: the kernel reads
    len(out) samples), else the state's scratch buffers in chunks of max_block, so nothing is
    allocated."""
    m, lv, sc = state.model, state.live, state.scratch
    k, q, Bm, n = m.kernel, m.kernel_poles, m.max_block, len(lv.z)
    qr, qi, er, ei = (q[i].ctypes.data for i in range(4))
    a, z, gate = lv.gains.ctypes.data, lv.z.ctypes.data, m.gate_pa
    ph = lv.gate_clock.ctypes.data
    x_ok = x is None or (x.dtype == np.float32 and x.flags.c_contiguous and len(x) >= len(out))
    o_ok = out.dtype == np.float32 and out.flags.c_contiguous
    if x_ok and o_ok:
        xp = 0 if x is None else x.ctypes.data
        k.block(n, len(out), qr, qi, er, ei, a, z, xp, out.ctypes.data, ph, gate)
        return out
    for s in range(0, len(out), Bm):
        e = min(s + Bm, len(out))
        xs, os_ = sc.input[:e - s], sc.output[:e - s]
        if x is not None:
            np.copyto(xs, x[s:e], casting="unsafe")
        xp = 0 if x is None else xs.ctypes.data
        k.block(n, e - s, qr, qi, er, ei, a, z, xp, os_.ctypes.data, ph, gate)
        np.copyto(out[s:e], os_, casting="unsafe")
    return out
