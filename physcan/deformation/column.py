"""One block column of U from the probes of one vertex (paper §5, "Estimation").

The m probes of vertex j give P (m, 3) tractions (Pa) and Y (m, N) displacements (m) of N
outputs (3 per free vertex; the probed vertex's own output is the probe tip, the others
range flow). The column X (3, N) solves P X ≈ Y. Four steps, each decided on what carries
information about that step and nothing else:

1. **Rank from the tractions.** Which directions of the column are identifiable is a
   property of P alone: a singular value of P counts if it exceeds ``tau`` times the
   spectral size of the traction noise, σ_p (√m + √3). (The earlier discrepancy test pooled
   the residuals of every output; on an object with a local response most outputs are
   far-field noise, and it kept rank 0 or 1 for well-measured self blocks: on the foam pad
   self-block error 0.61 against the oracle's 0.011.)
2. **Robust probe selection on the outputs that carry signal, then a traction test.**
   Outputs are whitened by their own noise; only those whose RMS over the probes exceeds
   ``SIGNAL_SNR`` noise units take part (the tip and the near field when the response is
   local, most outputs when it is global). FAST-LTS (``lts.py``) runs on them, each output
   weighted by its information, SNR², with subset h = M − ⌈3M/8⌉ (5 of 8, below the
   textbook ⌊(M + 4)/2⌋, so that 3 of 8 spoiled probes are survived: on the foam pad that
   took the recall from 48 % to 99 %). Which probes are spoiled is then decided by what a
   spoiled probe *is* — the surface took another load than the sensor read — not by how
   many of its outputs are off: ``traction_test`` asks whether the tip, the output with
   the most information and the one no flow outlier patch touches, is explained by the
   recorded traction under the column fitted on the LTS subset, a χ²₃ test at false-alarm
   rate ``SPOIL_ALPHA`` with the tip's own noise, the leverage of the probe and the
   sensor's traction noise. (The SNR²-weighted vote it replaces — a probe spoiled when
   more than a quarter of its weighted outputs were outlying — trimmed 2.0 % of the foam
   pad's good probes at flow noise ×0.5, where a flow patch over the near field carries a
   large weight. Testing the traction on every signal output instead, with a Huber fit of
   the traction that explains them, trimmed 17–27 %: on the pad's side faces the flow near
   the probe is not proportional to the recorded traction even for good probes, so only
   the tip carries a clean test.) A probe whose flow is partly wrong is kept; its bad
   entries go in step 3.
3. **Single bad entries** (flow outlier patches) are dropped by their whitened deleted
   residual (beyond ``ENTRY_REJECT`` σ), at most ``ENTRY_PASSES`` per output. An output
   seen by fewer than rank + ``MIN_EXTRA_ROWS`` kept probes is left unestimated (NaN, then
   filled): an exact fit through 3 probes passes its noise and any outlier patch straight
   into the column (foam pad, 3 of 8 spoiled: whole-column error 1.64 with 0 extra rows,
   0.25 with 2).
4. **Per-output noise and shrinkage.** Each output's noise σ_o is its own residual
   variance (m − k degrees of freedom) pooled with the vertex's robust flow-noise level
   (``PRIOR_DOF`` pseudo-observations). Each group of outputs is then shrunk by the
   positive-part James–Stein factor max(0, 1 − (d − 2)/T), T the group's fitted signal
   energy in its own noise units and d = 3k × its outputs (James & Stein 1961; Efron &
   Morris 1973). A self block a hundred noise units strong keeps factor ≈ 1, whatever the
   far field does; outputs at the noise level go to (near) zero instead of adding noise.
   The groups (``fit.py``) are rings of distance from the probed vertex
   (``distance_rings``): the self vertex, its one- and two-rings, then rings widening by
   √2 — outputs of like expected size, since a response decays with distance, so a ring
   whose whole signal is below its noise goes to zero, where per-vertex groups each kept a
   little noise. T uses 1/σ̂² (ν − 2)/ν, the unbiased inverse of a variance with ν degrees
   of freedom (without it a pure-noise ring of 15 dof kept a sixth of its noise). On the
   foam pad, whole probed columns at flow noise ×4 0.520 against 0.656 per vertex (the
   floor "exact near field, zero beyond" is 0.523), at the base noise 0.233 against 0.253,
   at ×0.5 0.173 against 0.164 (without the ν correction 0.507 / 0.238 / 0.180; one-edge
   rings 0.512 / 0.238 / 0.179; vertex then ring factors 0.573 at ×4). Refitting the
   weak rings (factor < ½) on flow averaged over each vertex's one-ring measured 0.504 at
   ×4 but 0.185 at ×0.5, averaging every output beyond two edges 0.429 and 0.212: not
   taken, a smoothness prior that adapts to the SNR is the next step. Per-vertex James–Stein
   had measured best of the per-vertex rules (base scan, observed entries 0.424 against
   0.440 for ``shrink="hard"``, keep or zero at the χ²_d 99 % point, and 0.444 for
   ``"none"``).
"""
from __future__ import annotations

