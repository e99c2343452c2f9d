"""Build a scan bundle from a user's own tap recordings (a pen, a phone and a mesh; paper §7).

Input: a triangle mesh file (PLY/OBJ/STL/glTF, in metres; it becomes the bundle's single
geometry level, source ``"user-mesh"``), one audio file per tap with the vertex id or the
3-D point (m) tapped, and optionally a recording of the room's background noise. Audio is
read by libsndfile (``bundle/wav.py``): WAV PCM 16/24/32-bit, float 32/64, extensible,
FLAC, OGG; several channels are averaged to mono; every file shares one sample rate. The
precision is kept: a 24-bit or float tap is stored 24-bit or float in the bundle.

Each tap becomes a ``PingRecord`` at its vertex (a point is snapped to the nearest mesh
vertex); any number of taps per vertex, each kept at its own length. Where the model's
t = 0 lies is set by ``t0``:
- ``"onset"`` (a tap by hand): the onset is the first sample above ``ONSET_FRACTION`` of
  the tap's peak; the cut starts ``PRE_ROLL_S`` before it and t = 0 (the pinger's trigger)
  is ``contact_s`` after it, past the pen's contact transient. Repeats at one vertex are
  aligned to the first to a fraction of a sample (cross-correlation peak, parabola, FFT
  delay; to a whole sample if the tap clipped, so the rail stays visible), since
  ``fit_sound`` averages them and a one-sample misalignment would cancel modes above fs/4.
- ``"start"`` (an impulse response, e.g. a deconvolved measurement): t = 0 is the file's
  first sample; nothing is cut or shifted.

Without a background file the noise is taken from the taps themselves (``tap_noise.py``:
the samples before each onset, or a noise with the spectrum of the taps' tails).

Clipping follows the one rule of ``physcan.sound.preconditions`` (the fit masks the clipped
head out and warns; a tap with too little left is refused here, as the fit would).

Gains. A phone tap's force is unknown. With ``impulse_n_s=None`` every tap is recorded with
an impulse of 1 N·s, so the fitted gains are *relative*: Pa per unit tap strength, right in
their ratios between vertices and modes (if the user taps equally hard) but with an
arbitrary overall scale; with a known impulse (e.g. a calibrated hammer) they are
Pa/(N·s). ``gain_pa_per_full_scale`` (Pa at digital full scale) is the microphone
calibration; 1.0 means "uncalibrated: pressures in full-scale units".
"""
from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

from physcan.bundle import layout
from physcan.bundle.tap_noise import noise_from_taps
from physcan.bundle.records import GeometryRecords, PingRecord, ScanBundle, SoundRecords
from physcan.bundle.wav import read_audio, to_precision
from physcan.bundle.write import write_bundle
from physcan.errors import BundleError
from physcan.sound.preconditions import clip_extent, clip_finding

ONSET_FRACTION = 0.1
PRE_ROLL_S = 0.002
#: A tapped point farther than this fraction of the mesh's bounding-box diagonal is rejected.
MAX_POINT_DISTANCE = 0.05
T0_MODES = ("onset", "start")
_BITS = {"16": 16, "24": 24, "32": 32, "32f": 32, "64f": 64}


def read_tap_wav(path) -> tuple[np.ndarray, int, str]:
    """A user's audio file → (mono samples (T,) float64 full-scale units, sample rate Hz,
    precision "16" | "24" | "32" | "32f" | "64f").

    Raises
    ------
    BundleError
        Missing, truncated or unreadable file, an unsupported encoding, no samples, or
        float samples beyond full scale (the bundle stores [−1, 1]).
    """
    a = read_audio(path)
    x = a.samples.mean(axis=1)
    peak = float(np.max(np.abs(x)))
    if peak > 1.0:
        raise BundleError(str(path), "peak", peak, "|sample| ≤ 1 (full scale)",
                          "a float export above 0 dBFS: normalise it in the editor (tap gains are "
                          "relative unless --impulse is given) and pass the factor to --mic-gain")
    prec = a.precision if a.samples.shape[1] == 1 or a.precision.endswith("f") else "24"
    return x, a.sample_rate, prec


