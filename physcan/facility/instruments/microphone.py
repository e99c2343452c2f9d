"""The measurement microphone and the room it hears (virtual facility, paper §7 "Measurement").

Sensor model: pressure (Pa) → sample = p / gain_pa_per_full_scale, clipped to [−1, 1] and
quantised to ``bits`` (16) bits, as a WAV file stores it. The room adds colored noise
(a 1/f^α spectrum above a low-frequency corner, α = 1: "pink") and mains hum at
``hum_hz`` (50 or 60 Hz) with decaying harmonics. Noise is independent per recording;
the background recording uses the same process.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Microphone:
    """sample_rate Hz; gain_pa_per_full_scale Pa; bits; noise_rms_pa: RMS of the room noise
    (colored part, Pa); hum_rms_pa: RMS of the hum (Pa); hum_hz; noise_alpha: spectral slope."""

    sample_rate: float = 44100.0
    gain_pa_per_full_scale: float = 1.0
    bits: int = 16
    noise_rms_pa: float = 1e-4
    hum_rms_pa: float = 3e-5
    hum_hz: float = 50.0
    noise_alpha: float = 1.0

    def calibration(self) -> dict:
        """The manifest ``instruments.microphone`` entry (JSON-serialisable)."""
        return {"sample_rate_hz": float(self.sample_rate),
                "gain_pa_per_full_scale": float(self.gain_pa_per_full_scale),
                "bits": int(self.bits), "model": "omnidirectional, 16-bit PCM",
                "room_noise": {"rms_pa": float(self.noise_rms_pa), "alpha": float(self.noise_alpha),
                               "hum_hz": float(self.hum_hz), "hum_rms_pa": float(self.hum_rms_pa)}}

    def room_noise(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n,) float64 Pa: colored noise plus mains hum with harmonics (random phases)."""
        fs = self.sample_rate
        spec = rng.normal(size=n // 2 + 1) + 1j * rng.normal(size=n // 2 + 1)
        f = np.fft.rfftfreq(n, 1.0 / fs)
        corner = 20.0
        spec *= 1.0 / np.maximum(f, corner) ** (self.noise_alpha / 2.0)
        spec[0] = 0.0
        x = np.fft.irfft(spec, n)
        x *= self.noise_rms_pa / max(np.sqrt(np.mean(x ** 2)), 1e-300)
        t = np.arange(n) / fs
        harm = np.arange(1, 8)
        amp = 1.0 / harm
        amp *= self.hum_rms_pa * np.sqrt(2.0) / np.sqrt(np.sum(amp ** 2))
        for h, a in zip(harm, amp):
            if h * self.hum_hz < fs / 2:
                x += a * np.sin(2 * np.pi * h * self.hum_hz * t + rng.uniform(0, 2 * np.pi))
        return x

    def record(self, pressure_pa: np.ndarray) -> np.ndarray:
        """Raw samples (T,) float64 in [−1, 1), clipped and quantised to ``bits`` bits as a PCM
        WAV stores them: sample = k / 2^(bits−1), k in [−2^(bits−1), 2^(bits−1) − 1] (so the
        bundle writes them losslessly as 16-bit PCM, not as 64-bit float)."""
        q = float(2 ** (self.bits - 1))
        x = np.asarray(pressure_pa, dtype=np.float64) / self.gain_pa_per_full_scale
        return np.clip(np.round(x * q), -q, q - 1) / q
