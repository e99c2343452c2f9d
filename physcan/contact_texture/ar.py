"""AR(p) estimation by the covariance method, order selection, and the reflection form (paper §6).

Model: x(k) = Σ_{i=1..p} a_i x(k − i) + σ ε(k), ε ~ N(0, 1). The covariance method is plain
least squares on the forward-prediction equations for k = p … N−1 (no windowing; the same
as MATLAB ``arcov`` / ``spectrum.arcovar`` up to the sign of a, and statsmodels
``AutoReg(trend='n')``). Several segments (e.g. rubs at one vertex) share one model: their
prediction equations are stacked, never across segment boundaries.

Reflection coefficients follow MATLAB ``poly2rc`` on A(z) = 1 − Σ a_i z⁻ⁱ (so for AR(1),
k₁ = −a₁). The filter 1/A(z) is stable iff every |k_m| < 1, and any convex combination of
reflection vectors in (−1, 1)ᵖ is again in (−1, 1)ᵖ — hence interpolation in this domain is
always stable (Markel & Gray, *Linear Prediction of Speech*, 1976, §5).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats


@dataclass(frozen=True)
class ARFit:
    """a (p,) coefficients; sigma innovation std; cov (p, p) covariance of a; n_eq number of
    prediction equations; rss residual sum of squares; ci (p, 2) confidence interval of a at
    ``level``; sigma_ci (2,)."""

    a: np.ndarray
    sigma: float
    cov: np.ndarray
    n_eq: int
    rss: float
    ci: np.ndarray
    sigma_ci: np.ndarray
    level: float


def _segments(x) -> list[np.ndarray]:
    if isinstance(x, np.ndarray) and x.ndim == 1:
        segs = [x]
    else:
        segs = [np.asarray(s, dtype=np.float64).ravel() for s in x]
    out = []
    for i, s in enumerate(segs):
        s = np.asarray(s, dtype=np.float64)
        if not np.all(np.isfinite(s)):
            raise ValueError(f"AR data segment {i} contains NaN or inf; allowed: finite values")
        out.append(s)
    return out


def prediction_equations(x, p: int, skip: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Stacked forward-prediction rows. Returns X (n, p) with X[k] = [x(k−1) … x(k−p)] and
    y (n,) = x(k), for k ≥ max(p, skip) within each segment."""
    start = max(p, skip)
    rows, ys = [], []
    for s in _segments(x):
        if len(s) <= start:
            continue
        idx = np.arange(start, len(s))
        rows.append(np.stack([s[idx - i] for i in range(1, p + 1)], axis=1) if p else
                    np.zeros((len(idx), 0)))
        ys.append(s[idx])
    if not rows:
        return np.zeros((0, p)), np.zeros(0)
    return np.concatenate(rows), np.concatenate(ys)


def fit_ar_covariance(x, p: int, *, level: float = 0.95) -> ARFit:
    """Fit AR(p) by the covariance method (least squares on forward prediction).

    Parameters
    ----------
    x : (N,) float array, or a sequence of 1-D segments, dimensionless (μ̃ samples on step Δ)
    p : int ≥ 1, model order
    level : confidence level of the intervals (two-sided)

    Returns
    -------
    ARFit
        Coefficient intervals from the least-squares covariance s² (XᵀX)⁻¹ and Student t;
        σ from RSS / (n − p) with a χ² interval.

    Raises
    ------
    ValueError
        If p < 1, data contain NaN, or there are fewer than 2p + 2 prediction equations.
    """
    p = int(p)
    if p < 1:
        raise ValueError(f"p={p!r}; the AR order must be an integer ≥ 1")
    if not 0 < level < 1:
        raise ValueError(f"level={level!r}; allowed: (0, 1)")
    X, y = prediction_equations(x, p)
    n = len(y)
    if n < 2 * p + 2:
        raise ValueError(f"AR({p}) needs at least {2 * p + 2} prediction equations; got {n} "
                         "(segments too short for this order)")
    a, *_ = np.linalg.lstsq(X, y, rcond=None)
    r = y - X @ a
    rss = float(r @ r)
    dof = n - p
    s2 = rss / dof
    cov = s2 * np.linalg.pinv(X.T @ X)
    t = stats.t.ppf(0.5 + level / 2, dof)
    half = t * np.sqrt(np.maximum(np.diag(cov), 0.0))
    ci = np.stack([a - half, a + half], axis=1)
    lo, hi = stats.chi2.ppf([0.5 + level / 2, 0.5 - level / 2], dof)
    sigma_ci = np.sqrt(rss / np.array([lo, hi]))
    return ARFit(a=a, sigma=float(np.sqrt(s2)), cov=cov, n_eq=n, rss=rss, ci=ci,
                 sigma_ci=sigma_ci, level=level)


