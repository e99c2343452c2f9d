"""A raised-cosine contact-force pulse and its exact response through a damped mode.

The force of duration τ (s) and area J (N·s) is
f(u) = (J/τ)(1 − cos(2π u/τ)) for 0 ≤ u ≤ τ, zero elsewhere — a smooth finite
approximation of an impulse (the solenoid of paper §7, or a Hertz-like impact).

A mode with pole s = −d + iω (1/s) and gain a has impulse response a·Im(e^{st});
its response to the pulse is y(t) = a·Im(e^{st} F(s; min(t, τ))) with
F(s; T) = ∫₀^T f(u) e^{−su} du, evaluated in closed form (expm1 keeps it accurate for
|sT| ≪ 1). After the pulse, y is again a damped sinusoid with complex amplitude
a·P(s), P(s) = F(s; τ): a short pulse is a low-pass filter (first zero at f = 2/τ).
"""
from __future__ import annotations

import numpy as np


def _phi(x: np.ndarray, T: np.ndarray) -> np.ndarray:
    """∫₀^T e^{x u} du = expm1(xT)/x, with the limit T at x = 0."""
    x = np.asarray(x, dtype=np.complex128)
    safe = np.where(x == 0, 1.0, x)
    return np.where(x == 0, T, np.expm1(safe * T) / safe)


def pulse_integral(s: np.ndarray, width_s: float, impulse_n_s: float, T) -> np.ndarray:
    """F(s; T) = ∫₀^T f(u) e^{−su} du for the raised-cosine pulse (broadcasts s and T).

    Parameters
    ----------
    s : complex array, 1/s, poles −d + iω
    width_s : float, s, pulse duration τ > 0
    impulse_n_s : float, N·s, pulse area J
    T : float or array, s, upper limit (clipped to [0, τ])
    """
    s = np.asarray(s, dtype=np.complex128)
    T = np.clip(np.asarray(T, dtype=np.float64), 0.0, width_s)
    om = 2.0 * np.pi / width_s
    val = _phi(-s, T) - 0.5 * (_phi(1j * om - s, T) + _phi(-1j * om - s, T))
    return (impulse_n_s / width_s) * val


def pulse_transfer(s: np.ndarray, width_s: float | None, impulse_n_s: float) -> np.ndarray:
    """P(s) = F(s; τ): the complex factor a pulse applies to each mode (J for an ideal impulse)."""
    s = np.asarray(s, dtype=np.complex128)
    if width_s is None or width_s <= 0:
        return np.full(s.shape, impulse_n_s, dtype=np.complex128)
    return pulse_integral(s, width_s, impulse_n_s, width_s)


def pulse_response(poles: np.ndarray, gains: np.ndarray, t: np.ndarray, width_s: float | None,
                   impulse_n_s: float) -> np.ndarray:
    """Exact response y(t) = Σ_n a_n Im(e^{s_n t} F(s_n; min(t, τ))) of modes to one pulse.

    Parameters
    ----------
    poles : (N,) complex, 1/s; gains : (N,) or (N, R) real, Pa/(N·s)
    t : (T,) float, s, time since the pulse onset (negative times give 0)
    width_s : τ in s, or None/0 for an ideal impulse; impulse_n_s : J in N·s

    Returns
    -------
    (T,) or (R, T) float64, Pa
    """
    poles = np.asarray(poles, dtype=np.complex128)
    g = np.asarray(gains, dtype=np.float64)
    squeeze = g.ndim == 1
    g = g[:, None] if squeeze else g
    t = np.asarray(t, dtype=np.float64)
    tau = 0.0 if width_s is None else float(width_s)
    after = t >= tau
    out = np.zeros((g.shape[1], len(t)))
    P = pulse_transfer(poles, width_s, impulse_n_s)
    E = np.exp(np.outer(poles, t[after]))                      # (N, T_after)
    out[:, after] = ((g * P[:, None]).T @ E).imag
    during = (t >= 0) & ~after
    if np.any(during):
        td = t[during]
        F = pulse_integral(poles[:, None], tau, impulse_n_s, td[None, :])
        out[:, during] = (g.T @ (np.exp(np.outer(poles, td)) * F)).imag
    return out[0] if squeeze else out


def pulse_samples(width_s: float | None, impulse_n_s: float, fs: float) -> np.ndarray:
    """The pulse's area around each sample, [(n−½)/fs, (n+½)/fs) ∩ [0, τ]: (M,) float64 N·s, sum J.

    Feeding these as per-sample impulses is the midpoint rule: second-order accurate
    (relative error ≈ (ω/fs)²/24 for a mode at ω); an ideal impulse (τ None/0) is exact.
    """
    if width_s is None or width_s <= 0:
        return np.array([float(impulse_n_s)])
    n = int(np.ceil(width_s * fs)) + 2
    edges = np.clip((np.arange(n + 1) - 0.5) / fs, 0.0, width_s)
    om = 2.0 * np.pi / width_s
    cum = (impulse_n_s / width_s) * (edges - np.sin(om * edges) / om)
    return np.diff(cum)
