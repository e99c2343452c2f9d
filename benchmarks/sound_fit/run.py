"""Accuracy and speed of the modal-sound estimators side by side with harminv (issue 3).

Run: ``.venv/bin/python benchmarks/sound_fit/run.py [--quick]``. Prints a markdown table and
writes benchmarks/results/sound_fit.json. BLAS is pinned to one thread; every noise draw
is seeded. Methods: "pencil" (default), "paper" (§7: peaks + Steiglitz–McBride) and
"harminv" (banded filter diagonalization, ``harminv.py``); all three go through the same
``fit_recordings`` (noise floor, hum removal, mode acceptance, gains by least squares), so
only the pole estimator differs.

Cases (targets from issue 3):
1. clean Eq. 3, float64, 8 modes × 3 recordings, 0.25 s: relative error of f, d ≤ 1e-8,
   gains ≤ 1e-5 (relative to the largest gain); its wall time is the median of 3 fits, after
   every method has been warmed up once (the first fit in a process pays one-time costs);
2. 40 dB SNR, 3 modes, 0.1 s, white noise, ≥ 30 draws: RMS error / CRB ≤ 1.3 (worst mode);
3. a close pair one linewidth apart (Δf = d/π) at 40 dB: resolved, within 2× the CRB;
4. 50 modes over 50 Hz–18 kHz at 40 dB: ≥ 49 found, no spurious mode;
5. the virtual pot: every truth mode ≥ 20 dB above the noise floor recovered, per-vertex
   gains within 1 dB (strictly per mode, and with near-degenerate clusters graded as summed
   responses, ``pot_case.py``);
and the wall time of each method on each job.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

# package-style imports (the repository root on sys.path): sound_real also has a run.py, so a
# script with both folders on sys.path would import the wrong bare "run"/"crb"/"harminv"
sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from benchmarks.sound_fit.crb import crb_damped_sinusoids  # noqa: E402
from benchmarks.sound_fit.harminv import ensure_harminv, harminv_poles  # noqa: E402

from physcan.sound.fit import fit_recordings  # noqa: E402
from physcan.sound.pulse import pulse_response  # noqa: E402

FS = 44100.0
METHODS = {"pencil": "pencil", "paper": "paper", "harminv": harminv_poles}
OUT = Path(__file__).resolve().parents[1] / "results" / "sound_fit.json"


def eq3(f, d, G, T):
    """Clean Eq. 3 responses (K, T) for f (N,) Hz, d (N,) 1/s, G (N, K); and the times."""
    t = np.arange(T) / FS
    return pulse_response(-np.asarray(d) + 2j * np.pi * np.asarray(f), np.asarray(G, float), t, None, 1.0), t


def match(f_true, d_true, f_fit, d_fit, *, df_tol=None, dd_rel=0.5):
    """Index of the fitted mode for each true mode (−1 if none): nearest in f, within tolerance."""
    out = -np.ones(len(f_true), dtype=int)
    used = set()
    for i, (f, d) in enumerate(zip(f_true, d_true)):
        if not len(f_fit):
            continue
        j = int(np.argmin(np.abs(f_fit - f)))
        tol = 0.5 * d / np.pi if df_tol is None else df_tol
        if j not in used and abs(f_fit[j] - f) < tol and abs(d_fit[j] / d - 1) < dd_rel:
            out[i] = j
            used.add(j)
    return out


def timed(fn, *a, **k):
    t0 = time.perf_counter()
    r = fn(*a, **k)
    return r, time.perf_counter() - t0


def clean_job():
    """The clean case's truth f (N,) Hz, d (N,) 1/s, G (N, K) and responses Y (K, T)."""
    rng = np.random.default_rng(3)
    N, K = 8, 3
    f = np.sort(rng.uniform(300, 15000, N))
    d = rng.uniform(5, 60, N)
    G = rng.normal(size=(N, K))
    Y, _ = eq3(f, d, G, int(0.25 * FS))
    return f, d, G, Y


def case_clean(method, repeats: int = 3):
    """Errors of one fit; wall time the median of ``repeats`` fits (main() warms every
    method up first, so no method pays the process's first-call costs here)."""
    f, d, G, Y = clean_job()
    N = len(f)
    times = []
    for _ in range(repeats):
        r, dt = timed(fit_recordings, Y, FS, method=method)
        times.append(dt)
    dt = float(np.median(times))
    m = match(f, d, r["frequencies"], r["decay_rates"])
    ok = m >= 0
    j = m[ok]
    return {"found": int(ok.sum()), "n_true": N, "n_fit": len(r["frequencies"]),
            "f_rel": float(np.max(np.abs(r["frequencies"][j] / f[ok] - 1))) if ok.any() else None,
            "d_rel": float(np.max(np.abs(r["decay_rates"][j] / d[ok] - 1))) if ok.any() else None,
            "gain_rel": float(np.max(np.abs(r["gains"][j] - G[ok])) / np.abs(G).max()) if ok.any() else None,
            "time_s": dt}


