"""AR(p) seen through white measurement noise: the bias-compensated covariance method (paper §6).

The measured effective friction is μ_e = μ + μ̃ + w with μ̃ the AR(p) roughness and w white
sensor noise of known, per-sample variance d(k) (from the force sensor's calibration, see
``roughness.effective_friction_with_noise``). Measured x = μ̃ + w is an ARMA(p, p), and the
plain covariance method is biased: the noise adds d to the diagonal of XᵀX, which pulls the
coefficients toward zero and inflates σ (in a smooth region σ is then just the noise floor).

Bias-compensated least squares (Sakai & Arase 1979; Zheng, *IEEE TSP* 47, 1999): since
w(k) is uncorrelated with x(k − i) for i ≥ 1, E[Xᵀy] carries no noise term and

    â = (XᵀX − D)⁻¹ Xᵀy,  D = diag(Σ_k d(k − i)),
    σ̂² = (RSS − âᵀDâ) / (n − p) − mean_k d(k).

Intervals: the estimating function ψ_k = x_k e_k + D_k â (e_k the prediction residual, an
MA(p)) has autocovariance only at lags |j| ≤ p, so the sandwich H⁻¹ S H⁻¹ with H = XᵀX − D
and S the lag-≤p sum of ψ_k ψ_{k+j}ᵀ is consistent; σ̂²'s interval uses the same lag-≤p
(HAC) variance of its per-row terms. With d ≡ 0 this falls back to ``fit_ar_covariance``.

Limit: when the roughness is far below the noise floor (σ² / d ≲ 0.1 on a few hundred
samples) H can be indefinite; the fit then keeps the uncompensated coefficients, reports σ
from the compensated variance (floored at 0) and sets ``noise_limited``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from physcan.contact_texture.ar import ARFit, _segments, fit_ar_covariance


@dataclass(frozen=True)
class NoisyARFit(ARFit):
    """ARFit plus noise_var (mean measurement-noise variance d) and noise_limited (bool: the
    compensation was not identifiable and the plain coefficients were kept)."""

    noise_var: float = 0.0
    noise_limited: bool = False


def _rows(x, d, p):
    """Per segment: X (n, p), y (n,), noise variances of the regressors Dk (n, p) and of y (n,)."""
    out = []
    for s, v in zip(x, d):
        if len(s) <= p:
            continue
        idx = np.arange(p, len(s))
        X = np.stack([s[idx - i] for i in range(1, p + 1)], axis=1)
        Dk = np.stack([v[idx - i] for i in range(1, p + 1)], axis=1)
        out.append((X, s[idx], Dk, v[idx]))
    return out


def _lag_sum(z, p, bartlett=False):
    """Σ_{|j| ≤ p} w_j Σ_k z_k z_{k+j}ᵀ for z (n, m) of one segment: (m, m); w_j = 1, or the
    Bartlett weights 1 − j/(p + 1) (always positive semi-definite, Newey & West 1987)."""
    S = z.T @ z
    for j in range(1, min(p, len(z) - 1) + 1):
        C = z[:-j].T @ z[j:]
        S += (1 - j / (p + 1) if bartlett else 1.0) * (C + C.T)
    return S


def _hac(parts, p):
    """Lag-≤p sum over segments (``parts`` a list of (n_j, m) arrays), the Bartlett-weighted
    one where the plain truncated sum is not positive definite."""
    S = sum(_lag_sum(z, p) for z in parts)
    if np.linalg.eigvalsh(np.atleast_2d(S)).min() <= 0:
        S = sum(_lag_sum(z, p, bartlett=True) for z in parts)
    return S


def fit_ar_noisy(x, noise_var, p: int, *, level: float = 0.95) -> NoisyARFit:
    """AR(p) of the signal under white noise of known variance (bias-compensated covariance method).

    Parameters
    ----------
    x : sequence of 1-D segments (N_j,), dimensionless (μ̃ + noise on step Δ), or one array
    noise_var : matching sequence of (N_j,) noise variances per sample (dimensionless²), or a scalar
    p : int ≥ 1, model order
    level : two-sided confidence level

    Returns
    -------
    NoisyARFit (see module docstring for the intervals)

    Raises
    ------
    ValueError
        p < 1, NaN data, a negative or mis-shaped noise variance, too few equations.
    """
    segs = _segments(x)
    if np.isscalar(noise_var):
        d = [np.full(len(s), float(noise_var)) for s in segs]
    else:
        d = [np.asarray(v, dtype=np.float64).ravel() for v in
             ([noise_var] if isinstance(noise_var, np.ndarray) and noise_var.ndim == 1 else noise_var)]
    if len(d) != len(segs) or any(len(a) != len(b) for a, b in zip(d, segs)):
        raise ValueError("noise_var must match x: one variance per sample of every segment")
    if any(not np.all(np.isfinite(v) & (v >= 0)) for v in d):
        raise ValueError("noise_var must be finite and ≥ 0 (a variance, dimensionless²)")
    plain = fit_ar_covariance(segs, p, level=level)
    if all(not np.any(v > 0) for v in d):
        return NoisyARFit(**plain.__dict__)
    rows = _rows(segs, d, p)
    XtX = sum(X.T @ X for X, _, _, _ in rows)
    Xty = sum(X.T @ y for X, y, _, _ in rows)
    D = np.diag(sum(Dk.sum(axis=0) for _, _, Dk, _ in rows))
    n = sum(len(y) for _, y, _, _ in rows)
    dbar = float(sum(dy.sum() for _, _, _, dy in rows) / n)
    H = XtX - D
    ev = np.linalg.eigvalsh(H)
    limited = not ev.min() > 1e-6 * np.linalg.eigvalsh(XtX).max()
    a = plain.a if limited else np.linalg.solve(H, Xty)
    if not limited and np.any(np.abs(np.roots(np.concatenate([[1.0], -a]))) >= 1.0):
        limited, a = True, plain.a   # compensation pushed a pole outside: not identifiable here
    dof = n - p
    psi, q = [], []
    for X, y, Dk, dy in rows:
        e = y - X @ a
        psi.append(X * e[:, None] + Dk * a[None, :])
        q.append(e * e - dy - (Dk * a * a).sum(axis=1))
    S = _hac(psi, p)
    if limited:
        cov, ci = plain.cov, plain.ci
    else:
        Hi = np.linalg.inv(H)
        cov = Hi @ S @ Hi
        cov = 0.5 * (cov + cov.T)
        half = stats.t.ppf(0.5 + level / 2, dof) * np.sqrt(np.maximum(np.diag(cov), 0.0))
        ci = np.stack([a - half, a + half], axis=1)
    qa = np.concatenate(q)
    s2 = float(qa.sum() / dof)
    rss = float(sum(np.sum((y - X @ a) ** 2) for X, y, _, _ in rows))
    var_s2 = float(_hac([(qq - s2)[:, None] for qq in q], p)[0, 0]) / dof ** 2
    z = stats.norm.ppf(0.5 + level / 2)
    lo, hi = s2 - z * np.sqrt(var_s2), s2 + z * np.sqrt(var_s2)
    sigma_ci = np.sqrt(np.maximum([lo, hi], 0.0))
    return NoisyARFit(a=np.asarray(a, float), sigma=float(np.sqrt(max(s2, 0.0))), cov=cov, n_eq=n,
                      rss=rss, ci=ci, sigma_ci=sigma_ci, level=level, noise_var=dbar,
                      noise_limited=bool(limited))