def select_order(x, max_order: int = 8, criterion: str = "bic") -> int:
    """AR order p ∈ 1…max_order minimising AIC or BIC, all orders fitted on the same equations
    (k ≥ max_order) so the criteria are comparable. IC = n ln(RSS/n) + c·p, c = 2 (AIC) or ln n (BIC)."""
    if criterion not in ("aic", "bic"):
        raise ValueError(f"criterion={criterion!r}; allowed: 'aic', 'bic'")
    max_order = int(max_order)
    if max_order < 1:
        raise ValueError(f"max_order={max_order!r}; must be ≥ 1")
    best, best_ic = 1, np.inf
    for p in range(1, max_order + 1):
        X, y = prediction_equations(x, p, skip=max_order)
        n = len(y)
        if n < 2 * p + 2:
            break
        a, *_ = np.linalg.lstsq(X, y, rcond=None)
        rss = max(float(np.sum((y - X @ a) ** 2)), 1e-300)
        c = 2.0 if criterion == "aic" else np.log(n)
        ic = n * np.log(rss / n) + c * p
        if ic < best_ic:
            best, best_ic = p, ic
    return best


def ar_to_reflection(a) -> np.ndarray:
    """Step-down (backward Levinson) recursion: AR coefficients a (p,) → reflection k (p,).

    Raises ValueError when some |k_m| ≥ 1 makes the recursion undefined (unstable filter)."""
    alpha = -np.asarray(a, dtype=np.float64).ravel()   # A(z) = 1 + Σ α_i z⁻ⁱ
    p = len(alpha)
    k = np.zeros(p)
    for m in range(p, 0, -1):
        km = alpha[m - 1]
        k[m - 1] = km
        if m == 1:
            break
        den = 1.0 - km * km
        if den <= 0:
            raise ValueError(f"AR coefficients {list(np.ravel(a))} are unstable: reflection "
                             f"coefficient k_{m} = {km:.6g}; allowed: |k| < 1")
        alpha = (alpha[: m - 1] - km * alpha[m - 2::-1]) / den
    if np.any(np.abs(k) >= 1):
        raise ValueError(f"AR coefficients {list(np.ravel(a))} are unstable: reflection "
                         f"coefficients {k.tolist()}; allowed: |k| < 1")
    return k


def reflection_to_ar(k) -> np.ndarray:
    """Step-up recursion: reflection k (p,) → AR coefficients a (p,) (see module docstring)."""
    k = np.asarray(k, dtype=np.float64).ravel()
    alpha = np.zeros(0)
    for km in k:
        alpha = np.concatenate([alpha + km * alpha[::-1], [km]])
    return -alpha


def is_stable(a) -> bool:
    """True when every pole of 1/A(z) lies strictly inside the unit circle."""
    a = np.asarray(a, dtype=np.float64).ravel()
    if len(a) == 0:
        return True
    return bool(np.all(np.abs(np.roots(np.concatenate([[1.0], -a]))) < 1.0))


def stable_reflection(a, limit: float = 0.999) -> np.ndarray:
    """Reflection coefficients of ``a``, clamped into [−limit, limit] when the fit is unstable
    (the covariance method does not guarantee stability): poles are reflected inside first."""
    a = np.asarray(a, dtype=np.float64).ravel()
    if not is_stable(a):
        r = np.roots(np.concatenate([[1.0], -a]))
        big = np.abs(r) >= limit
        r[big] = limit * r[big] / np.abs(r[big])  # pull onto radius `limit`
        a = -np.real(np.poly(r))[1:]
    return np.clip(ar_to_reflection(a), -limit, limit)


def ar_spectrum(a, sigma: float, freqs) -> np.ndarray:
    """Power spectral density of the AR process, σ² / |A(e^{iω})|², at normalised frequencies
    ``freqs`` (cycles per sample, in [0, 0.5]); one-sided density per cycle/sample (× 2)."""
    a = np.asarray(a, dtype=np.float64).ravel()
    w = 2 * np.pi * np.asarray(freqs, dtype=np.float64)
    A = np.ones_like(w, dtype=np.complex128)
    for i, ai in enumerate(a, start=1):
        A -= ai * np.exp(-1j * w * i)
    return 2.0 * sigma ** 2 / np.abs(A) ** 2
