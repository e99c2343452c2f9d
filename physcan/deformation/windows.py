"""Rest, ramp and hold of one probe action, found from its force series (paper §5).

A probe log is a push: the force sits at its unloaded level (rest), rises (ramp) and
settles at a plateau (hold). The fit needs the rest (the zero of the tip position and the
force noise) and the hold (the steady force, tip and flow); it finds them from the series
itself, so a rig's own timing needs no manifest key.

The force is projected on the hold's direction (f = F · û, û the unit mean force of the
last 10 % of the samples: linear in the noise, where |F| is biased upward at rest by the
noise itself), and a piecewise-linear model — rest level a until t₁, a straight ramp to
a + b at t₂, then flat — is fitted to every sample by least squares over (t₁, t₂) (an
exhaustive search on a ≤ 200-point grid from cumulative sums, O(1) per pair, then at full
resolution around the best pair; a and b are linear given the corners). All samples vote,
so a weak push is placed as well as its noise allows; the earlier thresholds at 5 smoothed
σ sat a third of the way up a weak step and cut the rest and hold into the ramp (rest ends
0.14–0.23 s, hold starts 0.22–0.27 s for a 0.1–0.3 s ramp of 0.012 N against 0.006 N noise).

The fitted corners of a curved ramp sit inside it (a smoothstep's by 1/6 of the fitted
ramp, a Hertzian F ∝ δ^1.5 push's start by 1/5), so the windows keep a margin of
``MARGIN`` × (t₂ − t₁) from them: rest is t < t₁ − margin, hold t ≥ t₂ + margin.

- the step b must exceed ``MIN_STEP`` × its own least-squares standard error (σ from
  successive differences), else there is no push in the log;
- rest: at least two samples, at a level a below ``REST_LEVEL`` × b (+ 5 σ) — the
  calibrated force of an unloaded probe is ~0 N — else the log starts loaded or mid-ramp
  (a hold-only log cannot give a tip displacement);
- hold: at least three samples whose halves differ by less than ``HOLD_FRACTION`` × b
  (or 5 σ of the difference), else the log stops before the push settles.
"""
from __future__ import annotations

import numpy as np

MIN_STEP = 10.0         # standard errors the push must rise by
MARGIN = 0.25           # of the fitted ramp's duration, kept between the corners and the windows
HOLD_FRACTION = 0.005   # share of the step the hold's halves may differ by
REST_LEVEL = 0.1        # the rest's level (calibrated, so ~0 N) must stay below this share of the push
GRID = 200              # corner candidates of the coarse search


def _ramp_rss(t, sums, i1, i2):
    """Residual sum of squares, a and b of the rest→ramp→hold fit with corners t[i1], t[i2]
    (ramp samples i1 ≤ k < i2, hold k ≥ i2), for arrays of index pairs."""
    C1, Ct, Ct2, Cf, Ctf, F2 = sums
    n, F = C1[-1], Cf[-1]
    t1 = t[i1]
    D = t[i2] - t1
    nr, Tr, T2r = C1[i2] - C1[i1], Ct[i2] - Ct[i1], Ct2[i2] - Ct2[i1]
    Fr, TFr = Cf[i2] - Cf[i1], Ctf[i2] - Ctf[i1]
    nh = n - C1[i2]
    S1 = (Tr - nr * t1) / D + nh                       # Σ s, Σ s², Σ s f of the ramp shape s
    S2 = (T2r - 2.0 * t1 * Tr + nr * t1 * t1) / (D * D) + nh
    Sf = (TFr - t1 * Fr) / D + (F - Cf[i2])
    det = n * S2 - S1 * S1
    a = (S2 * F - S1 * Sf) / det
    b = (n * Sf - S1 * F) / det
    return F2 - a * F - b * Sf, a, b


