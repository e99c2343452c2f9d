"""Build a scan bundle from a user's own tap recordings (a pen, a phone and a mesh; paper §7).

Input: a triangle mesh file (PLY/OBJ/STL/glTF, in metres; it becomes the bundle's single
geometry level, source ``"user-mesh"``), one WAV per tap with the vertex id or the 3-D
point (m) tapped, and a recording of the room's background noise. Every WAV must share one
sample rate; 16- or 24-bit integer PCM, mono or stereo (averaged to mono).

Each tap becomes a ``PingRecord`` at its vertex (a point is snapped to the nearest mesh
vertex). Taps are aligned before they are cut to one common length: the onset is the first
sample above ``ONSET_FRACTION`` of the tap's peak; repeats at one vertex are then aligned to
the first to a fraction of a sample (cross-correlation peak, parabolic interpolation, FFT
delay), since ``fit_sound`` averages them and a one-sample misalignment would cancel modes
above ~fs/4. Every cut starts ``PRE_ROLL_S`` before its onset; the pinger's trigger (the
model's t = 0) is placed ``contact_s`` after the onset, past the pen's contact transient,
and the pulse is treated as an ideal impulse there.

Gains. A phone tap's force is unknown. With ``impulse_n_s=None`` every tap is recorded with
an impulse of 1 N·s, so the fitted gains are *relative*: Pa per unit tap strength, right in
their ratios between vertices and modes (if the user taps equally hard) but with an
arbitrary overall scale; with a known impulse (e.g. a calibrated hammer) they are
Pa/(N·s). ``gain_pa_per_full_scale`` (Pa at digital full scale) is the microphone
calibration; 1.0 means "uncalibrated: pressures in full-scale units".
"""
from __future__ import annotations

import wave
from pathlib import Path

import numpy as np

from physcan.bundle import layout
from physcan.bundle.records import GeometryRecords, PingRecord, ScanBundle, SoundRecords
from physcan.bundle.wav import quantize
from physcan.bundle.write import write_bundle
from physcan.errors import BundleError

ONSET_FRACTION = 0.1
PRE_ROLL_S = 0.002
#: A tapped point farther than this fraction of the mesh's bounding-box diagonal is rejected.
MAX_POINT_DISTANCE = 0.05
#: A WAV is clipped where ≥ layout.CLIP_RUN consecutive samples sit within this of full scale.
CLIP_LEVEL = 0.9999


