"""Per-strike pulse widths from the data, and gains from the individual strikes (paper §7).

Each solenoid strike has its own contact-pulse width τ_r (the pinger's manifest gives the
nominal width and its jitter, not the per-strike value). After a pulse, mode n of strike
r has complex amplitude c_rn = a_nk J P(s_n; τ_r) (``pulse.py``) with a real modal gain
a_nk (a real mode shape radiating in phase; Eq. 3 has no phase term). The raised-cosine
pulse delays mode n by ≈ ω_n τ/2, so the phases of all modes of one strike pin τ_r down:
τ̂_r = argmin_τ Σ_n W_rn Im(c_rn · conj(P̂(s_n; τ)))², P̂ = P/|P|, W_rn = 1/S(f_n)
(the least-squares residual of c ≈ a·P with a real, weighted by the noise density).
This matters above ~15 kHz, where a 0.1 ms pulse's low-pass |P| changes by several dB
across a ±10 % width spread. Gains then combine the strikes of a vertex by least squares:
a_nk = Σ_r Re(conj(P_rn) c_rn) / (J Σ_r |P_rn|²).

Limit: the estimate assumes no extra delay between trigger and pressure (true for the
virtual facility, whose truth ignores propagation; a real rig's acoustic delay r/c would be
read as width). Estimates that hit the search edge (nominal·(1 ± 2·jitter)) fall back to
the nominal width, and the count is reported.
"""
from __future__ import annotations

import numpy as np

from .pulse import pulse_transfer


def estimate_pulse_widths(c: np.ndarray, poles: np.ndarray, nominal_s: float, jitter: float,
                          noise_psd, n_grid: int = 81) -> tuple[np.ndarray, np.ndarray]:
    """Widths (R,) s of the strikes with amplitudes c (R, N) Pa on poles (N,) 1/s, and a
    (R,) bool flag of strikes that fell back to the nominal width."""
    c = np.atleast_2d(c)
    span = max(2.0 * float(jitter), 0.05)
    grid = nominal_s * np.linspace(1 - span, 1 + span, n_grid)
    P = np.stack([pulse_transfer(poles, w, 1.0) for w in grid])          # (G, N)
    Ph = P / np.maximum(np.abs(P), 1e-300)
    W = 1.0 / np.maximum(noise_psd(poles.imag / (2 * np.pi)), 1e-300)
    cr, ci = c.real * W, c.imag * W
    pr, pi = Ph.real, Ph.imag
    # Σ_n W (Im c Re P̂ − Re c Im P̂)², for all strikes × grid widths at once
    res = (ci * c.imag) @ (pr ** 2).T - 2 * (ci * c.real) @ (pr * pi).T + (cr * c.real) @ (pi ** 2).T
    g = np.argmin(res, axis=1)
    edge = (g == 0) | (g == n_grid - 1)
    gi = np.clip(g, 1, n_grid - 2)
    rows = np.arange(len(g))
    a, b, e = res[rows, gi - 1], res[rows, gi], res[rows, gi + 1]
    den = a - 2 * b + e
    off = np.where(den > 0, 0.5 * (a - e) / np.where(den > 0, den, 1.0), 0.0)
    w = grid[gi] + np.clip(off, -1, 1) * (grid[1] - grid[0])
    return np.where(edge, nominal_s, w), edge


def strike_locking(c: np.ndarray, poles: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """(N,) in [0, 1]: |c|²-weighted mean over strikes of cos² of the angle of c_rn/P_rn to
    the real axis. A mode the strike excites is locked to it (≈ 1: a real gain); a line
    the strike does not excite (mains hum, random phase per strike) gives ≈ 0.5."""
    P = np.stack([pulse_transfer(poles, w, 1.0) for w in widths])
    q = np.atleast_2d(c) * np.conj(P)
    w = np.abs(q) ** 2
    return np.sum(q.real ** 2, axis=0) / np.maximum(np.sum(w, axis=0), 1e-300)


def strike_gains(c: np.ndarray, poles: np.ndarray, widths: np.ndarray, groups: np.ndarray, n_groups: int,
                 impulse_n_s: float) -> np.ndarray:
    """Signed gains (N, n_groups) Pa/(N·s) from strikes c (R, N) with widths (R,) s, strike r
    belonging to column groups[r]."""
    P = np.stack([pulse_transfer(poles, w, impulse_n_s) for w in widths])   # (R, N)
    num = np.zeros((n_groups, len(poles)))
    den = np.zeros((n_groups, len(poles)))
    np.add.at(num, groups, (np.conj(P) * c).real)
    np.add.at(den, groups, np.abs(P) ** 2)
    return (num / np.maximum(den, 1e-300)).T