import numpy as np
from scipy.stats import chi2

from .lts import lts_subset
from .tsvd import tsvd_solve

SIGNAL_SNR = 3.0        # outputs at least this many noise units (RMS over probes) select probes
MAX_SIGNAL = 300        # the strongest outputs used for probe selection, at most (speed)
ENTRY_REJECT = 5.0      # whitened deleted residual beyond which one entry is dropped
ENTRY_PASSES = 2        # at most this many entries dropped per output
PRIOR_DOF = 10.0        # pseudo-observations of the pooled flow noise in each output's σ
NOISE_FLOOR = 1e-6      # relative to the column's largest displacement: float32 resolution
MIN_EXTRA_ROWS = 2      # probes beyond the rank an output needs to be estimated (else NaN, filled)
SPOIL_ALPHA = 1e-3      # false-alarm rate of the traction test (a good probe called spoiled)


def traction_rank(P: np.ndarray, sigma_p: float, tau: float = 3.0) -> int:
    """Identifiable directions k ∈ {0…3} of P (m, 3) Pa against traction noise σ_p (Pa)."""
    s = np.linalg.svd(np.asarray(P, dtype=np.float64), compute_uv=False)
    return int(np.sum(s > tau * float(sigma_p) * (np.sqrt(len(P)) + np.sqrt(3)) + 1e-300))


def _solve(P, Y, sigma_p, rank):
    """X (3, N) per observation pattern at ``rank``; NaN for outputs seen in fewer than
    max(3, rank + ``MIN_EXTRA_ROWS``) probes."""
    X = np.full((3, Y.shape[1]), np.nan)
    obs = np.isfinite(Y)
    keys = np.packbits(obs, axis=0).T
    _, grp = np.unique(keys, axis=0, return_inverse=True)
    grp = grp.ravel()
    for g in np.unique(grp):
        cols = np.flatnonzero(grp == g)
        rows = np.flatnonzero(obs[:, cols[0]])
        if len(rows) >= max(3, rank + MIN_EXTRA_ROWS):
            X[:, cols] = tsvd_solve(P[rows], Y[np.ix_(rows, cols)], sigma_p, rank=rank)[0]
    return X


def _pooled_scale(P, Y, sigma_y):
    """σ (N,) m: ``sigma_y`` where given, else the robust scale of this vertex's plain
    least-squares residuals over every output without a given noise (leverage corrected)."""
    sig = np.array(sigma_y, dtype=np.float64)
    unknown = ~np.isfinite(sig)
    common = np.all(np.isfinite(Y), axis=0) & unknown
    if unknown.any():
        s0 = np.nan
        if common.sum() and len(P) > 3:
            E = Y[:, common] - P @ np.linalg.lstsq(P, Y[:, common], rcond=None)[0]
            s0 = 1.4826 * float(np.median(np.abs(E))) * np.sqrt(len(P) / (len(P) - 3))
        sig[unknown] = s0 if np.isfinite(s0) else np.nanmedian(np.abs(Y))
    return sig


