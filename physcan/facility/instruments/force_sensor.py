"""The 6-axis force/torque sensor shared by the contact probe and the rubbing probe.

Model: ``raw = gain * true + bias + noise``, sampled at ``rate_hz``; the calibration
(gain, bias) is written to the bundle manifest and undone by
``physcan.bundle.calibration.calibrate_force``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ForceSensor:
    """rate_hz: sample rate (Hz); noise_std: (6,) N and N·m, white noise per channel;
    gain (6,) and bias (6,) in raw units; the defaults resemble an ATI Nano17-class sensor."""

    rate_hz: float = 1000.0
    noise_std: tuple = (0.005, 0.005, 0.01, 2e-4, 2e-4, 2e-4)
    gain: tuple = (1.012, 0.991, 1.004, 0.998, 1.007, 0.995)
    bias: tuple = (0.031, -0.018, 0.052, 1.1e-3, -0.7e-3, 0.4e-3)

    def measure(self, true: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """True wrench samples (T, 6) in N, N·m → raw sensor samples (T, 6)."""
        true = np.asarray(true, dtype=np.float64)
        noise = rng.standard_normal(true.shape) * np.asarray(self.noise_std)
        return np.asarray(self.gain) * (true + noise) + np.asarray(self.bias)

    def calibration(self) -> dict:
        """The manifest entry ``instruments.force_sensor``."""
        return {"rate_hz": self.rate_hz, "gain": list(self.gain), "bias": list(self.bias),
                "noise_std": list(self.noise_std)}
