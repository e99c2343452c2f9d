"""Nonlinear refinement of shared poles by variable projection (after the matrix pencil).

The banded pencil (``pencil.py``) sees each mode through a demodulating FIR filter, so
modes outside the band leak in at the filter's stop-band level (−110 dB) and bias the
poles by ~1e-7 relative even on clean data. This step minimises the full-band,
unfiltered least-squares misfit of all K recordings at once,

    C(s) = Σ_k ‖y_k − A(s) x_k‖²,   A(s) = [Im e^{s t}, Re e^{s t}, hum lines],

over the N shared poles s_n = −d_n + iω_n, the amplitudes x_k being eliminated by linear
least squares (variable projection: Golub & Pereyra, SIAM J. Numer. Anal. 10, 1973, with
Kaufman's Jacobian, BIT 15, 1975) and the poles moved by Levenberg–Marquardt (Moré 1978
scaling). For white Gaussian noise this is the maximum-likelihood estimate (it attains the
Cramér–Rao bound); for the colored room noise it is close to it, each pole being fixed by
the data near its own frequency where the noise is locally white.

Cost. Every recording's Jacobian is F D_k with F = [Im(t e^{st}), Re(t e^{st})] (T, 2N)
shared and D_k a 2×2-block diagonal matrix of its amplitudes, so the normal equations
Σ_k D_kᵀ Fᵀ(I − P_A) F D_k need only the (2N, 2N) Gram of the projected F and the (N, N)
Grams of the amplitudes: O(T N² + T N K) per iteration, never a (K·T, 2N) Jacobian.

Near-degenerate pairs (``split_poles``): a single pole fitted to two modes closer than a
linewidth but with different shapes over the object (the sin/cos pair of an axisymmetric
body) leaves a residual along ∂/∂s e^{st} = t e^{st} whose per-vertex projections do not
cancel; when their energy stands far above the noise (a χ² test with 2K degrees of
freedom) the pole is split in two and re-refined, and the split is kept only if the misfit
drops by more than a minimum-description-length penalty.

Limits: poles that would move by more than d/4 in ω (Δf > d/8π, an eighth of a linewidth)
or 50 % in d, turn unstable or leave ``f_range`` are returned unrefined (counted in the
diagnostics): the refinement polishes the pencil's poles, it does not search. The misfit is
unweighted, so colored noise is treated as locally white (see above).
"""
from __future__ import annotations

import numpy as np
from scipy.linalg import qr as _qr


def _design(t, s_modes, lines_hz):
    E = np.exp(np.outer(t, np.concatenate([s_modes, 2j * np.pi * np.asarray(lines_hz, float)])))
    return E, np.concatenate([E.imag, E.real], axis=1)


def _project(t, s, lines_hz, Yt):
    """Q (T, 2M) orthonormal basis of A, amplitudes X (2M, K), residual (T, K), cost."""
    E, A = _design(t, s, lines_hz)
    scale = np.maximum(np.linalg.norm(A, axis=0), 1e-300)
    Q, R = _qr(A / scale, mode="economic", check_finite=False)   # scipy's: 3× numpy's here
    QtY = Q.T @ Yt
    X = np.linalg.lstsq(R, QtY, rcond=None)[0] / scale[:, None]
    res = Yt - Q @ QtY
    return E, Q, X, res, float(np.sum(res * res))


def _normal_equations(t, E, Q, X, res, N):
    """Gauss–Newton normal matrix (2N, 2N) and right-hand side (2N,), params [σ_1..σ_N, ω_1..ω_N]."""
    M = E.shape[1]
    G = t[:, None] * E[:, :N]
    F = np.concatenate([G.imag, G.real], axis=1)                   # (T, 2N)
    Fp = F - Q @ (Q.T @ F)
    H = Fp.T @ Fp
    P = F.T @ res                                                  # (2N, K); res ⊥ range(Q)
    a, b = X[:N], X[M:M + N]                                       # Re c, Im c (N, K)
    U = np.concatenate([a, -b])                                    # coefficients on Im G
    V = np.concatenate([b, a])                                     # coefficients on Re G
    t2 = lambda B: np.tile(B, (2, 2))                              # noqa: E731
    JTJ = (t2(H[:N, :N]) * (U @ U.T) + t2(H[:N, N:]) * (U @ V.T)
           + t2(H[N:, :N]) * (V @ U.T) + t2(H[N:, N:]) * (V @ V.T))
    g = np.sum(U * np.tile(P[:N], (2, 1)) + V * np.tile(P[N:], (2, 1)), axis=1)
    return JTJ, g, H, P, U, V


