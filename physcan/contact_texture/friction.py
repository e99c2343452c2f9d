"""Coulomb friction from forward and reverse strokes, independent of the surface normal (paper §6).

With f⁺ = f_n⁺ (n − μ u) and f⁻ = f_n⁻ (n + μ u) at the same point, the angle θ between
f⁺ and f⁻ satisfies μ = tan(θ/2), whatever n, f_n⁺, f_n⁻ are. The path estimate is a trimmed
mean of the per-point values (robust to force spikes). ``estimate_mu_naive`` trusts the mesh
normal instead — the baseline the issue compares against.
"""
from __future__ import annotations

import numpy as np

TRIM_FRACTION = 0.1   # each side


def _unit(v):
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-30)


def mu_from_angle(f_plus, f_minus) -> np.ndarray:
    """Per-point μ (K,) = tan(θ/2), θ the angle between f⁺ (K, 3) N and f⁻ (K, 3) N."""
    a, b = _unit(np.asarray(f_plus, float)), _unit(np.asarray(f_minus, float))
    # θ/2 via atan2 of half-difference and half-sum: accurate for small θ
    return np.linalg.norm(a - b, axis=-1) / np.maximum(np.linalg.norm(a + b, axis=-1), 1e-30)


def trimmed_mean(x, trim: float = TRIM_FRACTION) -> float:
    """Mean of ``x`` after dropping the ``trim`` fraction at each end."""
    x = np.sort(np.asarray(x, float).ravel())
    k = int(np.floor(trim * len(x)))
    return float(np.mean(x[k: len(x) - k])) if len(x) > 2 * k else float(np.median(x))


def estimate_mu(f_plus, f_minus) -> float:
    """Robust path estimate of μ from matched forward/reverse forces (K, 3) N."""
    return trimmed_mean(mu_from_angle(f_plus, f_minus))


def estimate_mu_naive(f_plus, f_minus, mesh_normal, direction) -> float:
    """μ from f = f_n (n_mesh − μ u), trusting the mesh normal (3,), with u the planned path
    direction (3,) projected onto the mesh tangent plane: the mean of both strokes' −f·u / f·n."""
    n = _unit(np.asarray(mesh_normal, float))
    u = np.asarray(direction, float)
    u = _unit(u - (u @ n) * n)
    fp, fm = np.asarray(f_plus, float), np.asarray(f_minus, float)
    mp = -(fp @ u) / (fp @ n)
    mm = (fm @ u) / (fm @ n)
    return trimmed_mean(np.concatenate([mp, mm]))
