"""Split one rub record into its forward and reverse strokes and match them point by point.

A rub's samples are calibrated (``calibrate_force``), checked, and given an arc coordinate
s (m) along the planned path polyline (``polyline_project``; a curved plan is followed, not
reduced to its chord). Matched points are the bins [kΔ, (k+1)Δ) of s (Δ the
spatial step, k integer, s = 0 at the planned start) over the stretch both strokes covered; each bin holds the mean forward force f⁺, the
mean reverse force f⁻ and the mean position (paper §6: "at any point along the path, we then
have a force value f⁺ … and another value f⁻").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import savgol_coeffs, savgol_filter

from physcan.bundle.calibration import calibrate_force
from physcan.bundle.keys import probe_position_noise_m

MIN_OVERLAP_FRACTION = 0.5     # of the planned path length
MIN_SAMPLES_PER_BIN = 1
SMOOTH_WINDOW = 21             # samples (21 µm at 10 mm/s and 1 kHz)


@dataclass(frozen=True, eq=False)
class RubSignals:
    """rub_id, vertex; direction (3,) unit chord of the planned path; origin (3,) m path start;
    per sample: s (T,) m, position (T, 3) m, force (T, 3) N, stroke (T,) ±1;
    matched bins: s_bin (K,) m bin centres, x_bin (K, 3) m, f_plus (K, 3) N, f_minus (K, 3) N;
    s_std: m, the standard deviation the encoder noise leaves in the smoothed s."""

    rub_id: int
    vertex: int
    direction: np.ndarray
    origin: np.ndarray
    s: np.ndarray
    position: np.ndarray
    force: np.ndarray
    stroke: np.ndarray
    s_bin: np.ndarray
    x_bin: np.ndarray
    f_plus: np.ndarray
    f_minus: np.ndarray
    s_std: float = 0.0


def _bin_mean(values, idx, n):
    out = np.zeros((n,) + values.shape[1:])
    cnt = np.bincount(idx, minlength=n).astype(np.float64)
    for j in range(values.shape[1]):
        out[:, j] = np.bincount(idx, weights=values[:, j], minlength=n)
    return out / np.maximum(cnt, 1)[:, None], cnt


def polyline_project(path, points, extend: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Arc coordinate s (T,) m and distance (T,) m of each of ``points`` (T, 3) m from its
    nearest point on the polyline ``path`` (P, 3) m.

    s is the arc length from ``path[0]`` to that nearest point; the first and last segments
    are extended past the ends when ``extend`` (s < 0 before the start, s > the length after
    the end). On a straight path s = (x − path[0])·d, d the unit chord.

    Raises
    ------
    ValueError
        If the path has zero length.
    """
    path = np.asarray(path, dtype=np.float64)
    seg = np.diff(path, axis=0)
    length = np.linalg.norm(seg, axis=1)
    keep = length > 1e-12
    start, seg, length = path[:-1][keep], seg[keep], length[keep]
    if len(seg) == 0:
        raise ValueError("the planned path has zero length")
    rel = np.asarray(points, dtype=np.float64)[:, None, :] - start[None]
    u = np.einsum("tjk,jk->tj", rel, seg) / length ** 2
    lo, hi = np.zeros(len(seg)), np.ones(len(seg))
    if extend:
        lo[0], hi[-1] = -np.inf, np.inf
    u = np.clip(u, lo, hi)
    d2 = np.sum((rel - u[..., None] * seg[None]) ** 2, axis=2)
    j = np.argmin(d2, axis=1)
    rows = np.arange(len(j))
    cum = np.concatenate([[0.0], np.cumsum(length)])
    return cum[j] + u[rows, j] * length[j], np.sqrt(d2[rows, j])


def smooth_arc(s) -> np.ndarray:
    """Encoder noise removed from one stroke's arc coordinates s (T,) m, in sample order.

    Encoder noise would blur the Δ bins (an MA part in μ_e that biases a1 up and a2 down);
    a global quadratic s(t) is not enough, because the tip follows the curved, faceted true
    surface (47 µm rms, up to 0.5 mm off on the pot). A Savitzky–Golay filter (order 2,
    ``SMOOTH_WINDOW`` samples) keeps 3 µm rms (Savitzky & Golay 1964)."""
    s = np.asarray(s, dtype=np.float64)
    w = min(SMOOTH_WINDOW, len(s) - (1 - len(s) % 2))
    return savgol_filter(s, w, 2) if w >= 5 else s