def _levenberg_marquardt(Yt, t, s, lines_hz, max_iter, rtol, cost_tol=0.0):
    N = len(s)
    E, Q, X, res, cost = _project(t, s, lines_hz, Yt)
    floor = 1e-28 * float(np.sum(Yt * Yt))                         # rounding level of the misfit
    lam, it, accepted = 1e-6, 0, 0
    while it < max_iter and N and cost > floor:
        it += 1
        JTJ, g, *_ = _normal_equations(t, E, Q, X, res, N)
        D = np.sqrt(np.maximum(np.diag(JTJ), 1e-300))
        Js = JTJ / np.outer(D, D)
        gs = g / D
        done = False
        for _ in range(8):
            y = np.linalg.lstsq(Js + lam * np.eye(2 * N), gs, rcond=None)[0]
            delta = y / D
            step = np.max(np.abs(delta[:N] + 1j * delta[N:]) / np.maximum(-s.real, 1e-12))
            pred = float(2 * y @ gs - y @ Js @ y)                  # Gauss–Newton predicted decrease
            if pred <= max(1e-13 * cost, cost_tol) or step < rtol:
                done = True                                        # converged to rounding
                break
            s_new = s + delta[:N] + 1j * delta[N:]
            if np.any(s_new.real >= 0):                            # unstable: e^{st} would overflow
                lam *= 10
                continue
            E2, Q2, X2, res2, cost2 = _project(t, s_new, lines_hz, Yt)
            if cost2 < cost:
                s, E, Q, X, res = s_new, E2, Q2, X2, res2
                done = cost - cost2 <= max(1e-12 * cost, cost_tol)
                cost = cost2
                lam = max(lam / 10, 1e-12)
                accepted += 1
                break
            lam *= 10
        else:
            done = True
        if done:
            break
    return s, cost, it, accepted, (E, Q, X, res)


def refine_poles(Y: np.ndarray, t: np.ndarray, poles: np.ndarray, lines_hz=np.zeros(0), *,
                 f_range=(0.0, np.inf), max_iter: int = 30, rtol: float = 1e-12,
                 cost_tol: float = 0.0) -> tuple[np.ndarray, dict]:
    """Refine shared poles by variable projection (module docstring).

    Parameters
    ----------
    Y : (K, T) Pa, recordings from the onset; t : (T,) s, their times
    poles : (N,) complex 1/s, starting poles −d + 2πi f (e.g. from ``pencil_poles``)
    lines_hz : (Lh,) Hz undamped nuisance lines (hum), fitted but not moved
    f_range : (lo, hi) Hz; a refined pole outside it is reverted
    cost_tol : Pa², stop once a step lowers the misfit by less than this (e.g. a hundredth of
        one sample's noise variance: a smaller decrease moves the poles far below their
        Cramér–Rao bound); 0: iterate to rounding

    Returns
    -------
    poles (N,) complex 1/s, sorted by frequency, and diagnostics (iterations, reverted count,
    relative cost before/after).
    """
    Yt = np.ascontiguousarray(np.atleast_2d(np.asarray(Y, np.float64)).T)
    s0 = np.asarray(poles, np.complex128)
    if s0.size == 0:
        return s0, {"refine_iterations": 0, "refine_reverted": 0}
    _, _, _, _, c0 = _project(t, s0, lines_hz, Yt)
    s, c1, it, acc, _ = _levenberg_marquardt(Yt, t, s0, lines_hz, max_iter, rtol, cost_tol)
    d0 = -s0.real
    bad = ((np.abs(s.imag - s0.imag) > 0.25 * d0) | (np.abs(s.real - s0.real) > 0.5 * d0) | (s.real >= 0)
           | (s.imag / (2 * np.pi) < f_range[0]) | (s.imag / (2 * np.pi) > f_range[1]))
    if bad.any():
        s = np.where(bad, s0, s)
    order = np.argsort(s.imag)
    ny = max(float(np.sum(Yt * Yt)), 1e-300)
    return s[order], {"refine_iterations": int(it), "refine_steps_accepted": int(acc),
                      "refine_reverted": int(bad.sum()), "refine_rel_cost_before": c0 / ny,
                      "refine_rel_cost_after": (c1 if not bad.any() else _project(t, s, lines_hz, Yt)[4]) / ny}


