"""Rendering for validation (paper §2, §7): predict held-out pings from the model alone.

For each held-out vertex (``plan.sound.holdout``) the gains are taken from the nearest
sampled vertex (positions from the bundle's geometry), the ping is resynthesised with the
pinger's nominal pulse, and compared with the measured (repeat-averaged) recording:
- ``log_spectral_distance_db``: RMS over 20 ms-Welch bins where the measurement is 10 dB
  above the background, of 10·log10(P_pred / P_meas);
- ``mode_level_error_db``: per mode above the noise, 20·log10(|a_pred| / |a_meas|), with
  a_meas from a least-squares fit of the measured ping on the model's poles.
"""
from __future__ import annotations

import numpy as np

from ..bundle.calibration import calibrate_audio
from ..bundle.keys import manifest_key, pinger_trigger_sample
from .fit import _noise_psd_fn
from .gains import amplitudes_to_gains, fit_amplitudes, modal_snr
from .peaks import average_power_spectrum
from .pulse import pulse_response


def _modal(model):
    return getattr(model, "sound", model)


def validate_sound(model, bundle) -> dict:
    """Held-out prediction errors (JSON-serialisable dict); model: BehaviorModel or ModalModel."""
    m = _modal(model)
    man = bundle.manifest
    hold = sorted(set(manifest_key(man, "plan.sound.holdout")))
    fs = float(bundle.sound.sample_rate)
    trig = pinger_trigger_sample(man, fs)
    w = manifest_key(man, "instruments.pinger.pulse_width_s")
    J = float(manifest_key(man, "instruments.pinger.impulse_n_s", bundle.sound.pings[0].impulse))
    skip = trig + (int(np.ceil(w * 1.1 * fs)) + 1 if w else 0)
    if not hold or m is None or len(m.frequencies) == 0:
        return {"n_holdout": len(hold), "log_spectral_distance_db": None, "mode_level_error_db": None}
    pos = np.asarray(bundle.geometry.level_vertices, dtype=np.float64) if bundle.geometry is not None else None
    ids = np.asarray(m.vertex_ids, dtype=np.int64)
    poles = -m.decay_rates.astype(np.float64) + 2j * np.pi * m.frequencies.astype(np.float64)
    bg = calibrate_audio(bundle.sound.background, man)
    lsd, lvl, per_vertex = [], [], []
    for v in hold:
        recs = [calibrate_audio(p.audio, man) for p in bundle.sound.pings if p.vertex == v]
        if not recs:
            continue
        T = min(len(r) for r in recs)
        y = np.mean([r[:T] for r in recs], axis=0)
        near = int(np.argmin(np.linalg.norm(pos[ids] - pos[v], axis=1))) if pos is not None else 0
        g = m.gains[:, near].astype(np.float64)
        t = (np.arange(T) - trig) / fs
        pred = pulse_response(poles, g, t, w, J)
        f, Pm = average_power_spectrum(y[skip:], fs)
        _, Pp = average_power_spectrum(pred[skip:], fs)
        psd = _noise_psd_fn(bg, fs, len(recs), 1e-300)
        ok = Pm > 10 * psd(f)
        d_lsd = float(np.sqrt(np.mean((10 * np.log10(np.maximum(Pp[ok], 1e-300) / Pm[ok])) ** 2))) if ok.any() else None
        tt = t[skip:]
        c, _ = fit_amplitudes(y[None, skip:], tt, poles)
        a_meas = amplitudes_to_gains(c, poles, w, J)[:, 0]
        above = modal_snr(c, poles, psd)[0] > 30
        err = 20 * np.log10(np.maximum(np.abs(g[above]), 1e-300) / np.maximum(np.abs(a_meas[above]), 1e-300))
        lsd.append(d_lsd)
        lvl.extend(err.tolist())
        per_vertex.append({"vertex": int(v), "nearest_sampled": int(ids[near]), "lsd_db": d_lsd,
                           "median_abs_mode_level_error_db": float(np.median(np.abs(err))) if err.size else None})
    vals = [x for x in lsd if x is not None]
    lvl = np.abs(np.array(lvl))
    return {"n_holdout": len(hold), "interpolation": "nearest sampled vertex",
            "log_spectral_distance_db": float(np.mean(vals)) if vals else None,
            "mode_level_error_db": {"median": float(np.median(lvl)), "p90": float(np.percentile(lvl, 90))}
            if lvl.size else None,
            "per_vertex": per_vertex}