def split_rub(rub, manifest: dict, step: float) -> RubSignals:
    """Calibrate and match one RubRecord on bins of width ``step`` (m).

    Raises
    ------
    ValueError
        Naming the rub: NaN/inf in forces or positions, a non-positive normal force, a
        missing stroke, or forward and reverse strokes that do not overlap.
    """
    rid = f"rub {rub.rub_id} (vertex {rub.vertex})"
    if not (np.isfinite(rub.normal_force) and rub.normal_force > 0):
        raise ValueError(f"{rid}: normal_force={rub.normal_force!r} N; must be > 0")
    raw = np.asarray(rub.force_raw, dtype=np.float64)
    pos = np.asarray(rub.position, dtype=np.float64)
    stroke = np.asarray(rub.stroke)
    if raw.ndim != 2 or raw.shape[1] != 6 or len(pos) != len(raw) or len(stroke) != len(raw):
        raise ValueError(f"{rid}: force_raw {raw.shape}, position {pos.shape}, stroke "
                         f"{stroke.shape}; need (T, 6), (T, 3), (T,)")
    if not np.all(np.isfinite(raw)):
        raise ValueError(f"{rid}: force_raw contains NaN or inf at "
                         f"{int(np.sum(~np.isfinite(raw)))} entries; allowed: finite values")
    if not np.all(np.isfinite(pos)):
        raise ValueError(f"{rid}: position contains NaN or inf; allowed: finite values")
    # the bundle records the force on the object; the paper's f is the reaction on the probe
    f = -calibrate_force(raw, manifest)[:, :3]
    fwd, rev = stroke == 1, stroke == -1
    if fwd.sum() < 4 or rev.sum() < 4:
        raise ValueError(f"{rid}: needs a forward (+1) and a reverse (−1) stroke; got "
                         f"{int(fwd.sum())} forward and {int(rev.sum())} reverse samples")
    path = np.asarray(rub.path, dtype=np.float64)
    d = path[-1] - path[0]
    length = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    if not length > 0 or not np.linalg.norm(d) > 0:
        raise ValueError(f"{rid}: planned path has zero length (or ends where it starts)")
    d /= np.linalg.norm(d)
    s = polyline_project(path, pos)[0]
    for m in (fwd, rev):
        s[m] = smooth_arc(s[m])
    if np.median(np.abs(np.linalg.norm(f, axis=1))) < 1e-3 * rub.normal_force:
        raise ValueError(f"{rid}: measured contact force is ~0 N (no contact?)")
    lo = max(s[fwd].min(), s[rev].min())
    hi = min(s[fwd].max(), s[rev].max())
    if hi - lo < MIN_OVERLAP_FRACTION * length:
        raise ValueError(f"{rid}: forward and reverse strokes do not overlap: common stretch "
                         f"{max(hi - lo, 0) * 1e3:.3g} mm of a {length * 1e3:.3g} mm path "
                         f"(need ≥ {MIN_OVERLAP_FRACTION:.0%})")
    lo = np.ceil(lo / step) * step   # bins on the plan's grid s = kΔ from the path start
    nb = max(int(np.floor((hi - lo) / step)), 1)
    edges_lo = lo
    keep = (s >= lo) & (s < lo + nb * step)
    idx = np.clip(((s - edges_lo) / step).astype(np.int64), 0, nb - 1)
    mf = keep & fwd
    mr = keep & rev
    fp, cp = _bin_mean(f[mf], idx[mf], nb)
    fm, cm = _bin_mean(f[mr], idx[mr], nb)
    xb, _ = _bin_mean(pos[keep], idx[keep], nb)
    ok = (cp >= MIN_SAMPLES_PER_BIN) & (cm >= MIN_SAMPLES_PER_BIN)
    sb = lo + (np.arange(nb) + 0.5) * step
    return RubSignals(rub_id=int(rub.rub_id), vertex=int(rub.vertex), direction=d,
                      origin=path[0], s=s, position=pos, force=f, stroke=stroke,
                      s_bin=sb[ok], x_bin=xb[ok], f_plus=fp[ok], f_minus=fm[ok],
                      s_std=probe_position_noise_m(manifest) * float(np.sqrt(np.sum(savgol_coeffs(SMOOTH_WINDOW, 2) ** 2))))
