"""Per-vertex contact texture: Coulomb friction plus AR roughness (paper §6).

μ_e(x) = μ + μ̃(x), μ̃(k) = Σ_i a_i μ̃(k − i) + σ ε(k) on a spatial step Δ (m).
The AR model is stored as reflection coefficients, each in (−1, 1), so that any
convex combination of vertex models is a stable filter.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class ContactTexture:
    """Attributes
    ----------
    vertex_ids : (K,) uint32, vertex ids in MultiresMesh numbering
    mu : (K,) float32, dimensionless Coulomb coefficient
    reflection : (K, P) float32, reflection coefficients in (−1, 1), zero-padded past each vertex's order
    order : (K,) uint8, AR order p of each vertex (≤ P)
    sigma : (K,) float32, innovation standard deviation of μ̃ (dimensionless)
    step : float, m, the spatial step Δ
    measured : (K,) uint8, 1 where the vertex was rubbed, 0 where interpolated
    diagnostics : dict, JSON-serialisable fit figures
    """

    vertex_ids: np.ndarray
    mu: np.ndarray
    reflection: np.ndarray
    order: np.ndarray
    sigma: np.ndarray
    step: float
    measured: np.ndarray
    diagnostics: dict = field(default_factory=dict)
