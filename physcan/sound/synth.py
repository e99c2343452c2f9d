"""Real-time modal synthesis: a bank of complex one-pole resonators (paper §7 "Rendering", [39]).

Each mode n is z_n[k] = p_n z_n[k−1] + a_n x[k], output y[k] = Σ_n Im z_n[k], with
p_n = e^{(−d_n + 2πi f_n)/fs} computed in float64 and the state z in complex64
(FIELD-NOTES: a float32 complex one-pole keeps f to ~1e-8; a float32 biquad does not).
x[k] is the excitation in N·s per sample (an impulse J is one sample of value J), so
an impulse at vertex k gives exactly Eq. 3: y = J Σ a_nk e^{−d_n t} sin(2π f_n t) (plus φ_nk
inside the sine when the model stores phases: the gain injected is then a·e^{iφ}).

The gains a_n weight the *input* (the contact location), so moving a contact changes
only what is injected from then on: no clicks.

Blocks are computed in closed form from a table of powers p^j (j ≤ max_block):
free response Im(p^{j+1}·z), forced response x ⋆ h with h[j] = Im Σ a_n p_n^j (a lower
triangular Toeplitz product), and the state update z ← p^B z + a·Σ_m p^{B−1−m} x[m].
Cost O(B·N + B²) per block and no allocation; block output equals one-shot output to
float32 rounding. The contract of ``physcan.realtime``: ``state = init_synth(model, fs)``,
``synth_block(state, x, out)`` (overwrites ``out``), ``clear_synth(state)``; ``set_gains(state, a)``
changes the contact.

Backends: ``backend="c"`` advances the same state with the compiled per-sample kernel
(``_modal_kernel.c``, loaded by ``kernel.py``; pole stored as q = p − 1 in float32 and
applied with fused multiply-adds, its rounding drift cancelled and silent modes gated every 256 samples counted from
the start, so blocks equal one-shot; no power table);
``"numpy"`` is the closed form above and the reference; ``"auto"`` (default) takes the
kernel when it builds, else numpy with one warning. Both agree to float32 rounding.

Limits: the power table holds (max_block+1)·N complex64 values (8 bytes each). Modes whose
state falls below ``gate_pa`` are set to exactly zero and table entries below 1e-20 are
flushed, so no subnormal float32 ever appears (FIELD-NOTES: denormal CPU spikes).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.lib.stride_tricks import as_strided

from .kernel import kernel_block, kernel_poles, load_kernel
from .model import ModalModel
from .pulse import pulse_samples
from .residual import has_residual, init_residual, residual_block, set_residual

_FLUSH = 1e-20


@dataclass(frozen=True, eq=False)
class SynthArrays:
    """Read-only model arrays. fs Hz; poles (N,) complex128; max_block int; gate_pa Pa;
    backend "numpy" or "c". numpy: powers (max_block + 1, N) complex64, p_n^j (entries below
    1e-20 flushed). c: kernel the loaded ``ModalKernel``, kernel_poles (4, N padded) float32
    q = p − 1 and its drift correction (``kernel.py``)."""

    fs: float
    poles: np.ndarray
    max_block: int
    gate_pa: float
    backend: str = "numpy"
    powers: np.ndarray | None = None
    kernel: object = None
    kernel_poles: np.ndarray | None = None


@dataclass(eq=False)
class SynthLive:
    """The replayable state: z (N,) complex64 resonator states, Pa; gains (N,) complex64,
    Pa/(N·s), of the current contact; gate_clock (1,) int32 samples since the start modulo
    the compiled kernel's gating period (unused by numpy)."""

    z: np.ndarray
    gains: np.ndarray
    gate_clock: np.ndarray


@dataclass(eq=False)
class SynthScratch:
    """Work buffers. numpy: impulse_row (2B − 1,) float32 and toeplitz (B, B) its lower
    triangular Toeplitz view; response (B,) complex64 h[j]; reversed_input (B,) complex64;
    injected (N,) complex64; free (B,) complex64; forced (B,) float32. Both: magnitude (N,)
    float32 and below (N,) bool for the gate. c: input (B,), output (B,) float32 for inputs
    that are not contiguous float32."""

    magnitude: np.ndarray
    below: np.ndarray
    impulse_row: np.ndarray | None = None
    toeplitz: np.ndarray | None = None
    response: np.ndarray | None = None
    reversed_input: np.ndarray | None = None
    injected: np.ndarray | None = None
    free: np.ndarray | None = None
    forced: np.ndarray | None = None
    input: np.ndarray | None = None
    output: np.ndarray | None = None


