"""Rest, ramp and hold of one probe action, found from its force series (paper §5).

A probe log is a push: the force magnitude sits at its unloaded level (rest), rises (ramp)
and settles at a plateau (hold). The fit needs the rest (the zero of the tip position and
the force noise) and the hold (the steady force, tip and flow); it finds them from the
series itself, so a rig's own timing needs no manifest key. With |F| smoothed over ~2 % of
the samples (over ~10 % when the push does not stand out at 2 %: a soft spot pushed to a set
depth needs little force — 0.01 N against 0.006 N sensor noise on the tiger), base = median of
the first 5 %, top = median of the last 10 %:

- the step must exceed ``MIN_STEP`` × the sample noise (σ from successive differences),
  else there is no push in the log;
- rest: samples before |F| first exceeds base + max(``REST_FRACTION`` × step, 5 σ/√w); at
  least two, at a level below ``REST_LEVEL`` × step (+ 5 σ) — the calibrated force of an
  unloaded probe is ~0 N — else the log starts loaded or mid-ramp (a hold-only log cannot
  give a tip displacement);
- hold: samples after |F| last lies below top − max(``HOLD_FRACTION`` × step, 5 σ/√w) (5:
  the plateau's median is itself uncertain by ~1 smoothed σ); at least three, and flat
  like the rest, else the log stops before the push settles.
"""
from __future__ import annotations

import numpy as np
from scipy.ndimage import uniform_filter1d

MIN_STEP = 10.0         # noise units the push must rise by
REST_FRACTION = 0.01    # share of the step that ends the rest
HOLD_FRACTION = 0.005   # share of the step below the plateau that still counts as ramp
REST_LEVEL = 0.1        # the rest's |F| (calibrated, so ~0 N) must stay below this share of the push


def probe_windows(t: np.ndarray, force: np.ndarray) -> tuple[float, float]:
    """(rest_end_s, hold_start_s): rest is t < rest_end_s, hold is t ≥ hold_start_s.

    Parameters
    ----------
    t : (T,) s, increasing; force : (T, ≥3) N, calibrated (Fx, Fy, Fz first)

    Raises
    ------
    ValueError
        If the series has no push above its noise, no rest before the push (≥ 2 samples)
        or no hold after it (≥ 3 samples); the message says which.
    """
    t = np.asarray(t, dtype=np.float64)
    f = np.linalg.norm(np.asarray(force, dtype=np.float64)[:, :3], axis=1)
    n = len(f)
    if n < 8:
        raise ValueError(f"{n} force samples; allowed: ≥ 8 (a rest, a ramp and a hold)")
    sigma = 1.4826 * float(np.median(np.abs(np.diff(f)))) / np.sqrt(2.0)
    for w in (max(1, n // 50), max(1, n // 10)):   # a weak push gets a second look, smoothed 5× more
        fs = uniform_filter1d(f, w, mode="nearest")
        base = float(np.median(fs[: max(2, n // 20)]))
        top = float(np.median(fs[-max(2, n // 10):]))
        step = top - base
        if step > MIN_STEP * sigma / np.sqrt(w) and step > 0:
            break
    if not step > MIN_STEP * sigma / np.sqrt(w) or not step > 0:
        raise ValueError(f"no push in the force series: |F| rises by {step:.3g} N from start to "
                         f"end against noise {sigma:.2g} N (a log loaded throughout, hold only, or "
                         f"never loaded); allowed: a rest, then a rise > {MIN_STEP:g}× the noise")
    # from w on (and below up to n − w): the smoothing's edges repeat the end samples w/2 times
    first = w + int(np.argmax(fs[w:] > base + max(REST_FRACTION * step, 5.0 * sigma / np.sqrt(w))))
    if first < 2 or base > REST_LEVEL * step + 5.0 * sigma:
        raise ValueError(f"the force series starts loaded (|F| = {base:.3g} N at the start, "
                         f"{step:.3g} N more at the end, {first} rest samples); allowed: ≥ 2 "
                         f"samples at ~0 N (below {REST_LEVEL:g}× the push) before the push: the "
                         "tip's rest position is the zero of its displacement")
    below = np.flatnonzero(fs[:n - w] < top - max(HOLD_FRACTION * step, 5.0 * sigma / np.sqrt(w)))
    last = int(below[-1]) + 1 if len(below) else 0
    hold = f[last:]
    mid = len(hold) // 2
    drift = abs(float(np.mean(hold[mid:]) - np.mean(hold[:mid]))) if len(hold) >= 3 else np.inf
    if len(hold) < 3 or drift > max(HOLD_FRACTION * step, 5.0 * sigma * np.sqrt(4.0 / len(hold))):
        raise ValueError(f"the force series never settles: {len(hold)} samples near the end level, "
                         f"drifting by {drift:.3g} N; "
                         "allowed: ≥ 3 hold samples at the end of the log")
    return float(t[first]), float(t[last])
