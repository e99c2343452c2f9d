"""Effective friction μ_e(x) along a rub, resampled on the spatial step Δ (paper §6).

At each sample, f = f_n [n(x) − μ_e u_m(x)] with n(x) from the fitted normal model and u_m
the direction of motion (the derivative of a quadratic fit of the recorded positions,
projected onto the plane ⊥ n, signed by the stroke). Since u_m ⊥ n, f_n = f·n and
μ_e = −f·u_m / f·n. Per-sample values are averaged in bins of width Δ, first per stroke,
then over the two strokes (the same surface, independent noise).
"""
from __future__ import annotations

import numpy as np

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
    sb = sig.s_bin
    if s_range is not None:
        sb = sb[(sb >= s_range[0]) & (sb <= s_range[1])]
    if len(sb) == 0:
        return np.zeros(0), np.zeros(0)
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
    per = []
    for sgn in (1, -1):
        m = keep & (sig.stroke == sgn)
        cnt = np.bincount(idx[m], minlength=nb)
        tot = np.bincount(idx[m], weights=mu[m], minlength=nb)
        per.append(np.where(cnt > 0, tot / np.maximum(cnt, 1), np.nan))
    per = np.stack(per)
    cnt = np.sum(np.isfinite(per), axis=0)
    both = np.where(cnt > 0, np.nansum(per, axis=0) / np.maximum(cnt, 1), np.nan)
    grid = lo + (np.arange(nb) + 0.5) * step
    ok = np.isfinite(both)
    return grid[ok], both[ok]
