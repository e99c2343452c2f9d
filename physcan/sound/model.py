"""The modal sound model M = {f, d, A} (paper §7, Eq. 3).

The impulse response at sampled vertex k is
y_k(t) = Σ_n a_nk e^(−d_n t) sin(2π f_n t), with f in Hz, d in 1/s and a in
pascal at the microphone per newton-second of impulse (Pa/(N·s)).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class ModalModel:
    """Attributes
    ----------
    frequencies : (N,) float32, Hz
    decay_rates : (N,) float32, 1/s (positive)
    gains : (N, K) float32, Pa/(N·s): column k is the gain vector of ``vertex_ids[k]``
    vertex_ids : (K,) uint32, vertex ids in the MultiresMesh numbering
    sample_rate : float, Hz, the rate of the recordings the model was fitted to
    diagnostics : dict, JSON-serialisable fit figures (residuals, noise floor, method)
    """

    frequencies: np.ndarray
    decay_rates: np.ndarray
    gains: np.ndarray
    vertex_ids: np.ndarray
    sample_rate: float
    diagnostics: dict = field(default_factory=dict)