def load_user_mesh(mesh_path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (V, 3) float64 m and faces (F, 3) int64 of a mesh file, numbered as in the file."""
    import trimesh
    p = Path(mesh_path)
    if not p.is_file():
        raise BundleError(str(p), "(file)", "missing", "an existing mesh file (PLY/OBJ/STL/glTF)")
    try:
        m = trimesh.load(str(p), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise BundleError(str(p), "(format)", str(exc), "a triangle mesh (PLY/OBJ/STL/glTF)") from None
    v, f = np.asarray(m.vertices, np.float64), np.asarray(m.faces, np.int64)
    if len(f) == 0:
        raise BundleError(str(p), "faces", 0, "a triangle mesh with at least one face")
    unused = np.setdiff1d(np.arange(len(v)), f.ravel())
    if unused.size:
        raise BundleError(str(p), "vertices", f"{unused.size} unused (first {int(unused[0])})",
                          "every vertex used by a face", "remove unreferenced vertices before marking taps")
    return v, f


def snap_tap(v: np.ndarray, f: np.ndarray, where, label: str) -> tuple[int, float]:
    """(vertex id, snap distance m) of a tap given as a vertex id or a point (3,) m."""
    if np.ndim(where) == 0:
        if int(where) != where or not 0 <= int(where) < len(v):
            raise BundleError(label, "vertex", where, f"a vertex id in 0…{len(v) - 1}")
        return int(where), 0.0
    import trimesh
    p = np.asarray(where, np.float64).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise BundleError(label, "point", where, "a vertex id or a point (x, y, z) in m")
    tm = trimesh.Trimesh(v, f, process=False)
    _, dist, _ = trimesh.proximity.closest_point(tm, p[None])
    diag = float(np.linalg.norm(np.ptp(v, axis=0)))
    if dist[0] > MAX_POINT_DISTANCE * diag:
        raise BundleError(label, "point", p.tolist(), f"within {MAX_POINT_DISTANCE * diag:.4g} m of the mesh "
                          f"(it is {dist[0]:.4g} m away)", "points are in metres, in the mesh's frame")
    k = int(np.argmin(np.linalg.norm(v - p, axis=1)))
    return k, float(np.linalg.norm(v[k] - p))


def _onset(x: np.ndarray) -> int:
    a = np.abs(x)
    return int(np.flatnonzero(a >= ONSET_FRACTION * a.max())[0])


def _fractional_lag(ref: np.ndarray, x: np.ndarray) -> float:
    """Delay (samples) of x relative to ref, by circular cross-correlation + parabola."""
    n = 1 << int(np.ceil(np.log2(2 * max(len(ref), len(x)))))
    c = np.fft.irfft(np.fft.rfft(x, n) * np.conj(np.fft.rfft(ref, n)), n)
    k = int(np.argmax(c))
    y0, y1, y2 = c[k - 1], c[k], c[(k + 1) % n]
    den = y0 - 2 * y1 + y2
    d = k + (0.5 * (y0 - y2) / den if den < 0 else 0.0)
    return d - n if d > n / 2 else d


def _shift(x: np.ndarray, delay: float, whole: bool = False) -> np.ndarray:
    """x delayed by ``delay`` samples (FFT, zero-padded against wrap-around); ``whole``:
    by the nearest whole number of samples, so values at the rail stay at the rail."""
    if whole:
        k = int(round(delay))
        return np.concatenate([np.zeros(k), x[:len(x) - k]]) if k >= 0 else np.concatenate([x[-k:], np.zeros(-k)])
    n = 1 << int(np.ceil(np.log2(2 * len(x))))
    w = np.fft.rfftfreq(n) * 2 * np.pi
    return np.fft.irfft(np.fft.rfft(x, n) * np.exp(-1j * w * delay), n)[:len(x)]


def cut_taps(audio: list, vertices: list, fs: int, *, t0: str = "onset", contact_s: float = 0.001,
             duration_s: float | None = None) -> tuple[list, int, list]:
    """Cut and align taps (module docstring): (cuts, trigger sample within every cut, noise
    segments (the samples before each cut, for a background made from the taps))."""
    if t0 not in T0_MODES:
        raise BundleError("t0", "t0", t0, " or ".join(T0_MODES),
                          "'start' for impulse responses that begin at t = 0, 'onset' for taps")
    Ld = None if duration_s is None else int(round(duration_s * fs))
    if t0 == "start":
        return [x[:Ld] for x in audio], 0, []
    pre, skip = int(round(PRE_ROLL_S * fs)), int(round(contact_s * fs))
    cuts, first, before = [], {}, []
    for x, vid in zip(audio, vertices):
        o = _onset(x)
        s = o - pre
        before.append(x[:max(s, 0)])
        seg = np.concatenate([np.zeros(max(-s, 0)), x[max(s, 0):]])[:Ld]
        if vid in first:
            seg = _shift(seg, -_fractional_lag(first[vid], seg), whole=clip_extent(seg)[0] is not None)
        else:
            first[vid] = seg
        cuts.append(seg)
    return cuts, pre + skip, before


def import_sound(mesh_path, taps, background_wav=None, out_bundle=None, *, impulse_n_s: float | None = None,
                 gain_pa_per_full_scale: float = 1.0, name: str | None = None, t0: str = "onset",
                 contact_s: float = 0.001, duration_s: float | None = None) -> Path:
    """Write a scan bundle (sound + the mesh) from tap recordings; ``physcan fit`` reads it.

    Parameters
    ----------
    mesh_path : a mesh file in metres (its vertex numbering is kept)
    taps : list of (audio_path, where): ``where`` a vertex id or a point (x, y, z) m; any
        number of taps per vertex (repeats), of any lengths
    background_wav : the room with nobody tapping, same sample rate; None: noise from the
        taps' pre-onset samples and tails (module docstring)
    out_bundle : bundle directory (or ``.zip``) to write, atomically
    impulse_n_s : the tap's impulse in N·s if known, else None (relative gains; module doc)
    gain_pa_per_full_scale : microphone calibration, Pa at full scale
    name : object name (default: the mesh file's stem)
    t0 : "onset" (taps; t = 0 is ``contact_s`` s after the onset) or "start" (impulse
        responses; t = 0 is the first sample)
    duration_s : longest cut kept per tap, s (default: all of it)

    Returns
    -------
    Path of the bundle written.

    Raises
    ------
    BundleError
        A missing, truncated or unreadable audio file or mesh, mismatched sample rates, a tap
        clipped beyond use, a vertex out of range, a point far from the mesh, no taps, a tap
        too short, an unknown ``t0``, or bad calibration values.
    """
    if out_bundle is None:
        raise BundleError("out_bundle", "out_bundle", None, "a bundle directory or .zip path to write")
    v, f = load_user_mesh(mesh_path)
    taps = list(taps)
    if not taps:
        raise BundleError("taps", "(list)", 0, "at least one (wav_path, vertex or point) tap")
    for label, val in (("impulse_n_s", impulse_n_s), ("gain_pa_per_full_scale", gain_pa_per_full_scale)):
        if val is not None and not (np.isfinite(val) and val > 0):
            raise BundleError(label, label, val, "a finite number > 0")
    audio, where, precs, fs = [], [], [], None
    for wav_path, at in taps:
        x, rate, prec = read_tap_wav(wav_path)
        fs = rate if fs is None else fs
        if rate != fs:
            raise BundleError(str(wav_path), "sample_rate", rate, f"{fs} Hz (the first tap's rate)",
                              "record every file at one rate, or resample them all")
        audio.append(x)
        precs.append(prec)
        where.append((snap_tap(v, f, at, str(wav_path)), at))
    cuts, trig, before = cut_taps(audio, [w[0][0] for w in where], fs, t0=t0, contact_s=contact_s,
                                  duration_s=duration_s)
    J = 1.0 if impulse_n_s is None else float(impulse_n_s)
    reps: dict = {}
    pings, clipped = [], []
    for i, (seg, prec, ((vid, _), _), (w, _)) in enumerate(zip(cuts, precs, where, taps)):
        seg = np.clip(to_precision(seg, prec), -1.0, 1.0)
        clip = clip_finding(seg, str(w), trig)
        if len(seg) < trig + 256 or (clip is not None and clip.level == "error"):
            raise clip.to_error() if clip is not None else BundleError(
                str(w), "frames", len(seg), f"≥ {trig + 256} samples from the cut's start", "record the whole ring-out")
        if clip is not None:
            warnings.warn(clip.message(), stacklevel=2)
            clipped.append({"wav": Path(w).name, "through_sample": int(clip_extent(seg)[1] - 1)})
        pings.append(PingRecord(ping_id=i, vertex=vid, repeat=reps.get(vid, 0), audio=seg, impulse=J))
        reps[vid] = reps.get(vid, 0) + 1
    if background_wav is not None:
        bg, rate, bprec = read_tap_wav(background_wav)
        if rate != fs:
            raise BundleError(str(background_wav), "sample_rate", rate, f"{fs} Hz (the taps' rate)",
                              "record every file at one rate, or resample them all")
        bg = np.clip(to_precision(bg, bprec), -1.0, 1.0)
        how = "recorded"
    else:
        bg, how = noise_from_taps(before, cuts, fs)
    from physcan import __version__
    plan = {"source": "import_sound", "vertices": sorted(reps), "repeats": int(min(reps.values())),
            "holdout": [], "t0": t0, "clipped": clipped,
            "background": how,
            "taps": [{"wav": Path(w).name, "vertex": vid, "snap_distance_m": d, "precision": p,
                      "point": None if np.ndim(at) == 0 else [float(c) for c in np.ravel(at)]}
                     for (w, _), ((vid, d), at), p in zip(taps, where, precs)]}
    manifest = {
        "object": {"name": name or Path(mesh_path).stem, "description": "imported tap recordings"},
        "units": dict(layout.SI_UNITS),
        "frame": {"handedness": "right", "up": "+z", "support_plane_z": float(v[:, 2].min())},
        "created_by": {"software": f"physcan {__version__}", "facility": "real", "seed": None},
        "instruments": {
            "microphone": {"sample_rate_hz": float(fs), "bits": max(_BITS[p] for p in precs),
                           "gain_pa_per_full_scale": float(gain_pa_per_full_scale),
                           "model": "user recording", "calibrated": gain_pa_per_full_scale != 1.0},
            "pinger": {"pulse_shape": "unknown (tap)" if t0 == "onset" else "impulse response",
                       "impulse_n_s": J, "impulse_known": impulse_n_s is not None,
                       "gains": "Pa/(N·s)" if impulse_n_s is not None else "relative (Pa per unit tap)",
                       "trigger_sample": trig, "trigger_s": trig / fs, "t0": t0,
                       "onset_sample": int(round(PRE_ROLL_S * fs)) if t0 == "onset" else 0,
                       "contact_s": float(contact_s) if t0 == "onset" else 0.0}},
        "plan": {"sound": plan}}
    geo = GeometryRecords(level_vertices=v, level_faces=(f,), source="user-mesh")
    snd = SoundRecords(sample_rate=float(fs), pings=tuple(pings), background=bg)
    return write_bundle(ScanBundle(manifest=manifest, geometry=geo, sound=snd), out_bundle)