@dataclass(eq=False)
class SynthState:
    """A resonator bank (``physcan.realtime``): model ``SynthArrays``, live ``SynthLive``,
    scratch ``SynthScratch``; the arrays are owned here and reused every block."""

    model: SynthArrays
    live: SynthLive
    scratch: SynthScratch


def check_modal_model(model: ModalModel, fs: float | None = None) -> None:
    """Validate a model for rendering.

    Raises
    ------
    ValueError
        On non-finite or non-positive frequencies or decay rates, mismatched shapes, or
        (if ``fs`` is given) a mode at or above the Nyquist frequency fs/2.
    """
    f = np.asarray(model.frequencies, dtype=np.float64)
    d = np.asarray(model.decay_rates, dtype=np.float64)
    g = np.asarray(model.gains)
    if f.ndim != 1 or d.shape != f.shape or g.ndim != 2 or g.shape[0] != len(f):
        raise ValueError(f"ModalModel shapes: frequencies {f.shape}, decay_rates {d.shape}, "
                         f"gains {g.shape}; need (N,), (N,), (N, K)")
    if g.shape[1] != len(np.asarray(model.vertex_ids)):
        raise ValueError(f"ModalModel gains have {g.shape[1]} columns but {len(model.vertex_ids)} vertex_ids")
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ValueError(f"frequencies must be finite and > 0 Hz; got min {f.min() if f.size else None}")
    if not np.all(np.isfinite(d)) or np.any(d <= 0):
        raise ValueError(f"decay_rates must be finite and > 0 (1/s); got min {d.min() if d.size else None}"
                         " (hint: decay rates are in 1/s, not dB/s; negative means unstable)")
    if not np.all(np.isfinite(g)):
        raise ValueError("gains must be finite")
    if fs is not None:
        if not fs > 0:
            raise ValueError(f"fs={fs!r} Hz; must be > 0")
        if f.size and not fs > 2.0 * f.max():
            raise ValueError(f"fs={fs} Hz must exceed 2·f_max = {2.0 * f.max():.1f} Hz "
                             "(a mode at or above Nyquist cannot be rendered)")


def init_synth(model: ModalModel, fs: float = 44100.0, *, max_block: int = 512,
               gate_pa: float = 1e-12, backend: str = "auto") -> SynthState:
    """A silent resonator bank for ``model`` at rate ``fs`` (Hz), gains all zero.

    Parameters
    ----------
    max_block : samples per internal block (numpy: the power table's length)
    gate_pa : Pa; modes whose |z| falls below it are set to exactly zero
    backend : "auto" (compiled kernel if it builds, else numpy), "c" or "numpy"

    Raises
    ------
    ValueError
        See ``check_modal_model``; also on max_block < 1, an unknown backend, or
        backend="c" when the kernel cannot be built (the reason was warned).
    """
    check_modal_model(model, fs)
    if int(max_block) < 1:
        raise ValueError(f"max_block={max_block!r}; must be an integer ≥ 1")
    if backend not in ("auto", "c", "numpy"):
        raise ValueError(f"backend={backend!r}; must be 'auto', 'c' or 'numpy'")
    B = int(max_block)
    f = np.asarray(model.frequencies, dtype=np.float64)
    d = np.asarray(model.decay_rates, dtype=np.float64)
    poles = np.exp((-d + 2j * np.pi * f) / fs)
    n = len(f)
    live = SynthLive(z=np.zeros(n, np.complex64), gains=np.zeros(n, np.complex64),
                     gate_clock=np.zeros(1, np.int32))
    gate = dict(magnitude=np.zeros(n, np.float32), below=np.zeros(n, bool))
    if backend != "numpy":
        kern = load_kernel()
        if kern is None and backend == "c":
            raise ValueError("backend='c' but the compiled modal kernel is unavailable "
                             "(see the warning); use backend='numpy' or 'auto'")
        if kern is not None:
            return SynthState(model=SynthArrays(fs=float(fs), poles=poles, max_block=B, gate_pa=float(gate_pa),
                                                backend="c", kernel=kern,
                                                kernel_poles=kernel_poles(kern, d, f, fs)),
                              live=live, scratch=SynthScratch(input=np.zeros(B, np.float32),
                                                              output=np.zeros(B, np.float32), **gate))
    j = np.arange(B + 1, dtype=np.float64)[:, None]
    pw = np.exp(j * ((-d + 2j * np.pi * f) / fs)[None, :])
    pw[np.abs(pw) < _FLUSH] = 0.0
    row = np.zeros(2 * B - 1, dtype=np.float32)
    base = row[B - 1:]
    st = row.strides[0]
    toep = as_strided(base, shape=(B, B), strides=(st, -st), writeable=True)  # toep[k,m]=row[B-1+k-m]
    return SynthState(model=SynthArrays(fs=float(fs), poles=poles, max_block=B, gate_pa=float(gate_pa),
                                        powers=pw.astype(np.complex64)),
                      live=live,
                      scratch=SynthScratch(impulse_row=row, toeplitz=toep, response=np.zeros(B, np.complex64),
                                           reversed_input=np.zeros(B, np.complex64),
                                           injected=np.zeros(n, np.complex64), free=np.zeros(B, np.complex64),
                                           forced=np.zeros(B, np.float32), **gate))


