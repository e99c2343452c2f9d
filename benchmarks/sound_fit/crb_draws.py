"""The 40 dB Cramér–Rao case of benchmarks/sound_fit alone, with enough draws to mean something.

Run: ``.venv/bin/python benchmarks/sound_fit/crb_draws.py [--draws 20] [--methods pencil]``: three modes, one
recording, 0.1 s, white noise at 40 dB (``run.case_crb``), every method of ``run.METHODS``
(pencil, paper, harminv) on the same seeded draws; RMS error of f and d over the draws
divided by the phase-free CRB (``crb.py``), worst mode; prints a table and writes
benchmarks/results/sound_fit_crb.json (``record.write_result``). Issue 12's goal: ≤ 1.1.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))     # package-style imports (see run.py)
from benchmarks.record import write_result  # noqa: E402
from benchmarks.sound_fit.run import METHODS, case_crb, clean_job, ensure_harminv, fit_recordings, FS  # noqa: E402


def efficient_worst_of_three(draws: int, trials: int = 20000) -> dict:
    """What an efficient estimator (errors N(0, CRB²)) shows: the worst of three modes'
    RMS/CRB over ``draws`` draws, median and 90th percentile over ``trials`` (seeded) — the
    sampling spread the figure carries (20 draws: median 1.12, so ≤ 1.1 cannot be shown)."""
    import numpy as np
    r = np.sqrt(np.mean(np.random.default_rng(0).normal(size=(trials, draws, 3)) ** 2, axis=1)).max(axis=1)
    return {"median": float(np.median(r)), "p90": float(np.quantile(r, 0.9))}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--draws", type=int, default=20)
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated subset of " + ", ".join(METHODS))
    args = ap.parse_args(argv)
    methods = {k: METHODS[k] for k in args.methods.split(",")}
    ensure_harminv()
    Y = clean_job()[3]
    for m in methods.values():                 # warm-up, not timed
        fit_recordings(Y, FS, method=m)
    res = {"draws": args.draws, "snr_db": 40, "goal": "RMS / CRB ≤ 1.1 (issue 12)",
           "efficient_worst_of_3": efficient_worst_of_three(args.draws)}
    print(f"an estimator exactly at the CRB would show a worst-of-3 ratio of {res['efficient_worst_of_3']['median']:.3f} "
          f"(median; 90 %: {res['efficient_worst_of_3']['p90']:.3f}) at {args.draws} draws")
    print(f"| method | draws | RMS f / CRB (worst mode) | RMS d / CRB (worst mode) | wall s (all draws) |")
    print("|---|---|---|---|---|")
    for name, m in methods.items():
        r = case_crb(m, args.draws)
        res[name] = r
        print(f"| {name} | {r['resolved']}/{r['draws']} | {r['f_ratio']:.2f} | {r['d_ratio']:.2f} | {r['time_s']:.1f} |",
              flush=True)
    write_result("sound_fit_crb" if len(methods) == len(METHODS) else "sound_fit_crb_" + "_".join(methods), res)
    return res


if __name__ == "__main__":
    main()