def _best_pair(t, sums, c1, c2):
    """(i1, i2, a, b) of the least residual over the candidate corners c1 × c2 (i1 < i2)."""
    I1, I2 = np.meshgrid(c1, c2, indexing="ij")
    ok = I2 > I1
    r, a, b = _ramp_rss(t, sums, I1[ok], I2[ok])
    k = int(np.argmin(r))
    return int(I1[ok][k]), int(I2[ok][k]), float(a[k]), float(b[k])


def fit_ramp(t: np.ndarray, f: np.ndarray) -> tuple[int, int, float, float]:
    """Least-squares piecewise-linear rest → ramp → hold fit of a scalar series.

    Parameters
    ----------
    t : (T,) s, increasing, T ≥ 3; f : (T,) N

    Returns
    -------
    (i1, i2, a, b): the ramp's corner sample indices (0 ≤ i1 < i2 ≤ T − 1), the rest level
    a (N) and the step b (N).
    """
    t = np.asarray(t, dtype=np.float64)
    t = t - t[0]                                     # the sums of t² keep their precision
    f = np.asarray(f, dtype=np.float64)
    n = len(f)
    cum = lambda x: np.concatenate([[0.0], np.cumsum(x)])
    sums = (cum(np.ones(n)), cum(t), cum(t * t), cum(f), cum(t * f), float(f @ f))
    stride = max(1, (n - 1) // GRID)
    coarse = np.arange(0, n - 1, stride)
    best = _best_pair(t, sums, coarse, np.append(coarse[1:], n - 1))
    return _best_pair(t, sums,                       # full resolution around the coarse best
                      np.arange(max(0, best[0] - stride), min(n - 2, best[0] + stride) + 1),
                      np.arange(max(1, best[1] - stride), min(n - 1, best[1] + stride) + 1))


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
    F = np.asarray(force, dtype=np.float64)[:, :3]
    n = len(F)
    if n < 8:
        raise ValueError(f"{n} force samples; allowed: ≥ 8 (a rest, a ramp and a hold)")
    end = F[-max(2, n // 10):].mean(0)
    f = F @ (end / max(float(np.linalg.norm(end)), 1e-300))
    sigma = 1.4826 * float(np.median(np.abs(np.diff(f)))) / np.sqrt(2.0)
    i1, i2, base, step = fit_ramp(t, f)
    shape = np.clip((t - t[i1]) / (t[i2] - t[i1]), 0.0, 1.0)
    se = sigma * np.sqrt(n / max(n * float(shape @ shape) - float(shape.sum()) ** 2, 1e-300))
    if not step > MIN_STEP * se:
        raise ValueError(f"no push in the force series: the force rises by {step:.3g} N from start "
                         f"to end against noise {sigma:.2g} N (a log loaded throughout, hold only, or "
                         f"never loaded); allowed: a rest, then a rise > {MIN_STEP:g}× its standard "
                         "error")
    margin = MARGIN * (t[i2] - t[i1])
    rest_end, hold_start = t[i1] - margin, t[i2] + margin
    first = int(np.searchsorted(t, rest_end))          # rest samples: t < rest_end
    if first < 2 or base > REST_LEVEL * step + 5.0 * sigma:
        raise ValueError(f"the force series starts loaded (|F| = {base:.3g} N at the start, "
                         f"{step:.3g} N more at the end, {first} rest samples); allowed: ≥ 2 "
                         f"samples at ~0 N (below {REST_LEVEL:g}× the push) before the push: the "
                         "tip's rest position is the zero of its displacement")
    last = int(np.searchsorted(t, hold_start))
    hold = f[last:]
    mid = len(hold) // 2
    drift = abs(float(np.mean(hold[mid:]) - np.mean(hold[:mid]))) if len(hold) >= 3 else np.inf
    if len(hold) < 3 or drift > max(HOLD_FRACTION * step, 5.0 * sigma * np.sqrt(4.0 / len(hold))):
        raise ValueError(f"the force series never settles: {len(hold)} samples near the end level, "
                         f"drifting by {drift:.3g} N; "
                         "allowed: ≥ 3 hold samples at the end of the log")
    return float(rest_end), float(t[last])