def set_gains(state: SynthState, gains: np.ndarray) -> None:
    """Set the contact's gain vector (N,) in Pa/(N·s); tiny gains are flushed to zero."""
    g, sc = state.live.gains, state.scratch
    np.copyto(g, gains, casting="unsafe")
    np.abs(g, out=sc.magnitude)
    np.less(sc.magnitude, _FLUSH, out=sc.below)
    np.copyto(g, 0, where=sc.below)


def clear_synth(state: SynthState) -> None:
    """Back to the state ``init_synth`` gave: silent (z ← 0), gains zero, gate clock 0."""
    state.live.z[:] = 0
    state.live.gains[:] = 0
    state.live.gate_clock[:] = 0


def _block(state: SynthState, x, out) -> None:
    B = len(out)
    m, lv, sc = state.model, state.live, state.scratch
    pw = m.powers
    free = sc.free[:B]
    np.matmul(pw[1:B + 1], lv.z, out=free)                    # Σ_n p_n^{k+1} z_n
    np.copyto(out, free.imag, casting="unsafe")
    if x is not None:
        hc = sc.response[:B]
        np.matmul(pw[:B], lv.gains, out=hc)                   # h[j] = Σ_n a_n p_n^j
        Bm = m.max_block
        np.copyto(sc.impulse_row[Bm - 1:Bm - 1 + B], hc.imag)
        yc = sc.forced[:B]
        np.matmul(sc.toeplitz[:B, :B], x, out=yc)
        np.add(out, yc, out=out, casting="unsafe")
        xc = sc.reversed_input[:B]
        np.copyto(xc, x[::-1], casting="unsafe")
        np.matmul(xc, pw[:B], out=sc.injected)
        np.multiply(sc.injected, lv.gains, out=sc.injected)
    np.multiply(lv.z, pw[B], out=lv.z)
    if x is not None:
        np.add(lv.z, sc.injected, out=lv.z)
    np.abs(lv.z, out=sc.magnitude)
    np.less(sc.magnitude, m.gate_pa, out=sc.below)
    np.copyto(lv.z, 0, where=sc.below)


def synth_block(state: SynthState, excitation: np.ndarray | None, out: np.ndarray,
                gains: np.ndarray | None = None) -> np.ndarray:
    """Advance the bank by ``len(out)`` samples, writing the pressure into ``out``.

    Parameters
    ----------
    state : SynthState, updated in place
    excitation : (B,) float32 N·s per sample (force × 1/fs), or None for no input. Any
        force signal works: impacts, the contact texture's scraping noise, wave-tables.
    out : (B,) float32, Pa, caller-supplied; overwritten
    gains : optional (N,) new contact gains, applied from this block on (``set_gains``)

    Returns ``out``. Blocks longer than ``max_block`` are processed in chunks; the
    call never allocates new arrays of its own and never raises.
    """
    if gains is not None:
        set_gains(state, gains)
    if state.model.kernel is not None:
        return kernel_block(state, excitation, out)
    B, Bm = len(out), state.model.max_block
    for s in range(0, B, Bm):
        e = min(s + Bm, B)
        _block(state, None if excitation is None else excitation[s:e], out[s:e])
    return out


def gain_columns(model: ModalModel, mesh) -> dict:
    """Map every vertex of ``mesh``'s finest level to the gain column it sounds with: its own
    when it was pinged, else the nearest pinged vertex along mesh edges — the viewer's rule
    (``GainField``), so a tap anywhere sounds the same in Python and in the browser.

    Returns a dict vertex id → column, for ``contact_gains(..., columns=...)``.
    """
    from ..meshops import nearest_source
    v, f = mesh.level(-1)
    near = nearest_source(f, len(v), model.vertex_ids)
    return {i: int(c) for i, c in enumerate(near) if c >= 0}


