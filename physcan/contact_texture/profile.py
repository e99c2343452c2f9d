"""A rub's friction profile: the μ of every homogeneous stretch where it was measured (paper §6).

A 10 mm rub that crosses a region boundary measures both sides. ``segment.find_changes``
splits its matched bins at creases and friction steps; each stretch of at least
``PROFILE_MIN_BINS`` bins gives one friction value (the trimmed mean of its per-bin
μ_k = tan(θ_k/2), spikes rejected; the rub's own μ on the stretch the vertex model uses),
the variance of that mean (long-run variance of an AR(1) fitted to μ_k, so a strongly
correlated roughness is not mistaken for precision), its measured normal (mean force
bisector) and its bin positions every ``PROFILE_EVERY`` bins. Active exploration compares
these values between neighbours; the fit takes unrubbed vertices' μ from them.
"""
from __future__ import annotations

import numpy as np

from physcan.contact_texture.friction import trimmed_mean
from physcan.contact_texture.segment import spike_mask

PROFILE_MIN_BINS = 6           # shortest stretch whose friction enters the profile (0.6 mm)
PROFILE_EVERY = 5              # profile points every 5 bins (0.5 mm)


def _mean_variance(x) -> float:
    """Variance of the mean of x (K,) under an AR(1) fitted to it (long-run variance / K)."""
    r = np.asarray(x, float) - np.mean(x)
    v = float(r @ r) / max(len(r) - 1, 1)
    rho = float(np.clip(r[1:] @ r[:-1] / max(r @ r, 1e-300), 0.0, 0.95)) if len(r) > 2 else 0.0
    return v / max(len(r), 1) * (1 + rho) / (1 - rho)


def stretch_profile(sig, mu_k, b, spans, chosen, mu_chosen) -> dict:
    """Friction along a rub: per homogeneous stretch [i0, i1) of at least ``PROFILE_MIN_BINS``
    matched bins, its μ (trimmed mean of the per-bin μ_k; the rub's μ on the ``chosen``
    stretch), the variance of that mean, its mean bisector normal, and every
    ``PROFILE_EVERY``-th bin position. Returns arrays over those points: points (M, 3) m,
    mu (M,), var (M,), normal (M, 3), stretch (M,) index into ``spans``, chosen (M,) bool."""
    out = {k: [] for k in ("points", "mu", "var", "normal", "stretch", "chosen")}
    for j, (i0, i1) in enumerate(spans):
        if i1 - i0 < PROFILE_MIN_BINS:
            continue
        m = mu_k[i0:i1]
        ok = ~spike_mask(m)
        mu = mu_chosen if (i0, i1) == chosen else trimmed_mean(m[ok])
        nrm = np.mean(b[i0:i1][ok], axis=0)
        pts = sig.x_bin[i0:i1][ok][PROFILE_EVERY // 2::PROFILE_EVERY]
        out["points"].append(pts)
        for key, val in (("mu", mu), ("var", _mean_variance(m[ok])), ("stretch", j),
                         ("chosen", (i0, i1) == chosen)):
            out[key].append(np.full(len(pts), val))
        out["normal"].append(np.repeat((nrm / max(np.linalg.norm(nrm), 1e-30))[None], len(pts), axis=0))
    if not out["points"]:
        return {"points": np.zeros((0, 3)), "mu": np.zeros(0), "var": np.zeros(0),
                "normal": np.zeros((0, 3)), "stretch": np.zeros(0, int), "chosen": np.zeros(0, bool)}
    return {k: np.concatenate(v) for k, v in out.items()}
