"""Real recordings of struck objects → import_sound → fit → resynthesis error (issue 3, "Real recordings").

Run: ``.venv/bin/python benchmarks/sound_real/run.py [--quick] [--cases clave,agogo,...]``
(``make sound-bench-deps`` installs the recordings and harminv). Prints a markdown table and
writes benchmarks/results/sound_real.json (after every case, so a long run keeps what it has).

Recordings: Debian ``hydrogen-drumkits`` (installed here with apt-get if missing), in two
sets. **Tuning** (``TUNING``; the mode budget's flattening constants and the residual
model's estimator were chosen on these, so their numbers grade nothing): a cowbell
(``Gimme A Hand 1.0/Cowbell-*.wav``, mono 16-bit 44.1 kHz, 1.13 s, two strike strengths
imported as two taps at one vertex), two agogo bells (``ForzeeStereo/AgogoHigh-0.wav``,
``AgogoLow-0.wav``, stereo 24-bit 48 kHz → mono), a clave (``Gimme A Hand 1.0/Clave-Hard``),
a Paiste bell (``The Black Pearl 1.0/PaisteBell-Hard``) and a dunun bell (``circAfrique
v4/Sangban1 Bell Hit``). **Held-out** (``HELD_OUT``, never looked at while tuning; the
figures): another kit's cowbell (``The Black Pearl 1.0/Cowbell-Hard``, 0.17 s), a cowbell
as FLAC (``Millo-Drums_v.1/misc_Cowbell.flac``, stereo, 0.15 s), a wood block (``Gimme A
Hand 1.0/WoodBlock-Hard``), two dunun bells (``circAfrique v4/Kenkeni1 Bell Hit``,
``Dununba1 Bell``) and a ride cymbal's bell (``ForzeeStereo/RideBell-0``, 24-bit 48 kHz).
These are struck metal and wood objects recorded by their authors.

What is synthetic, stated: there is no mesh of these objects, so the taps are placed on a
stand-in icosphere (r = 5 cm; the geometry plays no role in a one-vertex fit), and the
samples carry no room recording, so the background is white Gaussian noise at
``BACKGROUND_DBFS`` rms (seed 0) — a quiet room on a phone. The impulse is unknown, so the
gains are relative (docs in physcan/bundle/import_sound.py).

Methods: the bundle is fitted by ``fit_sound`` with its defaults (matrix pencil, mode budget
100, complex gains: what ``physcan fit`` runs) — row ``pencil``; ``pencil_real`` is that
model with its phases dropped (the paper's zero-phase Eq. 3, no refit); on the same
calibrated data through the same ``fit_recordings`` (noise floor, mode acceptance, complex
gains) by banded harminv (benchmarks/sound_fit/harminv.py) — ``harminv`` with every mode it
kept, ``harminv100`` its 100 most energetic (Σ_k a²/2d). Fit times are wall and process-CPU
seconds of the fit alone; the machine is shared, so CPU seconds are the fairer comparison.
Each model is resynthesised with ``render_impact`` (ideal impulse of the recorded 1 N·s at
the trigger) and compared with the recording from the trigger on:
- log-spectral distance (LSD, dB): STFT (Hann 2048, hop 512), per frame
  sqrt(mean_bins (10 log10 (|X|² + ε) − 10 log10 (|Ŷ|² + ε))²) over 50 Hz–16 kHz, ε = 1e-8 ×
  the recording's peak bin power, averaged over frames whose energy is within 60 dB of the
  loudest;
- energy-decay-curve error (dB): Schroeder EDC(t) = 10 log10 (∫_t^∞ y² / ∫_0^∞ y²) of both,
  RMS difference over the times where the recording's EDC is above −40 dB; per octave band
  (125 Hz – 8 kHz) as well, the mean reported.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import json  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import wave  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy.signal import butter, sosfiltfilt  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))           # package-style imports only: benchmarks.sound_fit.harminv, not "run"

from physcan.bundle import read_bundle  # noqa: E402
from physcan.bundle.calibration import calibrate_audio  # noqa: E402
from physcan.bundle.import_sound import import_sound  # noqa: E402
from physcan.sound.fit import fit_recordings, fit_sound, ping_matrix, with_residual  # noqa: E402
from physcan.sound.metrics import edc_error_db, lsd_db  # noqa: E402
from physcan.sound.model import ModalModel  # noqa: E402
from physcan.sound.synth import render_impact  # noqa: E402

KITS = Path("/usr/share/hydrogen/data/drumkits")
#: The six recordings the sound budget's constants (TIME_FLATTEN, SPECTRAL_FLATTEN) and the
#: residual model's estimator (sound/residual.py) were chosen on: a tuning set, not a test
TUNING = {
    "cowbell": [KITS / "Gimme A Hand 1.0" / "Cowbell-Hard.wav", KITS / "Gimme A Hand 1.0" / "Cowbell-Med.wav"],
    "agogo": [KITS / "ForzeeStereo" / "AgogoHigh-0.wav"],
    "agogo_low": [KITS / "ForzeeStereo" / "AgogoLow-0.wav"],
    "clave": [KITS / "Gimme A Hand 1.0" / "Clave-Hard.wav"],
    "paiste_bell": [KITS / "The Black Pearl 1.0" / "PaisteBell-Hard.wav"],
    "sangban_bell": [KITS / "circAfrique v4" / "Sangban1 Bell Hit.wav"],
}
#: Other struck objects from the same Debian package, never looked at while tuning: the figures
HELD_OUT = {
    "blackpearl_cowbell": [KITS / "The Black Pearl 1.0" / "Cowbell-Hard.wav"],
    "millo_cowbell": [KITS / "Millo-Drums_v.1" / "misc_Cowbell.flac"],
    "woodblock": [KITS / "Gimme A Hand 1.0" / "WoodBlock-Hard.wav"],
    "kenkeni_bell": [KITS / "circAfrique v4" / "Kenkeni1 Bell Hit.wav"],
    "dununba_bell": [KITS / "circAfrique v4" / "Dununba1 Bell.wav"],
    "ride_bell": [KITS / "ForzeeStereo" / "RideBell-0.wav"],
}
CASES = {**HELD_OUT, **TUNING}                 # held-out first: the figures
METHODS = ("pencil", "pencil_modes", "pencil_real", "harminv100", "harminv100_residual", "harminv")
BACKGROUND_DBFS = -66.0
DURATION_S = 0.8
#: harminv's model cut to its strongest modes, for the same budget as fit_sound's default
HARMINV_BUDGET = 100


def ensure_recordings() -> None:
    if not all(p.is_file() for ps in CASES.values() for p in ps):
        subprocess.run(["apt-get", "install", "-y", "--no-install-recommends", "hydrogen-drumkits"],
                       check=True, env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})


def _write_background(path: Path, fs: int, seconds: float = 1.0) -> None:
    rng = np.random.default_rng(0)
    x = rng.normal(size=int(fs * seconds)) * 10 ** (BACKGROUND_DBFS / 20) * 32768
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(fs)
        w.writeframes(np.round(x).astype("<i2").tobytes())


def _rate(path: Path) -> int:
    import soundfile
    return int(soundfile.info(str(path)).samplerate)


def octave_edc_error_db(x: np.ndarray, y: np.ndarray, fs: float) -> float:
    errs = []
    for fc in (125, 250, 500, 1000, 2000, 4000, 8000):
        sos = butter(4, [fc / np.sqrt(2), min(fc * np.sqrt(2), 0.45 * fs)], "bandpass", fs=fs, output="sos")
        bx, by = sosfiltfilt(sos, x), sosfiltfilt(sos, y)
        if np.sum(bx ** 2) > 1e-6 * np.sum(x ** 2):      # bands the bell actually sounds in
            errs.append(edc_error_db(bx, by))
    return float(np.mean(errs))


def _harminv_model(bundle) -> tuple[ModalModel, float]:
    """The same fit as ``fit_sound`` with harminv as the pole estimator."""
    from benchmarks.sound_fit.harminv import ensure_harminv, harminv_poles
    ensure_harminv()
    ids, Y, reps = ping_matrix(bundle)
    fs = float(bundle.sound.sample_rate)
    pinger = bundle.manifest["instruments"]["pinger"]
    bg = calibrate_audio(bundle.sound.background, bundle.manifest)
    t0, c0 = time.perf_counter(), time.process_time()
    res = fit_recordings(Y, fs, trigger_index=int(pinger["trigger_sample"]), background=bg,
                         repeats=int(np.min(reps)), pulse_width_s=None, impulse_n_s=float(pinger["impulse_n_s"]),
                         method=harminv_poles)
    dt = (time.perf_counter() - t0, time.process_time() - c0)
    return ModalModel(res["frequencies"].astype(np.float32), res["decay_rates"].astype(np.float32),
                      res["gains"].astype(np.float32), ids.astype(np.uint32), fs, res["diagnostics"],
                      phases=res["phases"].astype(np.float32)), dt


def strongest(model: ModalModel, n: int) -> ModalModel:
    """The n modes of ``model`` with the most energy a²/(2d), summed over its vertices."""
    e = np.sum(model.gains.astype(np.float64) ** 2, axis=1) / (2 * model.decay_rates.astype(np.float64))
    k = np.sort(np.argsort(-e)[:n])
    return ModalModel(model.frequencies[k], model.decay_rates[k], model.gains[k], model.vertex_ids,
                      model.sample_rate, model.diagnostics, None if model.phases is None else model.phases[k])


def run_case(name: str, wavs: list, work: Path, duration_s: float) -> dict:
    import trimesh
    fs = _rate(wavs[0])
    trimesh.creation.icosphere(1, radius=0.05).export(work / "stand_in.ply")
    _write_background(work / f"{name}_bg.wav", fs)
    t0 = time.perf_counter()
    out = import_sound(work / "stand_in.ply", [(w, 0) for w in wavs], work / f"{name}_bg.wav",
                       work / f"{name}.bundle", name=name, duration_s=duration_s)
    t_import = time.perf_counter() - t0
    bundle = read_bundle(out)
    ids, Y, _ = ping_matrix(bundle)
    trig = int(bundle.manifest["instruments"]["pinger"]["trigger_sample"])
    rec = Y[0, trig:]
    t0, c0 = time.perf_counter(), time.process_time()
    ours = fit_sound(bundle, None)
    t_ours = (time.perf_counter() - t0, time.process_time() - c0)
    theirs, t_theirs = _harminv_model(bundle)
    row = {"files": [str(w) for w in wavs], "sample_rate_hz": fs, "seconds": len(rec) / fs,
           "import_s": t_import, "pencil_budget": ours.diagnostics.get("budget")}
    modes_only = dataclasses.replace(ours, residual_edges_hz=None, residual_rates=None, residual_envelopes=None)
    h100 = strongest(theirs, HARMINV_BUDGET)
    bg = calibrate_audio(bundle.sound.background, bundle.manifest)
    J = float(bundle.manifest["instruments"]["pinger"]["impulse_n_s"])
    runs = (("pencil", ours, t_ours), ("pencil_modes", modes_only, t_ours),
            ("pencil_real", dataclasses.replace(modes_only, phases=None), t_ours),
            ("harminv", theirs, t_theirs), ("harminv100", h100, t_theirs),
            ("harminv100_residual", with_residual(h100, Y[:, trig:], bg, J), t_theirs))
    row["set"] = "tuning" if name in TUNING else "held-out"
    row["residual_bands_kept"] = int(np.sum(np.any(ours.residual_envelopes > 0, axis=(1, 2)))) \
        if ours.residual_envelopes is not None else 0
    for label, model, secs in runs:
        if len(model.frequencies) == 0:
            row[label] = {"n_modes": 0, "fit_s": secs[0], "fit_cpu_s": secs[1]}
            continue
        y = render_impact(model, int(ids[0]), impulse_n_s=1.0, duration_s=len(rec) / fs, fs=fs).astype(np.float64)
        row[label] = {"n_modes": int(len(model.frequencies)), "fit_s": secs[0], "fit_cpu_s": secs[1],
                      "lsd_db": lsd_db(rec, y, fs), "edc_rms_db": edc_error_db(rec, y),
                      "edc_octave_rms_db": octave_edc_error_db(rec, y, fs),
                      "relative_residual": float(np.linalg.norm(rec - y) / np.linalg.norm(rec)),
                      "strongest_hz": [float(f) for f in model.frequencies[
                          np.argsort(-np.abs(model.gains[:, 0]) / np.sqrt(model.decay_rates))[:5]]]}
    return row


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="0.3 s of each recording")
    ap.add_argument("--cases", default=",".join(CASES), help="comma-separated subset of " + ", ".join(CASES))
    args = ap.parse_args(argv)
    ensure_recordings()
    import platform
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    results = {"background_dbfs": BACKGROUND_DBFS, "mesh": "stand-in icosphere r=0.05 m", "cases": {},
               "git_commit": commit, "machine": {"cpus": os.cpu_count(), "platform": platform.platform(),
                                                 "python": platform.python_version(), "shared_by": "8 engineers",
                                                 "load_average_at_start": list(os.getloadavg())},
               "fit": "fit_sound defaults (pencil, max_modes=100, complex gains, residual model); pencil_modes: "
                      "the same model without its residual; pencil_real: that with its phases dropped (the paper's "
                      "Eq. 3); harminv: the same fit_recordings with harminv's poles (complex gains too); "
                      "harminv100: its 100 most energetic modes; harminv100_residual: those with the same residual fit",
               "sets": {"tuning": sorted(TUNING), "held-out": sorted(HELD_OUT)},
               "timing": "wall and process CPU seconds of the fit alone; the machine is shared (load ~8 on 2 cores)"}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.cases.split(","):
            wavs = CASES[name]
            results["cases"][name] = run_case(name, wavs, Path(tmp), 0.3 if args.quick else DURATION_S)
            _save(results, args.quick)                  # after every case: a long run keeps what it has
    print("| set | recording | method | modes | fit s (wall) | fit s (CPU) | LSD dB | EDC err dB | octave EDC err dB | rel. residual |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, row in results["cases"].items():
        for m in METHODS:
            r = row[m]
            if r["n_modes"] == 0:
                print(f"| {row['set']} | {name} | {m} | 0 | {r['fit_s']:.1f} | {r['fit_cpu_s']:.1f} | – | – | – | – |")
                continue
            print(f"| {row['set']} | {name} ({row['sample_rate_hz']} Hz, {row['seconds']:.2f} s) | {m} | {r['n_modes']} | "
                  f"{r['fit_s']:.1f} | {r['fit_cpu_s']:.1f} | {r['lsd_db']:.2f} | {r['edc_rms_db']:.2f} | {r['edc_octave_rms_db']:.2f} | "
                  f"{r['relative_residual']:.3f} |")
    results["medians"] = medians(results["cases"])
    print("\n| set | method | median LSD dB | median EDC err dB | max modes | recordings |")
    print("|---|---|---|---|---|---|")
    for key, v in results["medians"].items():
        print(f"| {key.split('/')[0]} | {key.split('/')[1]} | {v['lsd_db']:.2f} | {v['edc_rms_db']:.2f} | {v['max_modes']} | {v['n']} |")
    _save(results, args.quick)
    return results


def medians(cases: dict) -> dict:
    """Per set ("tuning", "held-out") and method: median LSD, EDC error, the largest model."""
    out = {}
    for st in ("held-out", "tuning"):
        for m in METHODS:
            rows = [c[m] for c in cases.values() if c["set"] == st and c[m]["n_modes"] > 0]
            if rows:
                out[f"{st}/{m}"] = {"lsd_db": float(np.median([r["lsd_db"] for r in rows])),
                                    "edc_rms_db": float(np.median([r["edc_rms_db"] for r in rows])),
                                    "max_modes": max(r["n_modes"] for r in rows), "n": len(rows)}
    return out


def _save(results: dict, quick: bool) -> None:
    name = "sound_real_quick.json" if quick else "sound_real.json"
    (ROOT / "benchmarks" / "results").mkdir(exist_ok=True)
    (ROOT / "benchmarks" / "results" / name).write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