def noisy_draws(f, d, G, T, n_draws, seed, method):
    """RMS errors of f, d per true mode over noise draws at 40 dB; resolved count; CRB."""
    Y, t = eq3(f, d, G, T)
    sigma = float(np.sqrt(np.mean(Y ** 2))) / 100.0
    sf, sd = crb_damped_sinusoids(-np.asarray(d) + 2j * np.pi * np.asarray(f), np.asarray(G, float).T, t, sigma)
    ef, ed, resolved, total = [], [], 0, 0.0
    for k in range(n_draws):
        rng = np.random.default_rng([seed, k])
        noise = rng.normal(scale=sigma, size=Y.shape)
        bg = rng.normal(scale=sigma, size=T)
        r, dt = timed(fit_recordings, Y + noise, FS, background=bg, method=method)
        total += dt
        m = match(f, d, r["frequencies"], r["decay_rates"], df_tol=0.25 * np.min(np.diff(f)) if len(f) > 1 else None)
        if np.all(m >= 0):
            resolved += 1
            ef.append(r["frequencies"][m] - f)
            ed.append(r["decay_rates"][m] - d)
    if not ef:
        return {"resolved": 0, "draws": n_draws, "f_ratio": None, "d_ratio": None, "time_s": total}
    rf = np.sqrt(np.mean(np.square(ef), axis=0)) / sf
    rd = np.sqrt(np.mean(np.square(ed), axis=0)) / sd
    return {"resolved": resolved, "draws": n_draws, "f_ratio": float(rf.max()), "d_ratio": float(rd.max()),
            "f_ratio_per_mode": rf.tolist(), "d_ratio_per_mode": rd.tolist(),
            "crb_f_hz": sf.tolist(), "crb_d_per_s": sd.tolist(), "time_s": total}


def case_crb(method, draws):
    f, d, G = np.array([800.0, 2000.0, 5300.0]), np.array([10.0, 20.0, 35.0]), np.array([[1.0], [0.7], [0.5]])
    return noisy_draws(f, d, G, int(0.1 * FS), draws, 40, method)


def case_pair(method, draws):
    d = 30.0
    f, dd, G = np.array([3000.0, 3000.0 + d / np.pi]), np.array([d, d]), np.array([[1.0], [0.8]])
    return noisy_draws(f, dd, G, int(0.3 * FS), draws, 41, method)


