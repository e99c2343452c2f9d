"""Instrument calibration as recorded in ``bundle.json`` and applied by the estimators.

Conventions (documented in docs/bundle.md):
- force/torque sensor: ``raw = gain * true + bias`` per channel (Fx, Fy, Fz in N; Tx, Ty, Tz
  in N·m), ``instruments.force_sensor.gain`` (6,) and ``.bias`` (6,), in the world frame;
- microphone: ``pressure_Pa = gain_pa_per_full_scale * sample`` with samples in [−1, 1].
"""
from __future__ import annotations

import numpy as np


def calibrate_force(raw: np.ndarray, manifest: dict) -> np.ndarray:
    """Raw force/torque samples (T, 6) → calibrated (T, 6) in N and N·m."""
    fs = manifest["instruments"]["force_sensor"]
    gain = np.asarray(fs["gain"], dtype=np.float64)
    bias = np.asarray(fs["bias"], dtype=np.float64)
    return (np.asarray(raw, dtype=np.float64) - bias) / gain


def calibrate_audio(samples: np.ndarray, manifest: dict) -> np.ndarray:
    """Raw microphone samples (T,) in [−1, 1] → sound pressure (T,) in Pa."""
    return np.asarray(samples, dtype=np.float64) * float(
        manifest["instruments"]["microphone"]["gain_pa_per_full_scale"])
