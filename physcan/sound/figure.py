"""The paper's Fig. 9/10 for a modal model: spectra with the selected peaks, and a measured
ping's spectrogram next to its resynthesis (matplotlib, Agg backend)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..bundle.calibration import calibrate_audio
from ..bundle.keys import pinger_trigger_sample
from .peaks import average_power_spectrum
from .synth import render_impact


def _save(fig, path: Path) -> Path:
    """Write ``fig`` to ``path`` (PNG) through a temporary file, close it, return the path."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)
    return path


def figure_sound(model, bundle, path) -> Path:
    """Write the figure to ``path`` (PNG) and return it; ``bundle`` may be None (model panels only)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    m = getattr(model, "sound", model)
    path = Path(path)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    fs = float(m.sample_rate)
    k = int(np.argmax(np.sum(m.gains.astype(np.float64) ** 2, axis=0))) if m.gains.size else 0
    synth = render_impact(m, int(m.vertex_ids[k]), duration_s=0.5, fs=fs) if len(m.frequencies) else np.zeros(256)
    if bundle is not None and bundle.sound is not None:
        man = bundle.manifest
        pings = [p for p in bundle.sound.pings if p.vertex == int(m.vertex_ids[k])] or list(bundle.sound.pings)
        recs = [calibrate_audio(p.audio, man) for p in bundle.sound.pings[:2]]
        for i, r in enumerate(recs):
            f, P = average_power_spectrum(r, fs)
            ax[0, 0].semilogy(f, P, lw=0.6, label=f"recording {i + 1}")
        f, Pa = average_power_spectrum(np.stack(recs), fs)
        _, Pb = average_power_spectrum(calibrate_audio(bundle.sound.background, man), fs)
        ax[0, 0].semilogy(f, Pa, "k", lw=1.0, label="average")
        ax[0, 0].semilogy(f, Pb, "0.6", lw=1.0, label="background noise")
        peak_p = np.interp(m.frequencies, f, Pa)
        ax[0, 0].plot(m.frequencies, peak_p, "rv", ms=5, label="selected modes")
        measured = calibrate_audio(pings[0].audio, man)
        ax[1, 0].specgram(measured, NFFT=1024, Fs=fs, noverlap=768, cmap="magma")
        ax[1, 0].set_title(f"measured ping, vertex {pings[0].vertex}")
    else:
        ax[1, 0].set_title("no recordings")
    ax[0, 0].set_xlabel("frequency (Hz)"); ax[0, 0].set_ylabel("PSD (Pa²/Hz)")
    ax[0, 0].legend(fontsize=7); ax[0, 0].set_title("power spectra (paper Fig. 10)")
    ax[1, 1].specgram(synth, NFFT=1024, Fs=fs, noverlap=768, cmap="magma")
    ax[1, 1].set_title(f"resynthesis, vertex {int(m.vertex_ids[k]) if len(m.vertex_ids) else '-'}")
    for a in (ax[1, 0], ax[1, 1]):
        a.set_xlabel("time (s)"); a.set_ylabel("frequency (Hz)")
    ax[0, 1].scatter(m.frequencies, m.decay_rates, s=10 + 40 * np.abs(m.gains).max(axis=1) /
                     max(np.abs(m.gains).max(), 1e-30) if m.gains.size else 10)
    ax[0, 1].set_yscale("log"); ax[0, 1].set_xlabel("frequency (Hz)"); ax[0, 1].set_ylabel("decay rate (1/s)")
    ax[0, 1].set_title(f"{len(m.frequencies)} modes (size ∝ max gain)")
    return _save(fig, path)


#: Mode counts of the budget curve (those ≤ the model's size, and the model's size)
BUDGET_COUNTS = (5, 10, 20, 30, 50, 70, 100, 150, 200)


def budget_curve(model, bundle, counts=BUDGET_COUNTS) -> dict:
    """LSD and EDC error (dB, ``metrics.py``) against the mode count for the model's first
    pinged vertex: the model's modes in the budget's order (``budget.select_for_resynthesis``
    on that vertex's recordings), the first n refitted jointly (complex amplitudes by least
    squares on the recording; n = all is the model's own poles). Returns {"n": [...],
    "lsd_db": [...], "edc_db": [...], "vertex": id}."""
    from .budget import select_for_resynthesis
    from .fit import ping_matrix
    from .gains import fit_amplitudes
    from .metrics import edc_error_db, lsd_db
    m = getattr(model, "sound", model)
    ids, Y, _ = ping_matrix(bundle)
    fs = float(bundle.sound.sample_rate)
    trig = pinger_trigger_sample(bundle.manifest, fs)
    row = int(np.flatnonzero(np.isin(ids, m.vertex_ids))[0]) if np.isin(ids, m.vertex_ids).any() else 0
    y = Y[row, trig:]
    t = np.arange(len(y)) / fs
    poles = -m.decay_rates.astype(np.float64) + 2j * np.pi * m.frequencies.astype(np.float64)
    order = select_for_resynthesis(y[None], t, poles, len(poles))
    ns = sorted({n for n in counts if n < len(order)} | {len(order)})
    out = {"n": ns, "lsd_db": [], "edc_db": [], "vertex": int(ids[row])}
    for n in ns:
        _, resid = fit_amplitudes(y[None], t, poles[order[:n]])
        out["lsd_db"].append(lsd_db(y, y - resid[0], fs))
        out["edc_db"].append(edc_error_db(y, y - resid[0]))
    return out


def figure_mode_budget(model, bundle, path) -> Path:
    """Write the LSD / EDC-error vs mode-count plot (``budget_curve``) to ``path`` (PNG)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    c = budget_curve(model, bundle)
    path = Path(path)
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    ax.plot(c["n"], c["lsd_db"], "o-", label="log-spectral distance")
    ax.plot(c["n"], c["edc_db"], "s-", label="energy-decay-curve error")
    ax.axhline(2.5, color="C0", ls=":", lw=0.8)
    ax.axhline(2.0, color="C1", ls=":", lw=0.8)
    ax.set_xlabel("modes kept (budget order, amplitudes refitted)")
    ax.set_ylabel("dB")
    ax.set_title(f"mode budget at vertex {c['vertex']} (goals dotted)")
    ax.legend(fontsize=8)
    return _save(fig, path)
