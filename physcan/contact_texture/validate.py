"""Validation by rendering (paper §2, §6): predict held-out rubs from the model alone.

For every rub the plan held out: μ at its vertex against the rub's μ = tan(θ/2) estimate, and
the model's AR power spectrum σ²/|A|² against the rub's μ̃ periodogram (Welch), compared by
the log-spectral distance LSD = sqrt(mean((10 log₁₀ S_model − 10 log₁₀ S_meas)²)) in dB.
"""
from __future__ import annotations

import numpy as np
from scipy import signal

from physcan.contact_texture.ar import ar_spectrum, reflection_to_ar
from physcan.contact_texture.fit import DEFAULT_STEP_M, analyze_rub, holdout_ids


def vertex_model(ct, vertex: int) -> tuple[float, np.ndarray, float]:
    """(μ, AR coefficients (p,), σ) of ``vertex`` in ContactTexture ``ct``."""
    rows = np.flatnonzero(np.asarray(ct.vertex_ids) == vertex)
    if len(rows) == 0:
        raise ValueError(f"vertex {vertex} is not in the contact texture model")
    r = int(rows[0])
    p = int(ct.order[r])
    return float(ct.mu[r]), reflection_to_ar(np.asarray(ct.reflection[r, :p], float)), float(ct.sigma[r])


def log_spectral_distance(mu_tilde, a, sigma) -> float:
    """LSD (dB) between the Welch periodogram of μ̃ (K,) and the AR(a, σ) spectrum."""
    x = np.asarray(mu_tilde, float)
    f, pxx = signal.welch(x, fs=1.0, nperseg=min(32, len(x)), detrend="constant")
    keep = f > 0
    model = ar_spectrum(a, max(sigma, 1e-12), f[keep])
    return float(np.sqrt(np.mean((10 * np.log10(model) - 10 * np.log10(np.maximum(pxx[keep], 1e-30))) ** 2)))


def validate_contact_texture(model, bundle) -> dict:
    """Predict the held-out rubs of ``bundle`` from ``model.contact_texture``.

    Returns
    -------
    dict (JSON-serialisable): n_holdout; mu_abs_err_mean, mu_abs_err_max; lsd_db_mean,
    lsd_db_median; per_rub list of {rub_id, vertex, mu_measured, mu_model, lsd_db}.
    """
    ct = model.contact_texture
    if ct is None:
        raise ValueError("model has no contact_texture to validate")
    if bundle.contact_texture is None:
        raise ValueError("bundle has no contact_texture rubs")
    hold = holdout_ids(bundle.manifest)
    step = float(ct.step) if ct.step > 0 else DEFAULT_STEP_M
    per = []
    for r in bundle.contact_texture.rubs:
        if int(r.rub_id) not in hold:
            continue
        e = analyze_rub(r, bundle.manifest, step)
        mu, a, sg = vertex_model(ct, int(r.vertex))
        per.append({"rub_id": int(r.rub_id), "vertex": int(r.vertex), "mu_measured": e.mu,
                    "mu_model": mu, "lsd_db": log_spectral_distance(e.mu_e - e.mu, a, sg)})
    if not per:
        return {"n_holdout": 0, "per_rub": []}
    err = np.array([abs(p["mu_measured"] - p["mu_model"]) for p in per])
    lsd = np.array([p["lsd_db"] for p in per])
    return {"n_holdout": len(per), "mu_abs_err_mean": float(err.mean()),
            "mu_abs_err_max": float(err.max()), "lsd_db_mean": float(lsd.mean()),
            "lsd_db_median": float(np.median(lsd)), "per_rub": per}
