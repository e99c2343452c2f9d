"""The surface normal along a rub from the forward and reverse forces (paper §6).

f⁺/|f⁺| + f⁻/|f⁻| bisects the two force directions, which lie symmetrically about n (their
friction parts cancel), so it points along n at each matched point. A quadratic in the arc
coordinate s, per component, then normalised, gives the smooth model n(s).
"""
from __future__ import annotations

import numpy as np

NORMAL_DEGREE = 2


def fit_normal_model(s_bin, f_plus, f_minus, degree: int = NORMAL_DEGREE) -> np.ndarray:
    """Polynomial coefficients (degree+1, 3) of n(s) (highest power first, s in m) from
    matched bins s_bin (K,) m, f⁺ (K, 3) N, f⁻ (K, 3) N."""
    s = np.asarray(s_bin, float)
    a = f_plus / np.linalg.norm(f_plus, axis=1, keepdims=True)
    b = f_minus / np.linalg.norm(f_minus, axis=1, keepdims=True)
    m = a + b
    m /= np.linalg.norm(m, axis=1, keepdims=True)
    deg = min(int(degree), max(len(s) - 1, 0))
    c = np.polyfit(s - s.mean(), m, deg) if len(s) > 1 else m[:1]
    out = np.zeros((degree + 1, 3))
    out[degree - deg:] = c
    return np.vstack([out, [[s.mean()] * 3]])  # last row: centring offset


def eval_normal_model(coef, s) -> np.ndarray:
    """Unit normals (T, 3) of the model ``coef`` (from ``fit_normal_model``) at s (T,) m."""
    s = np.asarray(s, float) - coef[-1, 0]
    n = np.stack([np.polyval(coef[:-1, j], s) for j in range(3)], axis=-1)
    return n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-30)
