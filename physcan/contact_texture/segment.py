"""Robust rub segmentation: creases, friction steps and spikes within one rub.

A 10 mm rub on a scanned object can cross a crease (the rim, a foot edge) or a region
boundary (glazed μ 0.09 → unglazed 0.5). A single smooth normal model n(s) and one AR
process then no longer describe the rub: the normal fit fails at the crease, μ_e shows a
step and a spike there, and the AR fit turns them into a huge σ. This module splits a rub's
matched bins into homogeneous stretches before the paper's per-rub estimation (§6):

1. **Creases**: the bisector b_k = f⁺/|f⁺| + f⁻/|f⁻| points along the true normal at every
   bin, whatever μ is. A crease shows as an angle between the median bisectors of the
   ``WINDOW`` bins before and after a bin larger than ``CREASE_DEG`` (a smooth surface turns
   by ~1° per mm on the pot).
2. **Friction steps**: the per-bin μ_k = tan(θ_k/2) (normal-free, ≈ μ_e at the bin) is
   modelled on each stretch as an AR(1) with its own mean and innovation variance; a split
   is kept when the Gaussian likelihood-ratio gain exceeds ``STEP_PENALTY``·ln K (a BIC-like
   penalty for 3 parameters and a location) and the two sides differ in practice (|Δμ| >
   ``STEP_MIN_MU`` or innovation variance ratio > ``STEP_MIN_VAR_RATIO``). Binary
   segmentation (Scott & Knott 1974; Killick & Eckley, *changepoint*, 2014).
3. **Spikes**: a value further than ``SPIKE_K`` robust standard deviations (1.4826·MAD of
   the residual about a running median of ``SPIKE_WINDOW`` bins) from that running median
   is rejected (Hampel filter; Pearson et al. 2016, "Generalized Hampel filters").

Limits: a crease or step closer than ``MIN_SIDE_BINS`` bins to a rub end is not detected
(the spike filter handles the few bins there); steps smaller than ~3× the roughness of the
rougher side are indistinguishable from roughness in one rub.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

WINDOW = 10               # bins each side for the crease test (1 mm at Δ = 0.1 mm)
MIN_SIDE_BINS = 6         # shortest stretch a change point may leave on either side
CREASE_DEG = 5.0
STEP_PENALTY = 6.0
STEP_MIN_MU = 0.015
STEP_MIN_VAR_RATIO = 6.0
SPIKE_K = 6.0
SPIKE_WINDOW = 9
GUARD_BINS = 1            # bins dropped on each side of a change point (a bin straddling it)
MAX_CHANGES = 4
_VAR_FLOOR = 1e-10


@dataclass(frozen=True)
class Change:
    """A change point inside a rub: ``index`` (first bin of the right side), ``s`` (m),
    ``kind`` "crease" | "mu_step", ``size`` (degrees for a crease, |Δμ| for a step),
    ``mu_left``/``mu_right`` median μ_k either side."""

    index: int
    s: float
    kind: str
    size: float
    mu_left: float
    mu_right: float

    def as_dict(self) -> dict:
        return {"s_m": float(self.s), "kind": self.kind, "size": float(self.size),
                "mu_left": float(self.mu_left), "mu_right": float(self.mu_right)}


def _unit(v):
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-30)


def bisectors(f_plus, f_minus) -> np.ndarray:
    """Unit bisectors (K, 3) of the forward (K, 3) and reverse (K, 3) force directions."""
    return _unit(_unit(np.asarray(f_plus, float)) + _unit(np.asarray(f_minus, float)))


def _median_dir(m):
    return _unit(np.median(m, axis=0))


def _best_crease(m, lo, hi):
    best = (0.0, -1)
    for k in range(lo + MIN_SIDE_BINS, hi - MIN_SIDE_BINS + 1):
        a = _median_dir(m[max(lo, k - WINDOW):k])
        b = _median_dir(m[k:min(hi, k + WINDOW)])
        ang = float(np.degrees(np.arccos(np.clip(a @ b, -1.0, 1.0))))
        if ang > best[0]:
            best = (ang, k)
    ang, k0 = best
    if k0 > 0:   # the median test plateaus for ±WINDOW/2 bins: place the cut at the peak of the mean test
        def mean_angle(k):
            a = _unit(np.mean(m[max(lo, k - WINDOW):k], axis=0))
            b = _unit(np.mean(m[k:min(hi, k + WINDOW)], axis=0))
            return float(a @ b)
        near = range(max(lo + MIN_SIDE_BINS, k0 - WINDOW // 2), min(hi - MIN_SIDE_BINS, k0 + WINDOW // 2) + 1)
        k0 = min(near, key=mean_angle)
    return ang, k0


def _ar1_costs(x, ks):
    """For each split k in ``ks``: (−2 log-likelihood of x[:k], of x[k:]) under AR(1) with its
    own mean and innovation variance, up to constants, and the two innovation variances.
    Closed-form least squares from prefix sums (x (N,), regressions y_t = c + a y_{t−1})."""
    y, z = x[1:], x[:-1]
    P = [np.concatenate([[0.0], np.cumsum(v)]) for v in (np.ones_like(y), y, z, y * y, z * z, y * z)]

    def rss(i, j):   # regression rows t = i … j−1 of (y, z), vectorised over arrays i, j
        n, sy, sz, syy, szz, syz = (p[j] - p[i] for p in P)
        vzz = szz - sz * sz / n
        vyz = syz - sy * sz / n
        r = syy - sy * sy / n - np.where(vzz > 1e-300, vyz * vyz / np.maximum(vzz, 1e-300), 0.0)
        v = np.maximum(r, 0.0) / n
        return n * np.log(np.maximum(v, _VAR_FLOOR)), v

    ks = np.asarray(ks)
    N = len(y)
    cl, vl = rss(np.zeros_like(ks), ks - 1)
    cr, vr = rss(ks, np.full_like(ks, N))
    whole, _ = rss(np.array([0]), np.array([N]))
    return whole[0], cl, cr, vl, vr


def _best_step(mu, lo, hi):
    x = mu[lo:hi]
    ks = np.arange(MIN_SIDE_BINS, len(x) - MIN_SIDE_BINS + 1)
    if len(ks) == 0:
        return -np.inf, -1, 0.0, 1.0
    whole, cl, cr, vl, vr = _ar1_costs(x, ks)
    gain = whole - cl - cr
    j = int(np.argmax(gain))
    k = int(ks[j])
    ratio = max(vl[j], vr[j], _VAR_FLOOR) / max(min(vl[j], vr[j]), _VAR_FLOOR)
    return float(gain[j]), lo + k, abs(float(np.median(x[:k]) - np.median(x[k:]))), float(ratio)


def find_changes(s_bin, mu_k, b) -> list[Change]:
    """Change points (sorted by index) of one rub's matched bins: s_bin (K,) m, per-bin μ_k
    (K,), bisectors b (K, 3). See the module docstring for the tests and thresholds."""
    mu_k = np.asarray(mu_k, float)
    K = len(mu_k)
    cuts: list[tuple[int, str, float]] = []
    todo = [(0, K)]
    while todo and len(cuts) < MAX_CHANGES:   # creases first: they also move μ_k's noise
        lo, hi = todo.pop()
        if hi - lo < 2 * MIN_SIDE_BINS:
            continue
        ang, k = _best_crease(b, lo, hi)
        if k > 0 and ang > CREASE_DEG:
            cuts.append((k, "crease", ang))
            todo += [(lo, k), (k, hi)]
    bounds = [0] + sorted(c[0] for c in cuts) + [K]
    todo = list(zip(bounds[:-1], bounds[1:]))
    while todo and len(cuts) < MAX_CHANGES:
        lo, hi = todo.pop()
        if hi - lo < 2 * MIN_SIDE_BINS + 2:
            continue
        gain, k, dmu, ratio = _best_step(mu_k, lo, hi)
        if (k > 0 and gain > STEP_PENALTY * np.log(hi - lo)
                and (dmu > STEP_MIN_MU or ratio > STEP_MIN_VAR_RATIO)):
            cuts.append((k, "mu_step", dmu))
            todo += [(lo, k), (k, hi)]
    cuts.sort()
    bounds = [0] + [c[0] for c in cuts] + [K]
    out = []
    for j, (k, kind, size) in enumerate(cuts):
        left, right = mu_k[bounds[j]:k], mu_k[k:bounds[j + 2]]
        out.append(Change(index=int(k), s=float(0.5 * (s_bin[k - 1] + s_bin[k])), kind=kind,
                          size=float(size), mu_left=float(np.median(left)),
                          mu_right=float(np.median(right))))
    return out


def stretches(K: int, changes) -> list[tuple[int, int]]:
    """Bin ranges [i0, i1) between change points, ``GUARD_BINS`` trimmed at each inner cut."""
    cuts = [c.index for c in changes]
    lo = [0] + [c + GUARD_BINS for c in cuts]
    hi = [c - GUARD_BINS for c in cuts] + [K]
    return [(a, b) for a, b in zip(lo, hi) if b > a]


def spike_mask(x, k: float = SPIKE_K, window: int = SPIKE_WINDOW, floor: float = 1e-4) -> np.ndarray:
    """True where x (K,) is a spike: |x − running median| > k · 1.4826 · MAD of that residual
    (robust σ, floored at ``floor``, the same unit as x)."""
    x = np.asarray(x, float)
    K = len(x)
    if K < 3:
        return np.zeros(K, bool)
    h = window // 2
    pad = np.pad(x, h, mode="reflect") if K > h else np.pad(x, h, mode="edge")
    med = np.median(np.lib.stride_tricks.sliding_window_view(pad, 2 * h + 1), axis=1)[:K]
    r = x - med
    scale = max(1.4826 * float(np.median(np.abs(r - np.median(r)))), floor)
    return np.abs(r) > k * scale
