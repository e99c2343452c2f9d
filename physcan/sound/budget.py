"""A mode budget: the N modes that matter most for resynthesis across the vertices.

With the poles s_n fixed, each recording y_k (T,) is a linear combination of the real
columns Im e^{s_n t} and Re e^{s_n t} (two per mode: amplitude and phase). The budget is
filled greedily (orthogonal matching pursuit in blocks of two columns; Pati, Rezaiifar &
Krishnaprasad 1993): at each step the mode whose columns, after projecting out the modes
already chosen, remove the most residual energy summed over all K vertices is added. So a
mode is chosen for the error it removes, not for its amplitude alone: of two modes that
explain the same part of the signal (a close pair, a pole split in two) only the better is
taken before the rest of the spectrum is served.

``select_for_resynthesis`` (what ``fit_recordings`` uses) runs the same greedy on a
weighted error that is closer to how a ring-out is heard and scored (log-spectral
distance, LSD, averages frames over a 60 dB decay and weights every bin alike), instead of
plain L2, which spends the budget on the loud first milliseconds:
- in time, the recordings are multiplied by e^{αt} (and the poles shifted by +α, so the
  columns stay damped exponentials), α = ``TIME_FLATTEN`` × the broadband amplitude decay
  rate of the recordings' energy-decay curve over its first 30 dB;
- in frequency, each mode's error reduction is weighted by S(f_n)^−``SPECTRAL_FLATTEN``,
  S the recordings' log-smoothed power spectrum (a half-whitening).
The gains are then fitted on the unweighted recordings, by least squares over every kept
mode jointly. Measured on benchmarks/sound_real (six recordings; four have more candidates
than the budget of 100): median LSD 4.77 → 4.55 dB, median EDC error 0.96 → 0.66 dB (clave
9.90 → 10.13 / 2.21 → 0.39, cowbell 3.79 → 3.60 / 1.13 → 1.10, sangban 5.75 → 5.50 /
0.78 → 0.86, Paiste 12.94 → 12.90 / 0.32 → 0.20 dB LSD / EDC).

Everything runs on the (2N, 2N) Gram matrix of the columns, which is a geometric sum in
closed form, Σ_m e^{(s_i+s_j)(t0+m/fs)} = e^{(s_i+s_j)t0} expm1(T x)/expm1(x),
x = (s_i+s_j)/fs (and the same with s̄_j), and on the (2N, K) correlations with the data:
O(T N K + N² + budget · N · budget) instead of a (T, 2N) least-squares problem per step.
"""
from __future__ import annotations

import numpy as np
from scipy.ndimage import uniform_filter1d
from scipy.signal import welch

#: Default budget of ``fit_sound`` / ``physcan fit --max-modes``: a tap model stays compact
DEFAULT_MAX_MODES = 100
#: Fraction (in dB) of the recordings' broadband decay undone before selection
TIME_FLATTEN = 0.5
#: Exponent of the spectral whitening of each mode's error reduction (0: none, 1: full)
SPECTRAL_FLATTEN = 0.5


def _geometric(x: np.ndarray, t0: float, fs: float, T: int) -> np.ndarray:
    """Σ_{m<T} e^{x (t0 fs + m)} for complex x (per sample), elementwise."""
    small = np.abs(x) < 1e-12
    xs = np.where(small, 1.0, x)
    ratio = np.where(small, T, np.expm1(T * xs) / np.expm1(xs))
    return np.exp(x * t0 * fs) * ratio


def mode_gram(poles: np.ndarray, t0: float, fs: float, T: int) -> np.ndarray:
    """Gram matrix (2N, 2N) of the columns [Im e^{s t}, Re e^{s t}], t = t0 + m/fs, m < T."""
    s = np.asarray(poles, dtype=np.complex128) / fs
    P = _geometric(s[:, None] + s[None, :], t0, fs, T)            # Σ u_i u_j
    Q = _geometric(s[:, None] + np.conj(s)[None, :], t0, fs, T)   # Σ u_i ū_j
    ii = (Q.real - P.real) / 2
    rr = (Q.real + P.real) / 2
    ir = (P.imag + Q.imag) / 2                                    # Σ Im u_i Re u_j
    return np.block([[ii, ir], [ir.T, rr]])


