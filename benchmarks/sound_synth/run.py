"""Modal synthesis speed: modes rendered in real time on one core at 44.1 kHz (issue 3, "Rendering").

Run: ``.venv/bin/python benchmarks/sound_synth/run.py [--quick]``. Prints a markdown table and
writes benchmarks/results/sound_synth.json. The process (and the compiled peers it starts) is
pinned to one core and BLAS to one thread. Each renderer runs a bank of N modes (f log-spaced
50 Hz–18 kHz, d = 2–40 1/s) driven by the same excitation (a strike every 0.1 s) for
``AUDIO_S`` seconds of audio; modes in real time = N × audio seconds / wall seconds, best
of ``REPEATS``, at the N that maximises it.

Peers, built in this script's own set-up:
- ``physcan``: ``synth_block`` with ``backend="numpy"`` (complex one-pole bank in closed-form
  blocks, float32) at blocks of 32, 128 and 512 samples (its power table, (block+1)·N
  complex64, must stay in cache);
- ``physcan-c``: ``synth_block`` with ``backend="c"``, the compiled per-sample kernel
  (physcan/sound/_modal_kernel.c, built by physcan/sound/kernel.py with -O3 -march=native),
  at blocks of 32, 128 and 512, driven by the strikes; and once more driven by noise on every
  sample (a scrape: no chunk is input-free, so every mode pays for the input term);
- ``numpy-loop``: the naive per-sample numpy loop z ← p z + a x (vectorised over modes only);
- ``c-two-pole``: a plain C float32 two-pole resonator loop, modes innermost (gcc -O3
  -march=native, auto-vectorised; -ffast-math lets it vectorise the sum over modes);
- ``stk-biquad``: STK's ``BiQuad`` (Debian libstk-dev, the filter under ``Modal``), one
  ``tick`` per mode per sample (g++ -O3 -march=native). ``apt-get install -y libstk-dev``
  if its headers are missing.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))
from record import write_result  # noqa: E402

from physcan.sound.model import ModalModel  # noqa: E402
from physcan.sound.synth import init_synth, set_gains, synth_block  # noqa: E402

FS = 44100.0
AUDIO_S = 0.5
REPEATS = 3

C_TWO_POLE = r"""
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
int main(int argc, char **argv) {
  int N = atoi(argv[1]); long T = atol(argv[2]); double fs = 44100.0;
  float *a1 = aligned_alloc(64, 4 * N), *a2 = aligned_alloc(64, 4 * N), *b = aligned_alloc(64, 4 * N);
  float *y1 = aligned_alloc(64, 4 * N), *y2 = aligned_alloc(64, 4 * N);
  float *out = malloc(4 * T);
  for (int m = 0; m < N; m++) {
    double f = 50.0 * pow(360.0, (double)m / (N > 1 ? N - 1 : 1)), d = 2.0 + 38.0 * m / (double)N;
    double r = exp(-d / fs);
    a1[m] = (float)(2 * r * cos(2 * M_PI * f / fs)); a2[m] = (float)(-r * r); b[m] = 1e-3f; y1[m] = y2[m] = 0;
  }
  struct timespec t0, t1; clock_gettime(CLOCK_MONOTONIC, &t0);
  for (long n = 0; n < T; n++) {
    float x = (n % 4410 == 0) ? 1.0f : 0.0f, acc = 0.0f;
    for (int m = 0; m < N; m++) {
      float y = b[m] * x + a1[m] * y1[m] + a2[m] * y2[m];
      y2[m] = y1[m]; y1[m] = y; acc += y;
    }
    out[n] = acc;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  double s = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec), chk = 0;
  for (long n = 0; n < T; n++) chk += out[n];
  printf("%.9f %g\n", s, chk);
  return 0;
}
"""

STK_BIQUAD = r"""
#include <stk/BiQuad.h>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <vector>
#include <chrono>
int main(int argc, char **argv) {
  int N = atoi(argv[1]); long T = atol(argv[2]);
  stk::Stk::setSampleRate(44100.0);
  std::vector<stk::BiQuad> bank(N);
  for (int m = 0; m < N; m++) {
    double f = 50.0 * pow(360.0, (double)m / (N > 1 ? N - 1 : 1)), d = 2.0 + 38.0 * m / (double)N;
    bank[m].setResonance(f, exp(-d / 44100.0), false);
    bank[m].setGain(1e-3);
  }
  std::vector<double> out(T);
  auto t0 = std::chrono::steady_clock::now();
  for (long n = 0; n < T; n++) {
    double x = (n % 4410 == 0) ? 1.0 : 0.0, acc = 0.0;
    for (int m = 0; m < N; m++) acc += bank[m].tick(x);
    out[n] = acc;
  }
  auto t1 = std::chrono::steady_clock::now();
  double chk = 0; for (long n = 0; n < T; n++) chk += out[n];
  printf("%.9f %g\n", std::chrono::duration<double>(t1 - t0).count(), chk);
  return 0;
}
"""


def _bank(N: int) -> ModalModel:
    f = 50.0 * 360.0 ** (np.arange(N) / max(N - 1, 1))
    d = 2.0 + 38.0 * np.arange(N) / N
    return ModalModel(f.astype(np.float32), d.astype(np.float32), np.full((N, 1), 1e-3, np.float32),
                      np.zeros(1, np.uint32), FS)


def _excitation(T: int) -> np.ndarray:
    x = np.zeros(T, np.float32)
    x[::4410] = 1.0
    return x


def time_physcan(N: int, audio_s: float, block: int = 512, backend: str = "numpy",
                 scrape: bool = False) -> float:
    st = init_synth(_bank(N), FS, max_block=block, backend=backend)
    set_gains(st, np.full(N, 1e-3))
    T = int(audio_s * FS) // block * block
    x, out = _excitation(T), np.zeros(block, np.float32)
    if scrape:
        x = (1e-3 * np.random.default_rng(0).normal(size=T)).astype(np.float32)
    t0 = time.perf_counter()
    for s in range(0, T, block):
        synth_block(st, x[s:s + block], out)
    return time.perf_counter() - t0


def time_numpy_loop(N: int, audio_s: float) -> float:
    m = _bank(N)
    p = np.exp((-m.decay_rates.astype(np.float64) + 2j * np.pi * m.frequencies) / FS).astype(np.complex64)
    a = np.full(N, 1e-3, np.complex64)
    z = np.zeros(N, np.complex64)
    T = int(audio_s * FS)
    x, y = _excitation(T), np.zeros(T, np.float32)
    t0 = time.perf_counter()
    for k in range(T):
        z = p * z + a * x[k]
        y[k] = z.imag.sum()
    return time.perf_counter() - t0


def build_peers(work: Path) -> dict:
    """Compile the C and STK peers; returns {name: executable} for those that built."""
    exes = {}
    (work / "two_pole.c").write_text(C_TWO_POLE)
    r = subprocess.run(["gcc", "-O3", "-march=native", "-ffast-math", "-o", str(work / "two_pole"), str(work / "two_pole.c"), "-lm"],
                       capture_output=True, text=True)
    if r.returncode == 0:
        exes["c-two-pole"] = work / "two_pole"
    if not Path("/usr/include/stk/BiQuad.h").exists():
        subprocess.run(["apt-get", "install", "-y", "libstk-dev"], capture_output=True,
                       env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})
    (work / "stk_biquad.cpp").write_text(STK_BIQUAD)
    r = subprocess.run(["g++", "-O3", "-march=native", "-o", str(work / "stk_biquad"), str(work / "stk_biquad.cpp"),
                        "-lstk"], capture_output=True, text=True)
    if r.returncode == 0:
        exes["stk-biquad"] = work / "stk_biquad"
    else:
        print("STK build failed:", r.stderr[:400], file=sys.stderr)
    return exes


def time_exe(exe: Path, N: int, audio_s: float) -> float:
    out = subprocess.run([str(exe), str(N), str(int(audio_s * FS))], capture_output=True, text=True, check=True)
    return float(out.stdout.split()[0])


def best_rate(timer, sizes, audio_s: float) -> dict:
    """max over N of N·audio_s / min-of-REPEATS wall time."""
    rows = []
    for N in sizes:
        t = min(timer(N, audio_s) for _ in range(REPEATS))
        rows.append({"modes": N, "wall_s": t, "audio_s": audio_s, "realtime_modes": N * audio_s / t})
    best = max(rows, key=lambda r: r["realtime_modes"])
    return {"realtime_modes": best["realtime_modes"], "at_modes": best["modes"], "runs": rows}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="0.25 s of audio, fewer sizes")
    args = ap.parse_args(argv)
    audio_s = 0.25 if args.quick else AUDIO_S
    try:
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    except (AttributeError, OSError):
        pass
    res = {"fs_hz": FS, "quick": args.quick, "renderers": {}}
    with tempfile.TemporaryDirectory() as tmp:
        exes = build_peers(Path(tmp))
        big = [1024, 4096] if args.quick else [1024, 4096, 16384]
        for block in (32, 128, 512):      # the closed form's table is (block+1)·N: cache-bound
            res["renderers"][f"physcan (block {block})"] = best_rate(
                lambda N, a, b=block: time_physcan(N, a, block=b), big, audio_s)
        huge = [16384, 65536] if args.quick else [16384, 65536, 131072]
        if init_synth(_bank(1), FS, backend="auto").model.backend == "c":
            for block in (32, 128, 512):
                res["renderers"][f"physcan-c (block {block})"] = best_rate(
                    lambda N, a, b=block: time_physcan(N, a, block=b, backend="c"), huge, audio_s)
            res["renderers"]["physcan-c (block 512, noise input)"] = best_rate(
                lambda N, a: time_physcan(N, a, block=512, backend="c", scrape=True), huge, audio_s)
        else:
            print("physcan-c: compiled kernel unavailable, row skipped", file=sys.stderr)
        res["renderers"]["numpy-loop"] = best_rate(time_numpy_loop, [256, 2048], min(audio_s, 0.25))
        for name, exe in exes.items():
            res["renderers"][name] = best_rate(lambda N, a, e=exe: time_exe(e, N, a), big, audio_s)
    print("| renderer | modes in real time (1 core, 44.1 kHz) | at N modes |")
    print("|---|---|---|")
    for name, r in sorted(res["renderers"].items(), key=lambda kv: -kv[1]["realtime_modes"]):
        print(f"| {name} | {r['realtime_modes']:,.0f} | {r['at_modes']} |")
    write_result("sound_synth_quick" if args.quick else "sound_synth", res)
    return res


if __name__ == "__main__":
    main()