def traction_test(P, Z, keep, sigma_p, alpha=SPOIL_ALPHA, passes=3):
    """Probes (M,) bool whose outputs Z (M, N ≥ 3), whitened, are explained by their
    recorded tractions P (M, 3) Pa (step 2; ``select_probes`` passes the tip).

    A spoiled probe (slip, bad contact) is one whose surface took another load than the
    sensor read, so its outputs are explained by some other traction p̂_m = Z_m X⁺, X (3, N)
    the column fitted on ``keep``. The probe is spoiled when Δ = p̂_m − P_m is significant
    against its covariance (1 ± h_m)(X Xᵀ)⁻¹ + σ_p² I — the outputs' unit noise through X,
    the leverage h_m with the sign of whether m helped fit X, and the sensor's traction
    noise ``sigma_p`` (Pa) —: Δᵀ C⁻¹ Δ beyond the χ²₃ quantile 1 − ``alpha``. The threshold
    is a false-alarm rate, not a constant fitted to an object: at α = 10⁻³ one good probe
    in a thousand is trimmed when the noise model holds. Refit on the new set and retest,
    at most ``passes`` times; never fewer than 4 kept. ``keep`` unchanged where X has rank < 3.
    """
    keep = keep.copy()
    crit = chi2.ppf(1.0 - alpha, 3)
    for _ in range(passes):
        X = np.linalg.pinv(P[keep]) @ Z[keep]
        G = X @ X.T
        if np.linalg.matrix_rank(G) < 3:
            return keep
        Ginv = np.linalg.inv(G)
        D = np.linalg.solve(G, X @ Z.T).T - P
        lev = np.einsum("mi,ij,mj->m", P, np.linalg.pinv(P[keep].T @ P[keep]), P)
        lev = np.where(keep, -np.minimum(lev, 0.95), lev)
        d2 = np.array([D[m] @ np.linalg.solve((1 + lev[m]) * Ginv + sigma_p ** 2 * np.eye(3), D[m])
                       for m in range(len(P))])
        new = d2 <= crit
        if new.sum() < 4:
            new = np.zeros(len(P), dtype=bool)
            new[np.argsort(d2)[:4]] = True
        if np.array_equal(new, keep):
            break
        keep = new
    return keep


