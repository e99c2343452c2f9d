"""The virtual pot case of the sound benchmark: scan once, fit with each method, grade vs FEM truth.

Truth modes "above the noise floor" are those whose matched-filter SNR (energy over noise
density, ``physcan.sound.gains.modal_snr``, with the nominal pulse and the bundle's own
background) is ≥ 20 dB at some pinged vertex — 5 dB above the fit's 15 dB acceptance.
Gains are graded per (mode, vertex) where that vertex's truth SNR is ≥ 20 dB.

Near-degenerate clusters. The axisymmetric pot has sin/cos mode pairs split only by the
mesh's asymmetry, some far closer than a linewidth (13,499.7 / 13,500.6 Hz: Δf = 0.05 d/π).
Within such a cluster the per-mode gains at one vertex are weakly identifiable (the two
damped exponentials are nearly collinear over the ~1/d they last, so noise in the
pair's summed response is amplified ~2d/Δω-fold into the split), while what is heard is
the summed response. The benchmark therefore reports both: the strict per-mode grading,
and a "clustered" grading in which truth modes closer than ``DEGENERATE_LW`` linewidths
(Δf < DEGENERATE_LW·d/π; the issue's resolution test is at one linewidth, 4× wider) are
graded as one summed impulse response per vertex (energy ratio in dB, plus its waveform
error), singletons as before; and the singletons alone (the modes outside every such
cluster), where the per-mode gain is identifiable.
"""
from __future__ import annotations

import time

import numpy as np

from physcan.bundle.calibration import calibrate_audio
from physcan.bundle.records import GeometryRecords, ScanBundle
from physcan.facility.instruments.pinger import acquire_pings
from physcan.plan.pings import plan_pings
from physcan.facility.objects.registry import get_object
from physcan.facility.truth.modal import true_modal_model
from physcan.scan import build_geometric_model
from physcan.sound.fit import _noise_psd_fn, fit_sound
from physcan.sound.gains import modal_snr
from physcan.sound.pulse import pulse_transfer

AUDIBLE_DB = 20.0
#: truth modes closer than this many linewidths (d/π) form a near-degenerate cluster
DEGENERATE_LW = 0.25


def pot_bundle(seed: int = 1):
    """(obj, mesh, plan, bundle) of a default pot sound scan (base mesh, 3 repeats, 40 dB)."""
    obj = get_object("pot")
    mesh = build_geometric_model(obj, levels=0)
    plan = plan_pings(mesh, seed=0)
    rec, ins = acquire_pings(obj, mesh, plan, seed=seed)
    geo = GeometryRecords(mesh.vertices.astype(np.float64), tuple(f.astype(np.int64) for f in mesh.level_faces),
                          mesh.source)
    bundle = ScanBundle(manifest={"object": {"name": "pot"}, "instruments": ins, "plan": {"sound": plan}},
                        geometry=geo, sound=rec)
    return obj, mesh, plan, bundle


def case_pot(pb, method) -> dict:
    obj, mesh, plan, bundle = pb
    t0 = time.perf_counter()
    model = fit_sound(bundle, mesh, method=method)
    dt = time.perf_counter() - t0
    truth = true_modal_model(obj, mesh, [int(v) for v in model.vertex_ids], f_max=plan["f_max"],
                             max_modes=plan["max_modes"], boundary=plan["boundary"])
    fs = bundle.sound.sample_rate
    pinger = bundle.manifest["instruments"]["pinger"]
    psd = _noise_psd_fn(calibrate_audio(bundle.sound.background, bundle.manifest), fs, plan["repeats"], 1e-300)
    f, d = truth.frequencies.astype(float), truth.decay_rates.astype(float)
    s = -d + 2j * np.pi * f
    c = truth.gains.astype(float).T * pulse_transfer(s, pinger["pulse_width_s"], pinger["impulse_n_s"])[None, :]
    snr = 10 * np.log10(np.maximum(modal_snr(c, s, psd), 1e-300))             # (K, N) dB
    audible = snr.max(axis=0) >= AUDIBLE_DB
    ff, fd = model.frequencies.astype(float), model.decay_rates.astype(float)
    m = -np.ones(len(f), dtype=int)
    used = set()
    for i in np.argsort(-snr.max(axis=0)):
        if not len(ff):
            break
        j = int(np.argmin(np.abs(ff - f[i])))
        if j not in used and abs(ff[j] / f[i] - 1) < 1e-3 and abs(fd[j] / d[i] - 1) < 0.2:
            m[i] = j
            used.add(j)
    errs, hi = [], []
    for i in np.flatnonzero((m >= 0) & audible):
        ok = snr[:, i] >= AUDIBLE_DB
        e = 20 * np.log10(np.abs(model.gains[m[i], ok].astype(float)) / np.abs(truth.gains[i, ok].astype(float)))
        errs.append(np.abs(e))
        if f[i] > 18000:
            hi.append(np.abs(e))
    e = np.concatenate(errs) if errs else np.zeros(0)
    eh = np.concatenate(hi) if hi else np.zeros(0)
    clus = _clustered_errors(f, d, truth.gains.astype(float), snr, audible, m, ff, fd, model.gains.astype(float),
                             bundle.sound.sample_rate, bundle.sound.pings[0].audio.shape[0])
    return {"audible": int(audible.sum()), "n_truth": int(len(f)),
            "recovered": int(np.sum((m >= 0) & audible)),
            "missed_hz": [float(x) for x in f[(m < 0) & audible]],
            "n_fit": int(len(ff)), "spurious": int(len(ff) - np.sum(m >= 0)),
            "gain_within_1db": float(np.mean(e <= 1.0)) if e.size else 0.0,
            "gain_db_median": float(np.median(e)) if e.size else float("nan"),
            "gain_db_p95": float(np.percentile(e, 95)) if e.size else float("nan"),
            "gain_db_max": float(e.max()) if e.size else float("nan"),
            "gain_db_median_above_18k": float(np.median(eh)) if eh.size else None,
            **clus, "time_s": dt}


