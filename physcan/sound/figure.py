"""The paper's Fig. 9/10 for a modal model: spectra with the selected peaks, and a measured
ping's spectrogram next to its resynthesis (matplotlib, Agg backend)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..bundle.calibration import calibrate_audio
from .peaks import average_power_spectrum
from .synth import render_impact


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
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)
    return path