def select_probes(P, Y, sigma, *, seed=0, sigma_p=None, tip=None):
    """Kept probes (m,) bool: LTS on the whitened outputs that carry signal (step 2), then
    the traction test (``traction_test``) on the ``tip`` outputs (N,) bool, the probe's own
    with a known noise, and the traction noise ``sigma_p`` (Pa); without them, the LTS's
    own SNR²-weighted reweighting (``lts.reweight``)."""
    common = np.flatnonzero(np.all(np.isfinite(Y), axis=0))
    if len(P) < 4 or not len(common):
        return np.ones(len(P), dtype=bool)
    Z = Y[:, common] / sigma[common]
    snr = np.sqrt(np.median(Z * Z, axis=0))
    order = np.argsort(-snr)
    sel = order[: max(3, min(MAX_SIGNAL, int(np.sum(snr > SIGNAL_SNR))))]
    M = len(P)
    h = max(4, M - (3 * M + 7) // 8)                # 5 of 8: survives 3 spoiled (see step 2)
    if sigma_p is None or tip is None:
        return lts_subset(P, Z[:, sel], h=h, seed=seed, weights=snr[sel] ** 2, scale=1.0)
    keep = lts_subset(P, Z[:, sel], h=h, seed=seed, weights=snr[sel] ** 2, scale=1.0, refine=False)
    return traction_test(P, Y[:, tip] / sigma[tip], keep, float(sigma_p))


def _reject_entries(P, Y, X, sigma, rank, sigma_p):
    """Drop single entries far off the fit (step 3), in place; returns (X, n dropped)."""
    lev = np.einsum("mi,ij,mj->m", P, np.linalg.pinv(P.T @ P), P)
    n_bad = 0
    for _ in range(ENTRY_PASSES):
        D = (Y - P @ np.nan_to_num(X)) / np.maximum(1.0 - lev, 0.05)[:, None] / sigma
        fin = np.isfinite(D) & np.isfinite(X)[0][None]
        if not fin.any():
            break
        scale = max(1.4826 * float(np.median(np.abs(D[fin]))), 1.0)
        A = np.where(fin, np.abs(D), 0.0)
        worst = np.argmax(A, axis=0)
        cols = np.flatnonzero(A[worst, np.arange(A.shape[1])] > ENTRY_REJECT * scale)
        if not len(cols):
            break
        Y[worst[cols], cols] = np.nan
        n_bad += len(cols)
        X = _solve(P, Y, sigma_p, rank)
    return X, n_bad


def _output_noise(P, Y, X, prior, rank):
    """σ_o (N,) m, each output's residual variance pooled with its prior, and its degrees
    of freedom ν (N,) (step 4)."""
    E = np.where(np.isfinite(Y), Y - P @ np.nan_to_num(X), 0.0)
    dof = np.maximum(np.isfinite(Y).sum(0) - rank, 0) + PRIOR_DOF
    return np.sqrt((np.sum(E * E, axis=0) + PRIOR_DOF * prior ** 2) / dof), dof


def shrink_blocks(P, Y, X, sigma, rank, groups, method="js", dof=None):
    """X (3, N) with each output group's coefficients shrunk by its own SNR (step 4).
    ``dof`` (N,): the degrees of freedom ν of each σ; 1/σ̂² overstates 1/σ² by ν/(ν − 2)
    on average, which alone kept a sixth of a pure-noise ring (15 dof) — corrected."""
    if method == "none" or rank == 0:
        return X
    obs = np.isfinite(Y)
    F = np.where(obs, P @ np.nan_to_num(X), 0.0)
    unbiased = 1.0 if dof is None else np.maximum(dof - 2.0, 0.0) / dof
    T = np.bincount(groups, weights=np.sum(F * F, axis=0) / sigma ** 2 * unbiased)
    d = rank * np.bincount(groups, weights=np.isfinite(X[0]))      # estimated outputs only
    if method == "js":
        factor = np.maximum(0.0, 1.0 - np.maximum(d - 2, 0) / np.maximum(T, 1e-300))
    elif method == "hard":
        factor = (T > chi2.ppf(0.99, np.maximum(d, 1))).astype(np.float64)
    else:
        raise ValueError(f"shrink={method!r}; allowed: 'js', 'hard' or 'none'")
    return X * factor[groups][None]


def distance_rings(distance: np.ndarray, edge: float) -> np.ndarray:
    """Shrinkage group (n,) int of each output vertex at ``distance`` (n,) m from the probed
    vertex: rings one mean ``edge`` (m) wide out to two edges (the self vertex alone, then
    the one- and two-rings), then widening by √2 per ring (step 4)."""
    r = np.floor(np.asarray(distance, dtype=np.float64) / float(edge) + 0.5).astype(np.int64)
    far = 2 + np.floor(2.0 * np.log2(np.maximum(r, 2) / 2.0)).astype(np.int64)
    return np.where(r <= 2, r, far)


def fit_column(P: np.ndarray, Y: np.ndarray, sigma_p: float, sigma_y=None, *, seed: int = 0,
               robust: bool = True, shrink: str = "js", groups=None) -> dict:
    """The block column X (3, N) of one probed vertex and how it was found.

    Parameters
    ----------
    P : (m, 3) Pa, tractions of the probes of one vertex
    Y : (m, N) m, displacements of the N outputs (NaN = unobserved)
    sigma_p : Pa, traction noise per component of one probe
    sigma_y : (N,) m, known noise per output (NaN = estimate from the data), e.g. the tip
    robust : probe selection and entry rejection (False: least squares over everything)
    shrink : "js", "hard" or "none" (see module docstring)
    groups : (N,) int ≥ 0, the unit of shrinkage of each output (default o // 3: its
        vertex; ``fit.py`` passes ``distance_rings``)

    Returns
    -------
    dict with ``X`` (3, N) (NaN where not estimable), ``keep`` (m,) bool, ``rank``,
    ``rejected`` (entries dropped) and ``sigma`` (N,) m (each output's noise).
    """
    P = np.asarray(P, dtype=np.float64)
    Y = np.array(Y, dtype=np.float64)
    N = Y.shape[1]
    groups = np.arange(N) // 3 if groups is None else np.asarray(groups, dtype=np.int64)
    rank = traction_rank(P, sigma_p)
    prior = _pooled_scale(P, Y, np.full(N, np.nan) if sigma_y is None else sigma_y)
    prior = np.maximum(prior, NOISE_FLOOR * max(float(np.nanmax(np.abs(Y), initial=0.0)), 1e-300))
    tip = None if sigma_y is None else np.isfinite(np.asarray(sigma_y, dtype=np.float64))
    tip = tip if tip is not None and tip.any() else None
    keep = select_probes(P, Y, prior, seed=seed, sigma_p=sigma_p, tip=tip) if robust else np.ones(len(P), dtype=bool)
    Pk, Yk = P[keep], Y[keep]
    X = _solve(Pk, Yk, sigma_p, rank)
    n_bad = 0
    if robust:
        X, n_bad = _reject_entries(Pk, Yk, X, prior, rank, sigma_p)
    sigma, dof = _output_noise(Pk, Yk, X, prior, rank)
    X = shrink_blocks(Pk, Yk, X, sigma, rank, groups, shrink, dof)
    return {"X": X, "keep": keep, "rank": rank, "rejected": n_bad, "sigma": sigma}