def case_fifty(method):
    rng = np.random.default_rng(50)
    N, K, T = 50, 4, int(0.5 * FS)
    f = np.geomspace(50.0, 18000.0, N) * (1 + 0.02 * rng.uniform(-1, 1, N))
    d = 3.0 + 2e-3 * f
    G = rng.normal(size=(N, K)) * 10 ** rng.uniform(-1, 0, (N, 1))
    Y, t = eq3(f, d, G, T)
    sigma = float(np.sqrt(np.mean(Y ** 2))) / 100.0
    noise = np.random.default_rng(51).normal(scale=sigma, size=Y.shape)
    bg = np.random.default_rng(52).normal(scale=sigma, size=T)
    snr_db = 10 * np.log10(np.max(G ** 2, axis=1) / (2 * d * sigma ** 2 * 2 / FS))
    r, dt = timed(fit_recordings, Y + noise, FS, background=bg, method=method)
    m = match(f, d, r["frequencies"], r["decay_rates"])
    return {"found": int(np.sum(m >= 0)), "n_true": N, "weakest_true_snr_db": float(snr_db.min()),
            "n_fit": len(r["frequencies"]), "spurious": int(len(r["frequencies"]) - np.sum(m >= 0)),
            "missed_hz": [float(x) for x in f[m < 0]], "time_s": dt}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer draws, no pot (a smoke run)")
    ap.add_argument("--draws", type=int, default=None, help="noise draws of the 40 dB and pair cases "
                    "(default 30; 4 with --quick)")
    args = ap.parse_args(argv)
    backend = ensure_harminv()
    draws = args.draws if args.draws is not None else (4 if args.quick else 30)
    import platform
    import subprocess
    commit = subprocess.run(["git", "-C", str(OUT.parents[2]), "rev-parse", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    res = {"harminv_backend": backend, "draws": draws, "methods": list(METHODS), "git_commit": commit,
           "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version()}}
    Y = clean_job()[3]
    for m in METHODS.values():   # warm-up: imports, filter design and library loading are not timed
        fit_recordings(Y, FS, method=m)
    for name, m in METHODS.items():
        print(f"[sound_fit] {name} …", flush=True)
        res[name] = {"clean": case_clean(m), "snr40": case_crb(m, draws), "pair": case_pair(m, draws),
                     "fifty": case_fifty(m)}
    if not args.quick:
        from benchmarks.sound_fit.pot_case import case_pot, pot_bundle
        pb = pot_bundle()
        for name, m in METHODS.items():
            print(f"[sound_fit] pot {name} …", flush=True)
            res[name]["pot"] = case_pot(pb, m)
    table = render_table(res)
    print(table)
    res["table"] = table
    OUT.parent.mkdir(parents=True, exist_ok=True)
    tmp = OUT.with_suffix(".tmp")
    tmp.write_text(json.dumps(res, indent=1, default=float))
    tmp.replace(OUT if not args.quick else OUT.with_name("sound_fit_quick.json"))
    return res


def _fmt(x, spec=".2g"):
    return "–" if x is None else format(x, spec)


def render_table(res) -> str:
    ms = res["methods"]
    rows = [
        ("clean: max rel. error f", "≤ 1e-8", lambda r: _fmt(r["clean"]["f_rel"])),
        ("clean: max rel. error d", "≤ 1e-8", lambda r: _fmt(r["clean"]["d_rel"])),
        ("clean: max gain error / max gain", "≤ 1e-5", lambda r: _fmt(r["clean"]["gain_rel"])),
        ("clean: modes found", "8/8", lambda r: f"{r['clean']['found']}/8 (+{r['clean']['n_fit'] - r['clean']['found']})"),
        (f"40 dB ({res['draws']} draws): RMS f / CRB, worst mode", "≤ 1.3", lambda r: _fmt(r["snr40"]["f_ratio"], ".2f")),
        ("40 dB: RMS d / CRB, worst mode", "≤ 1.3", lambda r: _fmt(r["snr40"]["d_ratio"], ".2f")),
        ("pair Δf = d/π at 40 dB: resolved draws", "all", lambda r: f"{r['pair']['resolved']}/{r['pair']['draws']}"),
        ("pair: RMS f / CRB, worse of two", "≤ 2", lambda r: _fmt(r["pair"]["f_ratio"], ".2f")),
        ("pair: RMS d / CRB, worse of two", "≤ 2", lambda r: _fmt(r["pair"]["d_ratio"], ".2f")),
        ("50 modes 50 Hz–18 kHz: found", "≥ 49", lambda r: f"{r['fifty']['found']}/50"),
        ("50 modes: spurious", "0", lambda r: str(r["fifty"]["spurious"])),
    ]
    if "pot" in res[ms[0]]:
        rows += [
            ("pot: truth modes ≥ 20 dB above floor recovered", "all",
             lambda r: f"{r['pot']['recovered']}/{r['pot']['audible']}"),
            ("pot: modes in model (spurious)", "–", lambda r: f"{r['pot']['n_fit']} ({r['pot']['spurious']})"),
            ("pot: per-vertex gains within 1 dB", "all", lambda r: f"{100 * r['pot']['gain_within_1db']:.1f} %"),
            ("pot: gain error median / p95 / worst, dB", "≤ 1", lambda r: "{:.2f} / {:.2f} / {:.1f}".format(
                r["pot"]["gain_db_median"], r["pot"]["gain_db_p95"], r["pot"]["gain_db_max"])),
            ("pot: gain error median above 18 kHz, dB", "≤ 1", lambda r: _fmt(r["pot"]["gain_db_median_above_18k"], ".2f")),
            (f"pot, near-degenerate clusters (Δf < {res[ms[0]]['pot'].get('degenerate_lw', 0.25):g}·d/π) graded "
             "as summed responses: within 1 dB", "all",
             lambda r: f"{100 * r['pot'].get('clustered_gain_within_1db', float('nan')):.1f} %"),
            ("pot, clustered: gain error p95 / worst, dB", "≤ 1", lambda r: "{:.2f} / {:.1f}".format(
                r["pot"].get("clustered_gain_db_p95", float("nan")), r["pot"].get("clustered_gain_db_max", float("nan")))),
            ("pot, modes outside every such cluster: gains within 1 dB; p95 / worst, dB", "all; ≤ 1",
             lambda r: "{:.1f} %; {:.2f} / {:.1f}".format(100 * r["pot"].get("singleton_gain_within_1db", float("nan")),
                                                          r["pot"].get("singleton_gain_db_p95", float("nan")),
                                                          r["pot"].get("singleton_gain_db_max", float("nan")))),
        ]
    rows += [("wall time: clean / 40 dB (all draws) / pair / 50 modes, s", "≤ harminv", lambda r: " / ".join(
        f"{r[c]['time_s']:.2f}" for c in ("clean", "snr40", "pair", "fifty")))]
    if "pot" in res[ms[0]]:
        rows += [("wall time: pot fit, s", "≤ harminv", lambda r: f"{r['pot']['time_s']:.1f}")]
    out = ["| case | target | " + " | ".join(ms) + " |", "|---|---|" + "---|" * len(ms)]
    for name, target, fn in rows:
        out.append(f"| {name} | {target} | " + " | ".join(fn(res[m]) for m in ms) + " |")
    return "\n".join(out)


if __name__ == "__main__":
    main()