def read_tap_wav(path) -> tuple[np.ndarray, int]:
    """A user's WAV → (mono samples (T,) float64 in [−1, 1], sample rate Hz).

    Raises
    ------
    BundleError
        Missing file, not integer PCM WAV, not 16/24-bit, empty, or clipped.
    """
    p = Path(path)
    if not p.is_file():
        raise BundleError(str(p), "(file)", "missing", "an existing WAV file", "check the path")
    try:
        with wave.open(str(p), "rb") as w:
            ch, width, fs = w.getnchannels(), w.getsampwidth(), w.getframerate()
            raw = w.readframes(w.getnframes())
    except (wave.Error, EOFError) as exc:
        raise BundleError(str(p), "(format)", str(exc), "integer PCM WAV (16 or 24 bit)",
                          "export from the phone app as 16-bit PCM WAV, not float, AAC or MP3") from None
    if width == 2:
        x = np.frombuffer(raw, "<i2").astype(np.float64) / 32768.0
    elif width == 3:
        b = np.frombuffer(raw, np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        x = np.where(v >= 1 << 23, v - (1 << 24), v).astype(np.float64) / float(1 << 23)
    else:
        raise BundleError(str(p), "bits_per_sample", 8 * width, "16 or 24", "convert to 16-bit PCM")
    x = x.reshape(-1, ch)
    if len(x) == 0:
        raise BundleError(str(p), "frames", 0, "a non-empty recording")
    rail = np.abs(x) >= CLIP_LEVEL
    run = np.convolve(rail.any(axis=1).astype(np.int32), np.ones(layout.CLIP_RUN, np.int32), "valid")
    hits = np.flatnonzero(run == layout.CLIP_RUN)
    if hits.size:
        raise BundleError(str(p), f"sample {int(hits[0])}", "full scale",
                          f"fewer than {layout.CLIP_RUN} consecutive samples at full scale",
                          "the recording clipped: tap softer or lower the input gain, and re-record")
    return x.mean(axis=1), int(fs)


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
    n = 1 << int(np.ceil(np.log2(2 * len(ref))))
    c = np.fft.irfft(np.fft.rfft(x, n) * np.conj(np.fft.rfft(ref, n)), n)
    k = int(np.argmax(c))
    y0, y1, y2 = c[k - 1], c[k], c[(k + 1) % n]
    den = y0 - 2 * y1 + y2
    d = k + (0.5 * (y0 - y2) / den if den < 0 else 0.0)
    return d - n if d > n / 2 else d


def _shift(x: np.ndarray, delay: float) -> np.ndarray:
    """x delayed by ``delay`` samples (FFT, zero-padded to avoid wrap-around)."""
    n = 1 << int(np.ceil(np.log2(2 * len(x))))
    w = np.fft.rfftfreq(n) * 2 * np.pi
    return np.fft.irfft(np.fft.rfft(x, n) * np.exp(-1j * w * delay), n)[:len(x)]


def import_sound(mesh_path, taps, background_wav, out_bundle, *, impulse_n_s: float | None = None,
                 gain_pa_per_full_scale: float = 1.0, name: str | None = None,
                 contact_s: float = 0.001, duration_s: float | None = None) -> Path:
    """Write a scan bundle (sound + the mesh) from tap recordings; ``physcan fit`` reads it.

    Parameters
    ----------
    mesh_path : a mesh file in metres (its vertex numbering is kept)
    taps : list of (wav_path, where): ``where`` a vertex id or a point (x, y, z) m; several
        taps at one vertex are repeats
    background_wav : the room with nobody tapping, same sample rate
    out_bundle : bundle directory (or ``.zip``) to write, atomically
    impulse_n_s : the tap's impulse in N·s if known, else None (relative gains; module doc)
    gain_pa_per_full_scale : microphone calibration, Pa at full scale
    name : object name (default: the mesh file's stem)
    contact_s : s from onset to the model's t = 0; duration_s : cut length (default: the
        longest every tap allows)

    Returns
    -------
    Path of the bundle written.

    Raises
    ------
    BundleError
        A missing or unreadable WAV or mesh, mismatched sample rates, clipped audio, a vertex
        out of range, a point far from the mesh, no taps, or bad calibration values.
    """
    v, f = load_user_mesh(mesh_path)
    taps = list(taps)
    if not taps:
        raise BundleError("taps", "(list)", 0, "at least one (wav_path, vertex or point) tap")
    for label, val in (("impulse_n_s", impulse_n_s), ("gain_pa_per_full_scale", gain_pa_per_full_scale)):
        if val is not None and not (np.isfinite(val) and val > 0):
            raise BundleError(label, label, val, "a finite number > 0")
    bg, fs = read_tap_wav(background_wav)
    audio, where = [], []
    for wav_path, at in taps:
        x, rate = read_tap_wav(wav_path)
        if rate != fs:
            raise BundleError(str(wav_path), "sample_rate", rate, f"{fs} Hz (the background's rate)",
                              "record every file at one rate, or resample them all")
        audio.append(x)
        where.append((snap_tap(v, f, at, str(wav_path)), at))
    pre, skip = int(round(PRE_ROLL_S * fs)), int(round(contact_s * fs))
    onsets = [_onset(x) for x in audio]
    room = [len(x) - max(o - pre, 0) for x, o in zip(audio, onsets)]
    L = min(room) if duration_s is None else min(min(room), int(round(duration_s * fs)))
    if L < pre + skip + 256:
        raise BundleError(str(taps[int(np.argmin(room))][0]), "frames", L,
                          f"≥ {pre + skip + 256} samples after the onset", "record the whole ring-out")
    cuts, first = [], {}
    for x, o, ((vid, _), _) in zip(audio, onsets, where):
        s = o - pre
        seg = np.concatenate([np.zeros(max(-s, 0)), x[max(s, 0):]])[:L]
        if vid in first:
            seg = _shift(seg, -_fractional_lag(first[vid], seg))
        else:
            first[vid] = seg
        cuts.append(np.clip(seg, -1.0, 32767 / 32768))
    J = 1.0 if impulse_n_s is None else float(impulse_n_s)
    reps: dict = {}
    pings = []
    for i, (seg, ((vid, _), _)) in enumerate(zip(cuts, where)):
        pings.append(PingRecord(ping_id=i, vertex=vid, repeat=reps.get(vid, 0),
                                audio=quantize(seg).astype(np.float64) / 32768.0, impulse=J))
        reps[vid] = reps.get(vid, 0) + 1
    from physcan import __version__
    trig = pre + skip
    plan = {"source": "import_sound", "vertices": sorted(reps), "repeats": int(min(reps.values())),
            "holdout": [],
            "taps": [{"wav": Path(w).name, "vertex": vid, "snap_distance_m": d,
                      "point": None if np.ndim(at) == 0 else [float(c) for c in np.ravel(at)]}
                     for (w, _), ((vid, d), at) in zip(taps, where)]}
    manifest = {
        "object": {"name": name or Path(mesh_path).stem, "description": "imported tap recordings"},
        "units": dict(layout.SI_UNITS),
        "frame": {"handedness": "right", "up": "+z", "support_plane_z": float(v[:, 2].min())},
        "created_by": {"software": f"physcan {__version__}", "facility": "real", "seed": None},
        "instruments": {
            "microphone": {"sample_rate_hz": float(fs), "bits": 16,
                           "gain_pa_per_full_scale": float(gain_pa_per_full_scale),
                           "model": "user recording", "calibrated": gain_pa_per_full_scale != 1.0},
            "pinger": {"pulse_shape": "unknown (tap)", "impulse_n_s": J, "impulse_known": impulse_n_s is not None,
                       "gains": "Pa/(N·s)" if impulse_n_s is not None else "relative (Pa per unit tap)",
                       "trigger_sample": trig, "trigger_s": trig / fs, "onset_sample": pre,
                       "contact_s": float(contact_s)}},
        "plan": {"sound": plan}}
    geo = GeometryRecords(level_vertices=v, level_faces=(f,), source="user-mesh")
    snd = SoundRecords(sample_rate=float(fs), pings=tuple(pings),
                       background=quantize(np.clip(bg, -1.0, 32767 / 32768)).astype(np.float64) / 32768.0)
    return write_bundle(ScanBundle(manifest=manifest, geometry=geo, sound=snd), out_bundle)
