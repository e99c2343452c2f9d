"""Effective friction μ_e(x) along a rub, resampled on the spatial step Δ (paper §6).

At each sample, f = f_n [n(x) − μ_e u_m(x)] with n(x) from the fitted normal model and u_m
the direction of motion (the derivative of a quadratic fit of the recorded positions,
projected onto the plane ⊥ n, signed by the stroke). Since u_m ⊥ n, f_n = f·n and
μ_e = −f·u_m / f·n. Per-sample values are averaged in bins of width Δ, first per stroke,
then over the two strokes (the same surface, independent noise).

The sensor noise this leaves in each bin is white (every sample has its own noise) with a
variance known from the force sensor's calibration: with δf the force noise (covariance
Σ = diag(noise_std²)), δμ_e = −δf·(u_m + μ_e n) / f_n per sample, averaged over the bin's
samples (``effective_friction_with_noise``; the AR fit subtracts it, see ``ar_noise``).
Without a calibrated noise_std the within-bin scatter of the per-sample values is used
(μ̃ is defined on the Δ grid, so that scatter is noise).
"""
from __future__ import annotations

import numpy as np
from scipy.linalg import solve_banded

from physcan.contact_texture.normal import eval_normal_model


def motion_directions(sig, normals, mask=None) -> np.ndarray:
    """Unit directions of motion (T, 3) on the surface for the samples of ``sig`` selected by
    ``mask`` (T,) bool (default all; others get the fit of the selected ones extrapolated)."""
    mask = np.ones(len(sig.s), bool) if mask is None else np.asarray(mask, bool)
    u = np.empty_like(sig.position)
    for sgn in (1, -1):
        m = sig.stroke == sgn
        fit = m & mask if np.sum(m & mask) > 3 else m
        s = sig.s[fit]
        mean = s.mean()
        deg = 2 if len(s) > 3 else 1
        c = np.polyfit(s - mean, sig.position[fit], deg)
        dc = np.array([np.polyder(c[:, j]) for j in range(3)]).T
        sc = sig.s[m] - mean
        u[m] = sgn * np.stack([np.polyval(dc[:, j], sc) for j in range(3)], axis=1)
    u -= np.sum(u * normals, axis=1, keepdims=True) * normals
    return u / np.maximum(np.linalg.norm(u, axis=1, keepdims=True), 1e-30)


def effective_friction(sig, normal_coef, step: float, s_range=None) -> tuple[np.ndarray, np.ndarray]:
    """μ_e on bins of width ``step`` (m) over the matched stretch of ``sig`` (or the part of it
    inside ``s_range`` = (s_lo, s_hi) m): returns (s_bin (K,) m, mu_e (K,)).

    Raises ValueError naming the rub when the normal force f·n is not positive."""
    s, mu_e, _ = effective_friction_with_noise(sig, normal_coef, step, s_range)
    return s, mu_e


def effective_friction_with_noise(sig, normal_coef, step: float, s_range=None,
                                  force_noise_std=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """As ``effective_friction``, plus the sensor-noise variance (K,) of each μ_e bin
    (dimensionless²) from ``force_noise_std`` (3,) N (the calibration's force channels), or,
    when None, from the within-bin scatter of the per-sample values."""
    sb = sig.s_bin
    if s_range is not None:
        sb = sb[(sb >= s_range[0]) & (sb <= s_range[1])]
    if len(sb) == 0:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    lo = sb[0] - step / 2
    nb = int(round((sb[-1] - sb[0]) / step)) + 1
    inside = (sig.s >= lo) & (sig.s < lo + nb * step)
    n = eval_normal_model(normal_coef, sig.s)
    u = motion_directions(sig, n, inside)
    fn = np.sum(sig.force * n, axis=1)
    if np.median(fn[inside] if inside.any() else fn) <= 0:
        raise ValueError(f"rub {sig.rub_id}: the force along the estimated normal is ≤ 0 N "
                         "(probe not pressing on the surface)")
    mu = -np.sum(sig.force * u, axis=1) / np.where(np.abs(fn) > 1e-12, fn, 1e-12)
    idx = np.floor((sig.s - lo) / step).astype(np.int64)
    keep = (idx >= 0) & (idx < nb)
    if force_noise_std is not None:
        g = u + mu[:, None] * n
        v = (g * g) @ (np.asarray(force_noise_std, dtype=np.float64)[:3] ** 2) / np.maximum(fn * fn, 1e-24)
    per, pvar = [], []
    for sgn in (1, -1):
        m = keep & (sig.stroke == sgn)
        cnt = np.bincount(idx[m], minlength=nb)
        tot = np.bincount(idx[m], weights=mu[m], minlength=nb)
        mean = np.where(cnt > 0, tot / np.maximum(cnt, 1), np.nan)
        if force_noise_std is None:   # pooled within-bin scatter: one per-sample variance
            r = mu[m] - mean[idx[m]]
            dof = max(int(np.sum(m)) - int(np.sum(cnt > 0)), 1)
            vs = np.full(nb, float(r @ r) / dof)
        else:
            vs = np.bincount(idx[m], weights=v[m], minlength=nb) / np.maximum(cnt, 1)
        per.append(mean)
        pvar.append(np.where(cnt > 0, vs / np.maximum(cnt, 1), np.nan))
    per, pvar = np.stack(per), np.stack(pvar)
    cnt = np.sum(np.isfinite(per), axis=0)
    both = np.where(cnt > 0, np.nansum(per, axis=0) / np.maximum(cnt, 1), np.nan)
    var = np.where(cnt > 0, np.nansum(pvar, axis=0) / np.maximum(cnt, 1) ** 2, np.nan)
    grid = lo + (np.arange(nb) + 0.5) * step
    ok = np.isfinite(both)
    both[ok] = unmix_bins(both[ok], grid[ok], step, getattr(sig, "s_std", 0.0))
    return grid[ok], both[ok], var[ok]


def unmix_bins(x, s, step: float, s_std: float) -> np.ndarray:
    """Undo the leak between neighbouring Δ bins that the error of s causes.

    A sample within |δ| of a bin edge lands in the neighbouring bin when s is off by δ; with
    s error N(0, s_std²) and samples spread evenly, a fraction ε = s_std / (√(2π) Δ) of each
    bin's samples belongs to each neighbour: x = W μ̃ with W tridiagonal (1 − 2ε, ε). That
    smoothing biases a1 up, a2 and σ down (1.3 % per side at s_std = 3.3 µm); W is inverted
    over every run of adjacent bins (x (K,), s (K,) m bin centres)."""
    eps = float(s_std) / (np.sqrt(2 * np.pi) * step)
    if not eps > 1e-6 or len(x) < 3:
        return x
    out = np.array(x, dtype=np.float64)
    cut = np.flatnonzero(np.diff(s) > 1.5 * step) + 1
    for a, b in zip(np.r_[0, cut], np.r_[cut, len(x)]):
        n = b - a
        if n < 3:
            continue
        ab = np.zeros((3, n))
        ab[0, 1:] = eps
        ab[2, :-1] = eps
        ab[1] = 1 - 2 * eps
        ab[1, [0, -1]] = 1 - eps
        out[a:b] = solve_banded((1, 1), ab, out[a:b])
    return out