def select_modes(Y: np.ndarray, t: np.ndarray, poles: np.ndarray, max_modes: int, *,
                 with_residual: bool = False, weights: np.ndarray | None = None):
    """Indices (≤ max_modes,) into ``poles`` of the modes chosen, in the order chosen (and,
    with ``with_residual``, the squared residual Pa² of Y fitted by the chosen modes).

    Parameters
    ----------
    Y : (K, T) recordings, Pa; t : (T,) s, evenly spaced (the model's time axis)
    poles : (N,) complex 1/s; max_modes : the budget (≥ 1)

    Raises
    ------
    ValueError
        max_modes < 1, or t not evenly spaced.
    """
    if int(max_modes) != max_modes or max_modes < 1:
        raise ValueError(f"max_modes={max_modes!r}; allowed: an integer ≥ 1")
    poles = np.asarray(poles, dtype=np.complex128)
    N = len(poles)
    Y = np.atleast_2d(np.asarray(Y, dtype=np.float64))
    if N <= max_modes and not with_residual:
        return np.arange(N)
    t = np.asarray(t, dtype=np.float64)
    fs = (len(t) - 1) / (t[-1] - t[0])
    if not np.allclose(np.diff(t), 1 / fs, rtol=1e-6, atol=0):
        raise ValueError("t must be evenly spaced")
    G = mode_gram(poles, float(t[0]), fs, len(t))
    B = np.empty((2 * N, Y.shape[0]))
    for lo in range(0, N, 256):                                   # (T, 256) complex at a time
        hi = min(lo + 256, N)
        YE = Y @ np.exp(np.outer(t, poles[lo:hi]))
        B[lo:hi], B[N + lo:N + hi] = YE.imag.T, YE.real.T
    scale = 1.0 / np.sqrt(np.maximum(np.diag(G), 1e-300))
    G = G * scale[:, None] * scale[None, :]
    B = B * scale[:, None]
    pair = np.stack([np.arange(N), N + np.arange(N)], axis=1)     # (N, 2) columns of mode n
    W = np.zeros((2 * N, 0))                                      # G[:, S] L^{-T}
    Z = np.zeros((0, Y.shape[0]))                                 # L^{-1} B[S]
    chosen: list[int] = []
    free = np.ones(N, bool)
    for _ in range(min(int(max_modes), N)):
        Rb = B - W @ Z                                            # (2N, K) projected correlations
        gain = np.full(N, -np.inf)
        Wp = W[pair]                                              # (N, 2, |S|)
        Gp = G[pair[:, :, None], pair[:, None, :]] - Wp @ Wp.transpose(0, 2, 1)   # (N, 2, 2)
        Gp += 1e-12 * np.eye(2)
        r = Rb[pair]                                              # (N, 2, K)
        sol = np.linalg.solve(Gp[free], r[free])
        gain[free] = np.einsum("nik,nik->n", r[free], sol)
        if weights is not None:
            gain[free] *= weights[free]
        j = int(np.argmax(gain))
        if not np.isfinite(gain[j]) or gain[j] <= 0:
            break
        chosen.append(j)
        free[j] = False
        L = np.linalg.cholesky(Gp[j])                             # 2×2 block of the new factor
        Wn = np.linalg.solve(L, (G[:, pair[j]] - W @ Wp[j].T).T).T   # (2N, 2)
        Zn = np.linalg.solve(L, Rb[pair[j]])                      # (2, K)
        W = np.hstack([W, Wn])
        Z = np.vstack([Z, Zn])
    idx = np.array(chosen, dtype=np.int64)
    return (idx, max(float(np.sum(Y ** 2) - np.sum(Z ** 2)), 0.0)) if with_residual else idx


def broadband_decay_rate(Y: np.ndarray, fs: float, drop_db: float = 30.0) -> float:
    """Amplitude decay rate (1/s) at which the mean energy-decay curve (Schroeder) of the
    recordings Y (K, T) falls its first ``drop_db`` dB (0 if it never does)."""
    e = np.cumsum(np.sum(np.atleast_2d(Y) ** 2, axis=0)[::-1])[::-1]
    edc = 10 * np.log10(np.maximum(e / max(e[0], 1e-300), 1e-300))
    k = int(np.searchsorted(-edc, drop_db))
    return 0.0 if k >= len(edc) or k == 0 else drop_db * np.log(10) / 20 / (k / fs)


def select_for_resynthesis(Y: np.ndarray, t: np.ndarray, poles: np.ndarray, max_modes: int) -> np.ndarray:
    """``select_modes`` on the time- and spectrum-flattened error described in the module
    docstring: indices (≤ max_modes,) into ``poles``, in the order chosen (also when every
    mode fits the budget: the first n are then the best n-mode model). Y (K, T) Pa, t (T,) s evenly spaced,
    poles (N,) complex 1/s."""
    Y = np.atleast_2d(np.asarray(Y, dtype=np.float64))
    t = np.asarray(t, dtype=np.float64)
    poles = np.asarray(poles, dtype=np.complex128)
    fs = (len(t) - 1) / (t[-1] - t[0])
    alpha = TIME_FLATTEN * broadband_decay_rate(Y, fs)
    f, P = welch(Y, fs, nperseg=min(2048, Y.shape[1]))
    P = np.mean(P, axis=0)
    smooth = np.exp(uniform_filter1d(np.log(P + 1e-30 * max(P.max(), 1e-300)), 9))
    w = np.interp(poles.imag / (2 * np.pi), f, smooth) ** -SPECTRAL_FLATTEN
    # e^{αt} relative to t[0]: the same weighting whatever the model's time origin
    return select_modes(Y * np.exp(alpha * (t - t[0])), t, poles + alpha, max_modes, weights=w / w.max(),
                        with_residual=True)[0]