def contact_gains(model: ModalModel, where, *, columns: dict | None = None) -> np.ndarray:
    """Gains (N,) float64 (complex128 residues a·e^{iφ} when the model has phases) at a vertex id,
    or barycentrically interpolated over a triangle
    (paper §7).

    Parameters
    ----------
    where : int vertex id, or a pair ((3,) vertex ids, (3,) barycentric weights summing to 1)
    columns : dict vertex id → gain column from ``gain_columns(model, mesh)``, so that any
        vertex of the mesh has gains; without it only the pinged ``model.vertex_ids`` do

    Raises
    ------
    ValueError
        On a vertex id the model has no gains for, or bad barycentric weights.
    """
    def column(c):   # one column, not the whole (N, K) table: this runs per contact change
        g = np.asarray(model.gains[:, c], dtype=np.float64)
        return g if model.phases is None else g * np.exp(1j * np.asarray(model.phases[:, c], np.float64))
    return sum(b * column(c) for c, b in contact_columns(model, where, columns=columns))


def contact_columns(model: ModalModel, where, *, columns: dict | None = None) -> list:
    """[(gain column, weight)] of a contact ``where`` (as in ``contact_gains``): one column
    with weight 1 at a vertex, three barycentric ones on a triangle. Raises ValueError as
    ``contact_gains`` does."""
    ids = np.asarray(model.vertex_ids, dtype=np.int64)
    col = columns if columns is not None else {int(v): i for i, v in enumerate(ids)}
    def column(v):
        if int(v) not in col:
            raise ValueError(f"vertex {v!r} has no measured gains; sampled vertices: "
                             f"{ids.min() if ids.size else None}…{ids.max() if ids.size else None} "
                             f"({len(ids)} ids, see model.vertex_ids); pass "
                             "columns=gain_columns(model, mesh) to sound any vertex")
        return col[int(v)]

    if np.ndim(where) == 0:
        return [(column(where), 1.0)]
    verts, bary = where
    verts, bary = np.asarray(verts).reshape(-1), np.asarray(bary, dtype=np.float64).reshape(-1)
    if len(verts) != 3 or len(bary) != 3 or not np.all(np.isfinite(bary)) \
            or np.any(bary < -1e-9) or abs(bary.sum() - 1.0) > 1e-6:
        raise ValueError(f"barycentric contact needs 3 vertex ids and 3 weights ≥ 0 summing to 1; "
                         f"got ids {verts!r}, weights {bary!r}")
    return [(column(v), float(b)) for v, b in zip(verts, bary)]


def render_impact(model: ModalModel, where, *, impulse_n_s: float = 1e-3, duration_s: float = 1.0,
                  fs: float = 44100.0, contact_time_s: float | None = None,
                  block: int = 512, columns: dict | None = None, backend: str = "auto",
                  residual: bool = True) -> np.ndarray:
    """Render a strike at ``where`` (see ``contact_gains``; ``columns`` from ``gain_columns``
    lets it be any mesh vertex or triangle): (T,) float32 sound pressure, Pa. ``backend`` as
    in ``init_synth`` ("numpy" is the reference path the golden files are made with).

    The contact force is an ideal impulse of ``impulse_n_s`` N·s (contact_time_s None), or a
    raised-cosine pulse of that area lasting ``contact_time_s`` s (harder surfaces: shorter;
    its area is integrated exactly per sample).

    ``residual``: when the model carries a residual (noise) model (``residual.py``), it is
    rendered beside the modes (False: the modes alone).

    Raises
    ------
    ValueError
        On a bad model (negative decay, fs ≤ 2 f_max), unknown vertex, or non-positive
        duration / impulse.
    """
    if not duration_s > 0 or not impulse_n_s > 0:
        raise ValueError(f"duration_s={duration_s!r} s and impulse_n_s={impulse_n_s!r} N·s must be > 0")
    if contact_time_s is not None and not contact_time_s >= 0:
        raise ValueError(f"contact_time_s={contact_time_s!r} s; must be ≥ 0 or None")
    state = init_synth(model, fs, max_block=block, backend=backend)
    set_gains(state, contact_gains(model, where, columns=columns))
    T = int(round(duration_s * fs))
    x = np.zeros(T, np.float32)
    p = pulse_samples(contact_time_s, impulse_n_s, fs)[:T]
    x[:len(p)] = p
    out = np.zeros(T, np.float32)
    synth_block(state, x, out)
    if residual and has_residual(model):
        rs = init_residual(model, fs, max_block=block)
        set_residual(rs, contact_residual(model, where, columns=columns))
        out += residual_block(rs, x, np.zeros(T, np.float32))
    return out


def contact_residual(model: ModalModel, where, *, columns: dict | None = None) -> np.ndarray:
    """Residual coefficients (B, J) float64 Pa/(N·s) of a contact ``where`` (as in
    ``contact_gains``; barycentric weights mix the vertices' envelopes)."""
    env = np.asarray(model.residual_envelopes, dtype=np.float64)
    return sum(b * env[:, :, c] for c, b in contact_columns(model, where, columns=columns))
