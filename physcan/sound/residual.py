"""A residual (noise) model beside the modes: what a compact modal model leaves out of a strike.

A model of ≤ 100 modes leaves out the strike's broadband transient, the weak partials and
the sound between the partials (issue 12: on real recordings the first ~0.15 s and the bins
between partials carry most of the log-spectral distance). As in deterministic + stochastic
synthesis (Serra & Smith 1990, "Spectral modeling synthesis", Computer Music J. 14(4); for
struck objects the "residual" of modal synthesis, Cook 2002, "Real Sound Synthesis for
Interactive Applications", ch. 14), that remainder is rendered as band noise with a decaying
envelope beside the resonator bank.

Model. At sampled vertex k, for an impulse of J N·s at t = 0, the residual pressure is
    r_k(t) = J Σ_b E_bk(t) n_b(t),  E_bk(t) = Σ_j c_bjk e^{−λ_j t}  (Pa/(N·s), the band's RMS),
with bands b = [e_b, e_{b+1}) Hz (``residual_bands``: ⅓ octave from 50 Hz, each at least
``MIN_BINS`` analysis bins wide, the first from 0 Hz, the last to fs/2), fixed amplitude decay
rates λ_j = ``RATES`` (1/s: a 1 ms attack burst … a 0.25 s ring) and c ≥ 0. n_b is unit-variance
noise confined to band b: one periodic random-phase spectrum (``TABLE_LENGTH`` samples, seed
``TABLE_SEED``, ``physcan.portable_rng`` so the viewer can draw the same) cut into the bands,
so the bands partition the spectrum exactly. For any excitation x (N·s per sample) the
envelope is E_bk = Σ_j c_bjk (x ⋆ e^{−λ_j t}): linear in x, so two strikes add.

Fit (``fit_residual``), per vertex and band, a pure function of its inputs: the residual of the
recording after the modal model, STFT (Hann ≈ 23 ms, hop ¼); the band's noise level in a frame
is the median of its bins' power in that frame and its two neighbours / ln 2 (the mean of noise-like bins, and not moved by the
partials' own misfit, which the modes already carry); the noise floor — the background's
level, or the recording's own 10th percentile over frames when that is 6 dB lower (a
background recorded at another time can be louder than the tap's floor) — is subtracted, and the
amplitude envelope is fitted on the fixed rates, c ≥ 0, by least squares on the log of
(level + floor): a relative error, so the tail counts as the loud onset does. A band whose
envelope never rises 6 dB above its noise floor is dropped (nothing was measured there). Last, a band
is dropped where adding its noise does not lower the recording's own log-spectral error
(``keep_bands_that_help``: a band of weak, stable partials is better left to the modes).
These choices (median of three frames, the log fit, the octave rates, the band test) were
made on the six tuning recordings of benchmarks/sound_real; its held-out recordings grade them.

Rendering (``init_residual`` / ``residual_block`` / ``clear_residual``, the contract of
``physcan.realtime``): the filters x ⋆ e^{−λ_j t} in closed form per block (s_k = r^{k+1} s +
r^k Σ_{m≤k} r^{−m} x_m, r = e^{−λ/fs}, chunks short enough that r^{−m} stays far from overflow),
then E = S C and out = Σ_b E_b n_b; no allocation, block output equals one-shot output.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares, nnls
from scipy.signal import stft
from scipy.signal.windows import hann

#: Envelope amplitude decay rates λ_j, 1/s (fixed, shared by every band and vertex); an octave
#: apart, any single decay in 5–800 1/s is matched within 1.7 dB over 40 dB (3.3× apart: 4.2 dB)
RATES = (4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0, 1024.0)
#: Bands: ⅓ octave from BAND_LOW_HZ up to BAND_HIGH_HZ (capped at 0.45 fs), each ≥ MIN_BINS bins
BAND_LOW_HZ, BAND_HIGH_HZ, BANDS_PER_OCTAVE, MIN_BINS = 50.0, 16000.0, 3, 4
#: Analysis window ≈ this long (s), rounded to a power of two samples; hop a quarter of it
WINDOW_S = 0.023
#: Noise table: period (samples) and seed of its random phases
TABLE_LENGTH, TABLE_SEED = 1 << 16, 12
#: Fraction of frames below which a band's level is taken for the recording's own floor
FLOOR_QUANTILE = 0.1
#: ... used instead of the background's level where it is below this fraction of it (6 dB: a
#: background recorded elsewhere); else the background's (the quantile of noisy levels is low)
OWN_FLOOR_BELOW = 0.25
#: A band's envelope must rise this many times above its floor's RMS somewhere (6 dB; a level
#: estimate over noise alone fluctuates by ±2 dB) or the band is dropped
FLOOR_MARGIN = 2.0
#: Largest λ·(chunk length)/fs in the closed-form block (r^{−m} ≤ e^{CHUNK_EXPONENT})
CHUNK_EXPONENT = 200.0
_FLUSH = 1e-30


def _window(fs: float) -> int:
    return int(2 ** round(np.log2(WINDOW_S * fs)))


def residual_bands(fs: float) -> np.ndarray:
    """Band edges (B+1,) float64 Hz for recordings at ``fs`` Hz (module docstring)."""
    step = MIN_BINS * fs / _window(fs)
    e = [0.0, BAND_LOW_HZ]
    while e[-1] < min(BAND_HIGH_HZ, 0.45 * fs):
        e.append(max(e[-1] * 2 ** (1 / BANDS_PER_OCTAVE), e[-1] + step))
    e[-1] = fs / 2
    return np.array(e)


def _envelope_basis(times: np.ndarray, fs: float, n: int, rates) -> np.ndarray:
    """(frames, J): the RMS of e^{−λ t} (0 before t = 0) seen through the Hann window of n
    samples centred at each frame time (s)."""
    w2 = hann(n, sym=False) ** 2
    tau = times[:, None] + (np.arange(n) - n // 2)[None, :] / fs
    G = np.empty((len(times), len(rates)))
    for j, lam in enumerate(rates):
        e2 = np.where(tau >= 0, np.exp(-2 * lam * np.maximum(tau, 0)), 0.0)
        G[:, j] = np.sqrt(e2 @ w2 / w2.sum())
    return G


def fit_residual_envelope(residual: np.ndarray, background, fs: float, edges: np.ndarray,
                          rates=RATES) -> np.ndarray:
    """Envelope coefficients (B, J) float64 ≥ 0 (Pa per unit of ``residual``'s scale) of one
    residual (T,) (recording − modal rendering, t = 0 at the first sample); ``background``
    (T_b,) in the same units or None; ``edges`` (B+1,) Hz from ``residual_bands``."""
    n = _window(fs)
    w = hann(n, sym=False)
    to_var = 2.0 / (np.sum(w ** 2) / np.sum(w) ** 2 * n)         # bin power → variance per bin
    f = np.fft.rfftfreq(n, 1 / fs)
    members = [(f >= lo) & (f < hi) & (f > 0) for lo, hi in zip(edges[:-1], edges[1:])]
    nbins = np.array([m.sum() for m in members])
    C = np.zeros((len(members), len(rates)))
    if len(residual) < n:
        return C
    times, P = _band_power(residual, fs, n, members, robust=True)
    floor = np.full(len(members), np.inf)
    if background is not None and len(background) >= n:
        floor = np.mean(_band_power(np.asarray(background, np.float64), fs, n, members, robust=False)[1], axis=1)
    own = np.quantile(P, FLOOR_QUANTILE, axis=1)
    floor = np.where(own < OWN_FLOOR_BELOW * floor, own, floor)   # the background is not this recording's
    level = np.sqrt(np.maximum(P - floor[:, None], 0.0) * (to_var * nbins)[:, None])   # band RMS per frame
    floor_rms = np.sqrt(floor * to_var * nbins)
    G = _envelope_basis(times, fs, n, rates)
    for b in range(len(members)):
        if nbins[b] == 0 or not np.any(level[b] > 0):
            continue
        C[b] = _fit_log_envelope(G, level[b], floor_rms[b])
        if np.max(G @ C[b]) < FLOOR_MARGIN * floor_rms[b]:   # never clear of the floor: nothing measured
            C[b] = 0.0
    return C


def _fit_log_envelope(G: np.ndarray, level: np.ndarray, floor: float) -> np.ndarray:
    """c ≥ 0 (J,) minimising Σ_frames (ln(G c + floor) − ln(level + floor))²: a relative error
    that weighs an overshoot as an undershoot (a linear 1/level weighting does not and
    underestimates slow envelopes); started from the NNLS fit with 1/(level + floor) weights."""
    floor = max(float(floor), 1e-12 * float(level.max()), 1e-300)
    wt = 1.0 / (level + floor)
    c0 = nnls(G * wt[:, None], level * wt)[0]
    target = np.log(level + floor)
    fun = lambda c: np.log(G @ c + floor) - target                       # noqa: E731
    jac = lambda c: G / (G @ c + floor)[:, None]                           # noqa: E731
    return least_squares(fun, c0, jac=jac, bounds=(0.0, np.inf), method="trf", max_nfev=50).x


def _band_power(x, fs, n, members, robust):
    """(frame times (F,) s, per-bin power per band and frame (B, F)): median/ln 2 or mean."""
    times, spec = stft(x, fs, nperseg=n, noverlap=n - n // 4, boundary=None, padded=False)[1:]
    P = np.abs(spec) ** 2
    out = np.zeros((len(members), P.shape[1]))
    prev, nxt = np.maximum(np.arange(P.shape[1]) - 1, 0), np.minimum(np.arange(P.shape[1]) + 1, P.shape[1] - 1)
    for b, m in enumerate(members):
        if m.any() and robust:      # the band's bins in this frame and its two neighbours (hop ¼)
            out[b] = np.median(np.concatenate([P[m][:, prev], P[m], P[m][:, nxt]]), axis=0) / np.log(2)
        elif m.any():
            out[b] = np.mean(P[m], axis=0)
    return times, out


def render_envelopes(C: np.ndarray, edges: np.ndarray, fs: float, T: int, rates=RATES) -> np.ndarray:
    """(T,) float64: the residual of coefficients C (B, J) for a unit impulse at t = 0 (one-shot,
    the same noise table as ``residual_block``)."""
    table = noise_table(tuple(float(e) for e in edges), float(fs))
    t = np.arange(T) / fs
    env = np.exp(-np.outer(t, np.asarray(rates, np.float64))) @ C.T            # (T, B)
    idx = np.arange(T) % len(table)
    return np.einsum("tb,tb->t", env, table[idx].astype(np.float64))


def keep_bands_that_help(recording: np.ndarray, modal: np.ndarray, C: np.ndarray, fs: float,
                         edges: np.ndarray) -> np.ndarray:
    """C (B, J) with the bands zeroed where adding the residual does not lower the recording's
    own log-spectral error (analysis STFT; a band of weak, stable partials is better left to
    the modes than filled with noise)."""
    if not np.any(C):
        return C
    n = _window(fs)
    r = render_envelopes(C, edges, fs, len(recording))
    f, _, X = stft(recording, fs, nperseg=n, noverlap=n - n // 4, boundary=None, padded=False)
    spec = [np.abs(stft(x, fs, nperseg=n, noverlap=n - n // 4, boundary=None, padded=False)[2]) ** 2
            for x in (modal, modal + r)]
    Px = np.abs(X) ** 2
    eps = 1e-10 * Px.max()
    frames = Px.sum(axis=0) >= 1e-6 * Px.sum(axis=0).max()
    L = [np.log(P[:, frames] + eps) - np.log(Px[:, frames] + eps) for P in spec]
    out = C.copy()
    for b, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        m = (f >= lo) & (f < hi) & (f > 0)
        if m.any() and np.mean(L[1][m] ** 2) >= np.mean(L[0][m] ** 2):
            out[b] = 0.0
    return out


def fit_residual(recordings: np.ndarray, modal: np.ndarray, fs: float, background=None,
                 impulse_n_s: float = 1.0) -> dict:
    """The residual model of K vertices.

    Parameters
    ----------
    recordings, modal : (K, T) Pa from t = 0 (the trigger): what was recorded and the modal
        model's rendering of the same strike
    fs : Hz; background : (T_b,) Pa or None; impulse_n_s : the strike's impulse, N·s

    Returns
    -------
    dict with ``residual_edges_hz`` (B+1,), ``residual_rates`` (J,) 1/s and
    ``residual_envelopes`` (B, J, K) Pa/(N·s), float32 (the ``ModalModel`` fields).
    """
    Y = np.atleast_2d(np.asarray(recordings, np.float64))
    M = np.atleast_2d(np.asarray(modal, np.float64))
    edges = residual_bands(fs)
    env = np.stack([keep_bands_that_help(y, m, fit_residual_envelope(y - m, background, fs, edges), fs, edges)
                    for y, m in zip(Y, M)], axis=-1) / impulse_n_s
    return {"residual_edges_hz": edges.astype(np.float32), "residual_rates": np.asarray(RATES, np.float32),
            "residual_envelopes": env.astype(np.float32)}


@functools.lru_cache(maxsize=8)
def noise_table(edges: tuple, fs: float, period: int = TABLE_LENGTH, seed: int = TABLE_SEED) -> np.ndarray:
    """(period, B) float32, read-only: unit-variance periodic noise of each band (one
    random-phase spectrum from ``PortableRng(seed)`` cut at ``edges`` Hz; bands above fs/2 are 0)."""
    from ..portable_rng import PortableRng
    rng = PortableRng(seed)
    phase = np.array([rng.uniform() for _ in range(period // 2 + 1)])
    spec = np.exp(2j * np.pi * phase)
    f = np.fft.rfftfreq(period, 1 / fs)
    out = np.zeros((period, len(edges) - 1), np.float32)
    for b, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        m = (f >= lo) & (f < hi) & (f > 0) & (f < fs / 2)
        if m.any():
            x = np.fft.irfft(spec * m, period)
            out[:, b] = x / np.sqrt(np.mean(x ** 2))
    out.setflags(write=False)
    return out


@dataclass(frozen=True, eq=False)
class ResidualArrays:
    """Read-only: fs Hz; rates (J,) 1/s; forward (J, chunk+1) r^k; inverse (J, chunk) r^−m,
    float64; table (period + chunk, B) float64 band noise (its head repeated at the end);
    period, chunk (samples per closed-form step)."""

    fs: float
    rates: np.ndarray
    forward: np.ndarray
    inverse: np.ndarray
    table: np.ndarray
    period: int
    chunk: int


@dataclass(eq=False)
class ResidualLive:
    """Replayable: filters (J,) float64, the x ⋆ e^{−λ_j t} states (N·s); position (1,) int64
    into the noise table; coefficients (J, B) float64 Pa/(N·s) of the current contact."""

    filters: np.ndarray
    position: np.ndarray
    coefficients: np.ndarray


@dataclass(eq=False)
class ResidualScratch:
    """filtered, free (J, chunk) float64; envelope (chunk, B) float64; magnitude (J,)
    float64 and small (J,) bool for the flush; total (chunk,) float64 the output before float32."""

    filtered: np.ndarray
    free: np.ndarray
    envelope: np.ndarray
    magnitude: np.ndarray
    small: np.ndarray
    total: np.ndarray


@dataclass(eq=False)
class ResidualState:
    """A residual renderer (``physcan.realtime``): model / live / scratch."""

    model: ResidualArrays
    live: ResidualLive
    scratch: ResidualScratch


def has_residual(model) -> bool:
    """Whether a ``ModalModel`` carries a residual model."""
    return getattr(model, "residual_envelopes", None) is not None


def init_residual(model, fs: float = 44100.0, *, max_block: int = 512) -> ResidualState:
    """A silent residual renderer of ``model`` (a ``ModalModel`` with residual fields) at ``fs`` Hz.

    Raises
    ------
    ValueError
        When the model has no residual, on inconsistent residual shapes, negative or
        non-finite coefficients or rates, fs ≤ 0, or max_block < 1.
    """
    if not has_residual(model):
        raise ValueError("model has no residual (residual_envelopes is None); fit with residual=True")
    edges = np.asarray(model.residual_edges_hz, np.float64)
    rates = np.asarray(model.residual_rates, np.float64)
    env = np.asarray(model.residual_envelopes, np.float64)
    K = len(np.asarray(model.vertex_ids))
    if edges.ndim != 1 or rates.ndim != 1 or env.shape != (len(edges) - 1, len(rates), K):
        raise ValueError(f"residual shapes: edges {edges.shape}, rates {rates.shape}, envelopes {env.shape}; "
                         f"need (B+1,), (J,), (B, J, K={K})")
    if not (np.all(np.isfinite(env)) and np.all(env >= 0) and np.all(np.isfinite(rates)) and np.all(rates > 0)
            and np.all(np.diff(edges) > 0)):
        raise ValueError("residual_envelopes must be finite and ≥ 0, residual_rates finite and > 0 (1/s), "
                         "residual_edges_hz increasing (Hz)")
    if not fs > 0 or int(max_block) < 1:
        raise ValueError(f"fs={fs!r} Hz must be > 0 and max_block={max_block!r} ≥ 1")
    chunk = int(max(1, min(int(max_block), CHUNK_EXPONENT * fs / rates.max())))
    r = np.exp(-rates / fs)
    k = np.arange(chunk + 1, dtype=np.float64)[:, None]
    base = noise_table(tuple(float(e) for e in edges), float(fs))
    table = np.concatenate([base, base[:chunk]]).astype(np.float64)
    J, B = len(rates), len(edges) - 1
    return ResidualState(
        model=ResidualArrays(fs=float(fs), rates=rates, forward=(r[None, :] ** k).T.copy(),
                             inverse=(r[None, :] ** -k[:chunk]).T.copy(),
                             table=table, period=len(base), chunk=chunk),
        live=ResidualLive(filters=np.zeros(J), position=np.zeros(1, np.int64), coefficients=np.zeros((J, B))),
        scratch=ResidualScratch(filtered=np.zeros((J, chunk)), free=np.zeros((J, chunk)), envelope=np.zeros((chunk, B)),
                                magnitude=np.zeros(J), small=np.zeros(J, bool), total=np.zeros(chunk)))


def set_residual(state: ResidualState, coefficients: np.ndarray) -> None:
    """The contact's coefficients (B, J) Pa/(N·s) (``contact_residual``), from the next block on."""
    np.copyto(state.live.coefficients, np.asarray(coefficients).T)


def clear_residual(state: ResidualState) -> None:
    """Back to the state ``init_residual`` gave: silent, no contact, table position 0."""
    state.live.filters[:] = 0
    state.live.position[:] = 0
    state.live.coefficients[:] = 0


def _chunk(state: ResidualState, x, out) -> None:
    m, lv, sc = state.model, state.live, state.scratch
    B = len(out)
    xin = sc.total[:B]
    if x is not None:
        np.copyto(xin, x, casting="unsafe")                     # float64: no casting buffers below
    for j in range(len(lv.filters)):                            # 1-D contiguous per rate: unbuffered
        S, free = sc.filtered[j, :B], sc.free[j, :B]
        np.multiply(m.forward[j, 1:B + 1], lv.filters[j], out=free)     # r^{k+1} s
        if x is None:
            np.copyto(S, free)
        else:
            np.multiply(xin, m.inverse[j, :B], out=S)           # r^{−m} x_m
            np.cumsum(S, out=S)
            np.multiply(S, m.forward[j, :B], out=S)
            np.add(S, free, out=S)
        lv.filters[j] = S[B - 1]
    np.abs(lv.filters, out=sc.magnitude)
    np.less(sc.magnitude, _FLUSH, out=sc.small)
    np.copyto(lv.filters, 0.0, where=sc.small)
    E = sc.envelope[:B]
    np.matmul(sc.filtered[:, :B].T, lv.coefficients, out=E)
    p = int(lv.position[0])
    np.multiply(E, m.table[p:p + B], out=E)
    np.sum(E, axis=1, out=xin)
    np.copyto(out, xin, casting="unsafe")
    lv.position[0] = (p + B) % m.period


def residual_block(state: ResidualState, excitation: np.ndarray | None, out: np.ndarray) -> np.ndarray:
    """Render ``len(out)`` samples of the residual (Pa) into ``out`` (overwritten).

    excitation : (B,) N·s per sample (as ``synth.synth_block``), or None for no input.
    Never allocates arrays of its own and never raises; returns ``out``.
    """
    c = state.model.chunk
    for s in range(0, len(out), c):
        e = min(s + c, len(out))
        _chunk(state, None if excitation is None else excitation[s:e], out[s:e])
    return out