def split_poles(Y: np.ndarray, t: np.ndarray, poles: np.ndarray, noise_var, lines_hz=np.zeros(0), *,
                f_range=(0.0, np.inf), z: float = 20.0, max_iter: int = 30,
                max_candidates: int | None = None, cost_tol: float = 0.0) -> tuple[np.ndarray, dict]:
    """Split poles that hide a near-degenerate pair (module docstring).

    Each candidate is tested locally, on its own fitted component plus the global residual
    (the other modes held at their fit: a (T, 4) problem); the accepted pairs then enter
    one joint ``refine_poles`` run with all the poles.

    Parameters
    ----------
    noise_var : callable f (Hz) → per-sample noise variance (Pa²) of the rows of Y
    z : a pole is a candidate when the residual energy along its per-vertex derivative directions exceeds σ²(2K + z·√(4K))
    max_candidates : test only this many candidates, those farthest above that threshold
        (None: all; bounds the cost on recordings with hundreds of partials)

    Returns
    -------
    poles (N',) complex 1/s with N' ≥ N, and diagnostics (candidates, splits kept).
    """
    Yt = np.ascontiguousarray(np.atleast_2d(np.asarray(Y, np.float64)).T)
    s = np.asarray(poles, np.complex128)
    T, K = Yt.shape
    info = {"split_candidates_hz": [], "split_kept_hz": []}
    if s.size == 0:
        return s, info
    N = len(s)
    E, Q, X, res, _ = _project(t, s, lines_hz, Yt)
    _, _, H, P, _, _ = _normal_equations(t, E, Q, X, res, N)
    M = E.shape[1]
    var = np.maximum(noise_var(s.imag / (2 * np.pi)), 1e-300)
    stat = np.array([float(np.sum(P[[n, N + n]] * np.linalg.lstsq(H[np.ix_([n, N + n], [n, N + n])],
                                                                   P[[n, N + n]], rcond=None)[0]))
                     for n in range(N)])
    excess = stat / (var * (2 * K + z * np.sqrt(4 * K)))
    cand = np.flatnonzero(excess > 1)
    if max_candidates is not None and len(cand) > max_candidates:
        cand = np.sort(cand[np.argsort(-excess[cand])[:max_candidates]])
    info["split_candidates_hz"] = [float(x) for x in s.imag[cand] / (2 * np.pi)]
    pairs = {}
    for n in cand:
        own = np.outer(E[:, n].imag, X[n]) + np.outer(E[:, n].real, X[M + n])
        d = -s[n].real
        n_loc = min(T, int(np.searchsorted(t, t[0] + 10.0 / d)) + 1)   # the mode has decayed by e^-10
        y_loc = (res + own)[:n_loc]                                # this mode + what is unexplained
        t_loc = t[:n_loc]
        cost1 = _project(t_loc, s[n:n + 1], (), y_loc)[4]
        trial = s[n] + np.array([-0.15j, 0.15j]) * d
        pair, cost2, *_ = _levenberg_marquardt(y_loc, t_loc, trial, (), min(max_iter, 20), 1e-9, cost_tol)
        ok = (np.all(pair.real < 0) and abs(pair[0] - pair[1]) > 1e-3 * d and np.all(np.abs(pair - s[n]) < d)
              and np.all((pair.imag / (2 * np.pi) >= f_range[0]) & (pair.imag / (2 * np.pi) <= f_range[1])))
        # MDL: 2 pole parameters + 2K amplitudes, each worth ½·log T nats of a σ²-scaled misfit
        if ok and (cost1 - cost2) / var[n] > (2 * K + 2) * np.log(n_loc):
            pairs[int(n)] = pair
    if not pairs:
        return s, info
    trial = np.concatenate([np.delete(s, list(pairs))] + list(pairs.values()))
    new, rdiag = refine_poles(Y, t, trial, lines_hz, f_range=f_range, max_iter=max_iter, cost_tol=cost_tol)
    info["split_kept_hz"] = [[float(x) for x in p.imag / (2 * np.pi)] for p in pairs.values()]
    info["split_refine_reverted"] = rdiag["refine_reverted"]
    return new, info