def _clusters(f, d):
    """Lists of truth-mode indices (ascending f) whose neighbours are < DEGENERATE_LW linewidths apart."""
    order = np.argsort(f)
    groups = [[int(order[0])]] if len(f) else []
    for a, b in zip(order[:-1], order[1:]):
        if f[b] - f[a] < DEGENERATE_LW * 0.5 * (d[a] + d[b]) / np.pi:
            groups[-1].append(int(b))
        else:
            groups.append([int(b)])
    return groups


def _clustered_errors(f, d, G, snr, audible, m, ff, fd, Gf, fs, n_samples) -> dict:
    """Per-vertex gain errors (dB) with near-degenerate truth clusters graded as summed responses."""
    t = np.arange(n_samples) / fs
    errs, wave, multi, single = [], [], [], []
    matched = set(int(j) for j in m[m >= 0])
    for c in _clusters(f, d):
        c = [i for i in c if audible[i]]
        if not c:
            continue
        if len(c) == 1:
            i = c[0]
            if m[i] >= 0:
                ok = snr[:, i] >= AUDIBLE_DB
                errs.append(np.abs(20 * np.log10(np.abs(Gf[m[i], ok]) / np.abs(G[i, ok]))))
                single.append(errs[-1])
            continue
        lw = np.mean(d[c]) / np.pi
        fit = sorted({int(m[i]) for i in c if m[i] >= 0}
                     | {int(j) for j in np.flatnonzero(np.abs(ff - np.mean(f[c])) < 0.5 * lw) if j not in matched})
        ok = 10 * np.log10(np.sum(10 ** (snr[:, c] / 10), axis=1)) >= AUDIBLE_DB
        multi.append({"truth_hz": [float(f[i]) for i in c], "fit_hz": [float(ff[j]) for j in fit],
                      "separation_linewidths": float(np.ptp(f[c]) / lw)})
        if not fit or not ok.any():
            continue
        Et = np.exp(-np.outer(d[c], t)) * np.sin(2 * np.pi * np.outer(f[c], t))         # (n_c, T)
        Ef = np.exp(-np.outer(fd[fit], t)) * np.sin(2 * np.pi * np.outer(ff[fit], t))
        yt, yf = G[c][:, ok].T @ Et, Gf[fit][:, ok].T @ Ef                              # (K_ok, T)
        nt = np.linalg.norm(yt, axis=1)
        errs.append(np.abs(20 * np.log10(np.linalg.norm(yf, axis=1) / nt)))
        wave.append(np.linalg.norm(yf - yt, axis=1) / nt)
    e = np.concatenate(errs) if errs else np.zeros(0)
    w = np.concatenate(wave) if wave else np.zeros(0)
    es = np.concatenate(single) if single else np.zeros(0)
    return {"degenerate_lw": DEGENERATE_LW, "degenerate_clusters": multi,
            "singleton_gain_within_1db": float(np.mean(es <= 1.0)) if es.size else 0.0,
            "singleton_gain_db_p95": float(np.percentile(es, 95)) if es.size else float("nan"),
            "singleton_gain_db_max": float(es.max()) if es.size else float("nan"),
            "clustered_gain_within_1db": float(np.mean(e <= 1.0)) if e.size else 0.0,
            "clustered_gain_db_p95": float(np.percentile(e, 95)) if e.size else float("nan"),
            "clustered_gain_db_max": float(e.max()) if e.size else float("nan"),
            "clustered_waveform_rel_err_median": float(np.median(w)) if w.size else None,
            "clustered_waveform_rel_err_max": float(w.max()) if w.size else None}
