"""Estimate the modal sound model M = {f, d, A} from ping recordings (paper §7).

``fit_sound`` reads only the bundle: the calibrated recordings (Pa), the background
recording, the pinger's nominal pulse and trigger. The poles are estimated from the
repeat-averages per vertex (their poles are identical) by ``method``:
- ``"pencil"`` (default, see benchmarks/sound_fit): banded matrix pencil, poles shared by
  all vertices (``pencil.py``), then refined on the full-band signal by variable projection
  (Levenberg–Marquardt on the poles, gains eliminated by least squares: no filter leakage)
  and near-degenerate pairs split (``refine.py``);
- ``"paper"``: peak picking + Steiglitz–McBride trajectories, as in the paper (``paper.py``);
then the gains by linear least squares on those poles: from the individual strikes, each
corrected for its own pulse width estimated from the modal phases (``strikes.py``), or,
without a pulse model (imported taps), from every tap at its own length jointly, one
strength per tap (``taps.py``), or else from the averages (``gains.py``). The number of modes comes from the data (no mode above the floor: ``fit_sound`` raises):
only modes whose matched-filter SNR clears ``snr_min_db`` at some vertex are kept, and
poles at the background's spectral lines (mains hum) are dropped.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import welch

from ..bundle.calibration import calibrate_audio
from ..bundle.findings import raise_first_error, warnings_of
from ..bundle.keys import manifest_key, pinger_trigger_sample
from ..errors import BundleError
from .budget import DEFAULT_MAX_MODES, select_for_resynthesis, select_modes
from .gains import amplitudes_to_gains, amplitudes_to_residues, fit_amplitudes, modal_snr
from .model import ModalModel
from .paper import paper_poles
from .peaks import noise_lines
from .preconditions import check_sound, clip_end
from .pencil import pencil_poles
from .refine import refine_poles, split_poles
from .strikes import estimate_pulse_widths, strike_gains, strike_locking
from .taps import fit_tap_amplitudes

#: A mode must be locked to the strikes (``strikes.strike_locking``; hum gives ≈ 0.5)
LOCK_MIN = 0.8
METHODS = {"pencil": pencil_poles, "paper": paper_poles}
#: The joint refinement costs O(T N²) per step: above this many modes (real recordings with
#: hundreds of partials) the pencil's poles are kept as they are
REFINE_MAX_MODES = 160
#: ... and its cost is bounded to about this many T·(2N)² flops by refining on the first
#: T = REFINE_MAX_WORK / (2N)² samples only (≥ REFINE_MIN_SAMPLES): the early, loud part of
#: a ring-out fixes the poles; the gains are then fitted on every sample
REFINE_MAX_WORK = 1e8
REFINE_MIN_SAMPLES = 4096
#: ... and its iterations to REFINE_TOTAL_WORK / (T·(2N)²) within [REFINE_MIN_ITER, 30], and the
#: pair-splitting test to the SPLIT_MAX_CANDIDATES strongest candidates: a few seconds at most
REFINE_TOTAL_WORK = 1e9
REFINE_MIN_ITER = 5
SPLIT_MAX_CANDIDATES = 10
#: Refinement polishes poles to the noise; when the modes to be refined leave a residual this
#: many times the expected noise energy (a real recording: partials beyond the budget,
#: nonlinear onsets), polishing cannot help and is skipped
REFINE_MAX_MISFIT = 100.0
#: ... and stops once a step gains less than this fraction of one sample's noise variance
REFINE_COST_TOL = 0.01


def _noise_psd_fn(background, fs, repeats, floor):
    """Callable f → one-sided PSD (Pa²/Hz) of the noise left in a repeat-average."""
    if background is None or len(background) < 64 or not np.any(background):
        return lambda f: np.full(np.shape(f), floor)
    nper = min(len(background), int(round(0.1 * fs)))
    fw, Pw = welch(background, fs=fs, window="hann", nperseg=nper, noverlap=nper // 2)
    Pw = Pw / repeats
    return lambda f: np.maximum(np.interp(f, fw, Pw), floor)


def fit_recordings(Y: np.ndarray, fs: float, *, trigger_index: int = 0, background=None,
                   repeats: int = 1, pulse_width_s: float | None = None, impulse_n_s: float = 1.0,
                   width_jitter: float = 0.0, method: str = "pencil", f_range=(20.0, 20000.0),
                   snr_min_db: float = 15.0, strikes=None, strike_groups=None, refine: bool | None = None,
                   first_sample: int = 0, max_modes: int | None = None, taps=None, tap_rows=None,
                   free_strength: bool = True, progress=None) -> dict:
    """Fit Eq. 3 to recordings Y (K, T) in Pa (row k: the mean of ``repeats`` pings at vertex k).

    Parameters
    ----------
    fs : Hz; trigger_index : sample at which the pulse starts
    background : (T_b,) Pa noise recording or None (noise-free data)
    pulse_width_s, impulse_n_s : the nominal pulse (None: ideal impulse) and its area, N·s
    strikes, strike_groups : optional (R, T) Pa individual strikes and (R,) int, the row of Y
        each belongs to; with a nominal pulse width, each strike's width is estimated from
        its modal phases and the gains are fitted to the strikes (``strikes.py``)
    method : "pencil" | "paper", or a pole estimator with the signature of
        ``pencil.pencil_poles`` (used by benchmarks/sound_fit for harminv); f_range : (lo, hi) Hz; snr_min_db : mode acceptance
    refine : refine the accepted poles on the full-band signal by variable projection and
        split near-degenerate pairs (``refine.py``); None (default): only for "pencil"
    max_modes : a mode budget: keep at most this many modes, chosen for the resynthesis
        error they remove across the vertices (``budget.select_modes``); None: no budget
    taps, tap_rows : optional individual taps (each (T_r,) Pa at its own length, sample 0 at
        sample 0 of Y) and (R,) int, the row of Y each belongs to: without a pulse model the
        gains are then fitted to the taps jointly (``taps.py``: shared residues per vertex,
        one strength per tap if ``free_strength``), not to the averages Y (which still give
        the poles)
    first_sample : samples before it are left out of the fit (the clipped head of a
        recording, ``preconditions.clip_end``); the model's t = 0 stays at ``trigger_index``

    Returns
    -------
    dict with frequencies (N,) Hz, decay_rates (N,) 1/s, gains (N, K) Pa/(N·s), float64,
    phases (N, K) rad of the complex residues (None on the per-strike path, whose pulse
    model already accounts for the phase), and diagnostics (JSON-serialisable).

    Raises
    ------
    ValueError
        On an unknown method, f_range outside (0, fs/2), or too few samples after the pulse.
    """
    if not callable(method) and method not in METHODS:
        raise ValueError(f"method={method!r}; allowed: {', '.join(sorted(METHODS))} or a callable "
                         "with the signature of pencil_poles")
    estimate = method if callable(method) else METHODS[method]
    f_range = (float(f_range[0]), float(min(f_range[1], 0.49 * fs)))
    if not 0 < f_range[0] < f_range[1]:
        raise ValueError(f"f_range={f_range!r} Hz; need 0 < lo < hi < fs/2 = {fs / 2}")
    Y = np.atleast_2d(np.asarray(Y, dtype=np.float64))
    skip = 0 if not pulse_width_s else int(np.ceil(pulse_width_s * (1 + width_jitter) * fs)) + 1
    start = max(int(trigger_index) + skip, int(first_sample))
    if Y.shape[1] - start < 256:
        raise ValueError(f"recordings have {Y.shape[1]} samples; need ≥ 256 after the pulse "
                         f"(trigger at sample {trigger_index})")
    Yv = Y[:, start:]
    t = (np.arange(Yv.shape[1]) + start - trigger_index) / fs
    sig_floor = 1e-10 * float(np.max(np.mean(np.abs(np.fft.rfft(Yv, axis=1)) ** 2, axis=0)) * 2 / (fs * Yv.shape[1]))
    noise_psd = _noise_psd_fn(background, fs, repeats, max(sig_floor, 1e-300))
    lines, line_res = noise_lines(background, fs) if background is not None else (np.zeros(0), 0.0)
    poles, diag = estimate(Yv, fs, noise_psd, f_range=f_range, progress=progress)
    if lines.size and poles.size:
        near = np.min(np.abs(poles.imag[:, None] / (2 * np.pi) - lines[None, :]), axis=1) < max(2.0, line_res)
        poles = poles[~near]
    c, _ = fit_amplitudes(Yv, t, poles, lines)
    # misfit of the modes to be refined, in units of the noise energy expected in Yv
    noise_energy = max(Yv.size * float(np.mean(noise_psd(np.linspace(0, fs / 2, 257)))) * fs / 2, 1e-300)
    misfit = 0.0
    snr = modal_snr(c, poles, noise_psd, duration_s=Yv.shape[1] / fs)
    keep = np.max(snr, axis=0, initial=0.0) >= 10 ** (snr_min_db / 10) if poles.size else np.zeros(0, bool)
    poles = poles[keep]
    if max_modes is not None and len(poles) > max_modes:
        diag = {**diag, "budget": {"max_modes": int(max_modes), "candidates": int(len(poles))}}
        poles = poles[select_for_resynthesis(Yv, t, poles, max_modes)]
        misfit = select_modes(Yv, t, poles, len(poles), with_residual=True)[1] / noise_energy
    elif poles.size:                                           # the kept modes' misfit, cheaply
        misfit = select_modes(Yv, t, poles, len(poles), with_residual=True)[1] / noise_energy
    do_refine = (method == "pencil" if refine is None else refine) and poles.size
    if do_refine and len(poles) > REFINE_MAX_MODES:
        diag = {**diag, "refine_skipped": f"{len(poles)} modes > REFINE_MAX_MODES={REFINE_MAX_MODES}"}
    elif do_refine and misfit > REFINE_MAX_MISFIT:
        diag = {**diag, "refine_skipped": f"misfit {misfit:.3g}× the noise > REFINE_MAX_MISFIT={REFINE_MAX_MISFIT:g}: "
                                          "the model, not the poles' precision, limits the fit"}
    elif do_refine:
        Tr = min(Yv.shape[1], max(REFINE_MIN_SAMPLES, int(REFINE_MAX_WORK / (2 * len(poles)) ** 2)))
        it = int(np.clip(REFINE_TOTAL_WORK / (Tr * (2 * len(poles)) ** 2), REFINE_MIN_ITER, 30))
        # a noise floor that is only 1e-10 of the signal (no background: clean data) sets no tolerance
        tol = REFINE_COST_TOL * noise_energy / Yv.size if background is not None else 0.0
        poles, rdiag = refine_poles(Yv[:, :Tr], t[:Tr], poles, lines, f_range=f_range, max_iter=it, cost_tol=tol)
        poles, sdiag = split_poles(Yv[:, :Tr], t[:Tr], poles, lambda f: noise_psd(f) * fs / 2, lines, f_range=f_range,
                                   max_iter=it, max_candidates=SPLIT_MAX_CANDIDATES, cost_tol=tol)
        rdiag.update(refine_samples=int(Tr), refine_max_iter=it)
        if sdiag["split_kept_hz"]:
            c, _ = fit_amplitudes(Yv, t, poles, lines)
            snr = modal_snr(c, poles, noise_psd, duration_s=Yv.shape[1] / fs)
            poles = poles[np.max(snr, axis=0) >= 10 ** (snr_min_db / 10)]
            if max_modes is not None and len(poles) > max_modes:
                poles = poles[select_for_resynthesis(Yv, t, poles, max_modes)]
        diag = {**diag, **rdiag, **sdiag}
    c, resid = fit_amplitudes(Yv, t, poles, lines)
    extra, phases = {}, None
    if strikes is not None and pulse_width_s and poles.size:
        cs, _ = fit_amplitudes(np.atleast_2d(np.asarray(strikes, dtype=np.float64))[:, start:], t, poles, lines)
        widths, edge = estimate_pulse_widths(cs, poles, pulse_width_s, width_jitter, noise_psd)
        locked = strike_locking(cs, poles, widths) >= LOCK_MIN
        if not locked.all():                     # e.g. hum too weak to show in the background
            extra["unlocked_poles_dropped_hz"] = [float(x) for x in poles.imag[~locked] / (2 * np.pi)]
            lines = np.concatenate([lines, poles.imag[~locked] / (2 * np.pi)])   # kept as nuisance lines
            poles = poles[locked]
            cs, _ = fit_amplitudes(np.atleast_2d(np.asarray(strikes, dtype=np.float64))[:, start:], t, poles, lines)
            widths, edge = estimate_pulse_widths(cs, poles, pulse_width_s, width_jitter, noise_psd)
        A = strike_gains(cs, poles, widths, np.asarray(strike_groups, dtype=np.int64), Y.shape[0], impulse_n_s)
        extra.update({"pulse_width": "per strike, from modal phases",
                 "pulse_width_rel_mean": float(np.mean(widths) / pulse_width_s),
                 "pulse_width_rel_std": float(np.std(widths) / pulse_width_s), "pulse_width_fallbacks": int(edge.sum())})
    else:
        if taps is not None and poles.size:
            c, alpha = fit_tap_amplitudes([np.asarray(x, dtype=np.float64)[start:] for x in taps], tap_rows,
                                          Y.shape[0], float(t[0]), fs, poles, lines, free_strength=free_strength)
            extra.update({"gains_from": "taps fitted jointly", "tap_strengths": [float(a) for a in alpha]})
        A, phases = amplitudes_to_residues(c, poles, pulse_width_s, impulse_n_s)
    band = np.linspace(f_range[0], f_range[1], 64)
    extra["noise_floor_pa2_per_hz_median"] = float(np.median(noise_psd(band)))
    extra["misfit_to_noise"] = misfit
    extra["max_candidate_snr_db"] = float(10 * np.log10(max(float(np.max(snr, initial=0.0)), 1e-300)))
    rel = float(np.linalg.norm(resid) / max(np.linalg.norm(Yv), 1e-300))
    diag = {**diag, "method": getattr(method, "__name__", method), "n_modes": int(len(poles)), "relative_residual": rel,
            "noise_lines_hz": [float(x) for x in lines], "snr_min_db": float(snr_min_db), **extra}
    return {"frequencies": poles.imag / (2 * np.pi), "decay_rates": -poles.real, "gains": A,
            "phases": phases, "diagnostics": diag}


def ping_matrix(bundle, *, skip_holdout: bool = True, with_strikes: bool = False):
    """Calibrated per-vertex mean recordings: (vertex ids (K,), Y (K, T) Pa, repeats (K,)),
    and with ``with_strikes`` also every strike (R, T) Pa and its row in Y (R,)."""
    snd = bundle.sound
    if snd is None:
        raise BundleError("bundle.json", "sound", None, "a bundle with ping recordings")
    man = bundle.manifest
    mic_rate = manifest_key(man, "instruments.microphone.sample_rate_hz", snd.sample_rate)
    if manifest_key(man, "instruments.microphone") is None:
        raise BundleError("bundle.json", "instruments.microphone", None, "microphone calibration")
    if abs(float(mic_rate) - float(snd.sample_rate)) > 1e-6:
        raise BundleError("bundle.json", "instruments.microphone.sample_rate_hz", mic_rate,
                          f"the recordings' rate {snd.sample_rate} Hz")
    hold = set(manifest_key(man, "plan.sound.holdout")) if skip_holdout else set()
    groups: dict = {}
    for p in snd.pings:
        a = np.asarray(p.audio, dtype=np.float64)
        if a.ndim != 1 or a.size == 0:
            raise BundleError(f"ping {p.ping_id}", "audio", f"shape {a.shape}", "a non-empty mono recording")
        if p.vertex in hold:
            continue
        groups.setdefault(int(p.vertex), []).append(calibrate_audio(a, man))
    if not groups:
        raise BundleError("bundle.json", "sound.pings", 0, "at least one ping outside the holdout")
    T = min(min(len(x) for x in g) for g in groups.values())
    ids = np.array(sorted(groups), dtype=np.int64)
    Y = np.stack([np.mean([x[:T] for x in groups[v]], axis=0) for v in ids])
    reps = np.array([len(groups[v]) for v in ids])
    if not with_strikes:
        return ids, Y, reps
    strikes = np.stack([x[:T] for v in ids for x in groups[v]])
    rows = np.repeat(np.arange(len(ids)), reps)
    return ids, Y, reps, strikes, rows


def tap_recordings(bundle, ids) -> tuple[list, np.ndarray]:
    """Every calibrated non-holdout ping at its own length (list of (T_r,) Pa) and its row
    in ``ids`` (R,) — the vertex ids of ``ping_matrix``."""
    row = {int(v): i for i, v in enumerate(ids)}
    pings = [p for p in bundle.sound.pings if int(p.vertex) in row]
    return ([calibrate_audio(np.asarray(p.audio, dtype=np.float64), bundle.manifest) for p in pings],
            np.array([row[int(p.vertex)] for p in pings], dtype=np.int64))


def fit_sound(bundle, mesh, *, method: str = "pencil", progress=None, snr_min_db: float = 15.0,
              f_range=(20.0, 20000.0), max_modes: int | None = DEFAULT_MAX_MODES,
              gains: str = "complex", residual: bool = True) -> ModalModel:
    """The modal model of the pinged vertices from a scan bundle (never reads the truth).

    ``max_modes`` is the mode budget (``budget.py``; default ``DEFAULT_MAX_MODES`` = 100, so
    a tap model stays compact; None: every mode above the noise). ``gains``: "complex"
    (default) stores each mode's phase per vertex with its amplitude (``model.py``);
    "real" is the paper's Eq. 3 (zero-phase sines). ``residual``: also fit the residual
    (noise) model of what the modes leave out of each recording (``with_residual``).

    Raises
    ------
    BundleError
        The first error of ``preconditions.check_sound`` (no sound, no microphone
        calibration, a mismatched sample rate, empty recordings, a recording clipped beyond
        use); its warnings (e.g. a clipped head, masked out) go to ``diagnostics["warnings"]``.
    ValueError
        On an unknown method, a ping at a vertex outside ``mesh``, or when no mode stands
        above the noise floor (e.g. the heavily damped tiger, Q ≈ 2 at 20–100 Hz under 1/f
        room noise): the message names the strongest candidate's SNR and the noise floor.
        A zero-mode model would be silent, so none is returned.
    """
    if gains not in ("complex", "real"):
        raise ValueError(f"gains={gains!r}; allowed: 'complex' (amplitude and phase) or 'real' (Eq. 3)")
    findings = check_sound(bundle)
    raise_first_error(findings)
    ids, Y, reps, strikes, rows = ping_matrix(bundle, with_strikes=True)
    if mesh is not None and ids.max() >= len(mesh.vertices):
        raise ValueError(f"ping at vertex {ids.max()} but the mesh has {len(mesh.vertices)} vertices")
    fs = float(bundle.sound.sample_rate)
    man = bundle.manifest
    trig = pinger_trigger_sample(man, fs)
    bg = calibrate_audio(bundle.sound.background, bundle.manifest) if bundle.sound.background is not None \
        and len(bundle.sound.background) else None
    J = float(manifest_key(man, "instruments.pinger.impulse_n_s", bundle.sound.pings[0].impulse))
    taps, tap_rows = tap_recordings(bundle, ids)
    res = fit_recordings(Y, fs, trigger_index=trig, background=bg, repeats=int(np.min(reps)),
                         pulse_width_s=manifest_key(man, "instruments.pinger.pulse_width_s"), impulse_n_s=J,
                         width_jitter=float(manifest_key(man, "instruments.pinger.width_jitter")), method=method,
                         f_range=f_range, snr_min_db=snr_min_db, strikes=strikes, strike_groups=rows,
                         first_sample=clip_end(p.audio for p in bundle.sound.pings), max_modes=max_modes,
                         taps=taps, tap_rows=tap_rows,
                         free_strength=not manifest_key(man, "instruments.pinger.impulse_known"),
                         progress=progress)
    res["diagnostics"]["warnings"] = [f.message() for f in warnings_of(findings)]
    if len(res["frequencies"]) == 0:
        dg = res["diagnostics"]
        raise ValueError(
            f"no vibration mode stands above the noise floor: the strongest candidate has a matched-filter "
            f"SNR of {dg['max_candidate_snr_db']:.1f} dB < snr_min_db={snr_min_db} dB (background noise "
            f"density, median over {f_range[0]:g}–{f_range[1]:g} Hz: {dg['noise_floor_pa2_per_hz_median']:.3g} "
            "Pa²/Hz); a model with zero modes would be silent. The object is too heavily damped or too quiet "
            "to scan for sound (e.g. a soft toy): leave 'sound' out, or ping harder / record in a quieter room")
    model = ModalModel(frequencies=res["frequencies"].astype(np.float32),
                       decay_rates=res["decay_rates"].astype(np.float32),
                       gains=res["gains"].astype(np.float32), vertex_ids=ids.astype(np.uint32),
                       sample_rate=fs, diagnostics=res["diagnostics"],
                       phases=None if gains == "real" or res["phases"] is None else res["phases"].astype(np.float32))
    if not residual:
        return model
    return with_residual(model, Y[:, trig:], bg, J, clipped=max(clip_end(p.audio for p in bundle.sound.pings) - trig, 0),
                         contact_time_s=manifest_key(man, "instruments.pinger.pulse_width_s"))


def with_residual(model: ModalModel, recordings: np.ndarray, background, impulse_n_s: float, *,
                  clipped: int = 0, contact_time_s: float | None = None) -> ModalModel:
    """``model`` with a residual (noise) model (``residual.py``) fitted to what its own
    rendering leaves of ``recordings`` (K, T) Pa (row k at ``model.vertex_ids[k]``, t = 0 at
    the trigger, struck with ``impulse_n_s`` N·s over ``contact_time_s`` s, None: an ideal
    impulse); the first ``clipped`` samples (a clipped head, masked out of the fit) are left
    out of the residual too. When nothing is left above the noise (e.g. the facility's
    pings: modes plus room noise) the model is returned without a residual."""
    from dataclasses import replace

    from .residual import fit_residual
    from .synth import render_impact
    Y = np.atleast_2d(np.asarray(recordings, dtype=np.float64))
    fs = float(model.sample_rate)
    M = np.stack([render_impact(model, int(v), impulse_n_s=impulse_n_s, duration_s=Y.shape[1] / fs, fs=fs,
                                contact_time_s=contact_time_s, residual=False)[:Y.shape[1]]
                  for v in model.vertex_ids]).astype(np.float64)
    Y = Y.copy()
    Y[:, :clipped] = M[:, :clipped]
    res = fit_residual(Y, M, fs, background, impulse_n_s)
    return replace(model, **res) if np.any(res["residual_envelopes"]) else model
