"""The pinging solenoid (paper §7 "Measurement", Fig. 9): acquire impulse responses
(the plans: ``physcan.plan.pings``).

The robot pings every vertex of one mesh level ``repeats`` times. The solenoid's force is a
raised-cosine pulse (``physcan.sound.pulse``) of nominal width 0.1 ms and area 1 mN·s; each
strike differs slightly (width ±10 % uniform, area ±3 % normal). The true response is the
exact per-mode convolution of that pulse with the FEM truth modes
(``facility.truth.modal``), recorded by the ``Microphone`` with room noise and mains hum.
The recording is triggered with the solenoid: the pulse starts ``trigger_s`` after the
first sample (recorded in the manifest, as a real DAQ trigger would be).

SNR (dB) = 20 log10(RMS of the clean pings, averaged in power over all recordings /
RMS of the colored room noise); the hum is 10 dB below the colored noise. The microphone
gain is set so the loudest ping peaks near −6 dBFS.
"""
from __future__ import annotations

import numpy as np

from ...bundle.records import PingRecord, SoundRecords
from ...geometry.model import MultiresMesh
from ...plan.pings import PING_DEFAULTS
from ...sound.pulse import pulse_integral, pulse_transfer
from ..objects.virtual_object import VirtualObject
from ..truth.modal import true_modal_model
from .microphone import Microphone

def _clean_pings(truth, cols, widths, impulses, t):
    """(R, T) exact pulse responses, Pa: ping r at truth column cols[r]."""
    s = (-truth.decay_rates.astype(np.float64) + 2j * np.pi * truth.frequencies.astype(np.float64))
    G = truth.gains.astype(np.float64)
    E = np.exp(np.outer(s, np.where(t >= 0, t, 0.0)))                # (N, T)
    out = np.empty((len(cols), len(t)))
    for r, (k, w, J) in enumerate(zip(cols, widths, impulses)):
        coef = G[:, k] * pulse_transfer(s, w, J)
        out[r] = (coef @ E).imag
        during = (t >= 0) & (t < w)
        F = pulse_integral(s[:, None], w, J, t[None, during])
        out[r, during] = (G[:, k] @ (E[:, during] * F)).imag
        out[r, t < 0] = 0.0
    return out


def acquire_pings(obj: VirtualObject, mesh: MultiresMesh, plan: dict, *, seed: int,
                  progress=None) -> tuple[SoundRecords, dict]:
    """Execute a ping plan on the virtual object: raw recordings and instrument calibration.

    Returns
    -------
    (SoundRecords, {"microphone": {...}, "pinger": {...}}). Audio is raw samples in [−1, 1];
    ``PingRecord.impulse`` is the nominal pulse area (the per-strike value is unknown to the fit).

    Raises
    ------
    ValueError
        If the plan names unknown vertices; ``outcome.ModalityFailed`` (a ValueError) if the
        object has no modes below ``f_max``.
    """
    opts = {**PING_DEFAULTS, **plan}
    fs = float(opts["sample_rate"])
    verts = [int(v) for v in plan["vertices"]]
    if progress:
        progress(0.0, "sound: modal analysis of the truth")
    truth = true_modal_model(obj, mesh, verts, f_max=min(opts["f_max"], 0.45 * fs),
                             max_modes=opts["max_modes"], boundary=opts["boundary"], sample_rate=fs)
    if len(truth.frequencies) == 0:
        from physcan.facility.outcome import no_modes_error
        raise no_modes_error(obj, min(opts["f_max"], 0.45 * fs), opts["boundary"])
    rng = np.random.default_rng(seed)
    R = int(plan["repeats"])
    n_samp = int(round(opts["duration_s"] * fs))
    trig = int(round(opts["trigger_s"] * fs))
    t = (np.arange(n_samp) - trig) / fs
    cols = np.repeat(np.arange(len(verts)), R)
    w0, J0 = float(opts["pulse_width_s"]), float(opts["impulse_n_s"])
    widths = w0 * (1 + opts["width_jitter"] * rng.uniform(-1, 1, len(cols)))
    imps = J0 * (1 + opts["impulse_jitter"] * rng.normal(size=len(cols)))
    if progress:
        progress(0.3, f"sound: striking {len(verts)} vertices × {R}")
    clean = _clean_pings(truth, cols, widths, imps, t)
    sig_rms = float(np.sqrt(np.mean(clean ** 2)))
    noise_rms = sig_rms / 10 ** (opts["snr_db"] / 20.0)
    peak = float(np.abs(clean).max())
    mic = Microphone(sample_rate=fs, gain_pa_per_full_scale=2.0 * peak + 10 * noise_rms,
                     noise_rms_pa=noise_rms, hum_rms_pa=noise_rms / np.sqrt(10.0),
                     hum_hz=float(opts["hum_hz"]))
    pings = []
    for i, (k, y) in enumerate(zip(cols, clean)):
        raw = mic.record(y + mic.room_noise(n_samp, rng))
        pings.append(PingRecord(ping_id=i, vertex=verts[k], repeat=int(i % R), audio=raw, impulse=J0))
    background = mic.record(mic.room_noise(n_samp, rng))
    if progress:
        progress(1.0, "sound: recordings done")
    instruments = {"microphone": mic.calibration(),
                   "pinger": {"pulse_shape": "raised-cosine", "pulse_width_s": w0,
                              "impulse_n_s": J0, "trigger_s": trig / fs, "trigger_sample": trig,
                              "width_jitter": float(opts["width_jitter"]),
                              "impulse_jitter": float(opts["impulse_jitter"])}}
    return SoundRecords(sample_rate=fs, pings=tuple(pings), background=background), instruments


class VirtualPinger:
    """The facility's solenoid and microphone on ``obj`` as a :class:`physcan.rig.Pinger`:
    ``acquire(plan)`` runs :func:`acquire_pings` with this pinger's ``seed`` and ``progress``."""

    def __init__(self, obj: VirtualObject, mesh: MultiresMesh, *, seed: int, progress=None):
        self.obj, self.mesh, self.seed, self.progress = obj, mesh, int(seed), progress

    def acquire(self, plan: dict) -> tuple[SoundRecords, dict]:
        return acquire_pings(self.obj, self.mesh, plan, seed=self.seed, progress=self.progress)
