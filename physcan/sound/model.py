"""The modal sound model M = {f, d, A} (paper §7, Eq. 3).

The impulse response at sampled vertex k is
y_k(t) = Σ_n a_nk e^(−d_n t) sin(2π f_n t + φ_nk), with f in Hz, d in 1/s, a in
pascal at the microphone per newton-second of impulse (Pa/(N·s)) and φ in rad. The
paper's Eq. 3 has φ = 0 (real gains: ``phases`` None); a fit to real recordings keeps the
phase of each mode's complex residue a·e^{iφ} (φ in (−π/2, π/2], the sign in a), which
matches the recording's onset and decay far better (issue 12; benchmarks/sound_real).
Optionally a residual r_k(t) — band noise with a decaying envelope, what the modes leave out
of a strike — is rendered beside the modes (``residual.py``).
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
    phases : (N, K) float32 rad, or None for the real-gain model (φ = 0)
    residual_edges_hz, residual_rates, residual_envelopes : the optional residual (noise)
        model beside the modes (``residual.py``): band edges (B+1,) Hz, envelope decay rates
        (J,) 1/s and coefficients (B, J, K) Pa/(N·s), float32; all None without one
    """

    frequencies: np.ndarray
    decay_rates: np.ndarray
    gains: np.ndarray
    vertex_ids: np.ndarray
    sample_rate: float
    diagnostics: dict = field(default_factory=dict)
    phases: np.ndarray | None = None
    residual_edges_hz: np.ndarray | None = None
    residual_rates: np.ndarray | None = None
    residual_envelopes: np.ndarray | None = None

    def complex_gains(self) -> np.ndarray:
        """(N, K) complex128 residues a·e^{iφ} (real when ``phases`` is None), Pa/(N·s): what
        the resonator bank injects (``synth.py``: y = Im z, z ← p z + a e^{iφ} x)."""
        g = np.asarray(self.gains, dtype=np.float64)
        return g.astype(np.complex128) if self.phases is None else g * np.exp(1j * np.asarray(self.phases, np.float64))
