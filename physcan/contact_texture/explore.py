"""Active exploration: rub coarsely, then more where the texture changes (paper §6).

"Models are initially sampled over the object surface at a low resolution, with further,
higher resolution sampling in areas where the model parameters change significantly."
Round 0 rubs the vertices of a coarse mesh level (at most half the budget; a farthest-point
subset if the level is larger). Each later round compares, around every unrubbed
finest-level vertex, the friction the rubs measured along their paths (every homogeneous
stretch of a rub, ``profile.stretch_profile``, on the same side of the surface within ``reach``
path lengths): a change is significant when |Δμ| exceeds ``z_crit`` standard errors of the
two stretches' own means and ``min_step`` (or when the AR roughness spectra of the nearest
rubbed vertices differ by more than ``tau_lsd_db``). Candidates are ranked by that change
times their distance to the nearest measured point (so new rubs fill the unresolved gaps
across a change), rubbed at least ``separation`` path lengths apart, each along the
direction across the change (toward the most different stretch), so one rub sees both
sides and locates the boundary. It stops at ``budget`` rubs or when nothing differs
significantly. Only measurements are used: the rubs come from a rig (``physcan.rig.RubbingProbe``:
the virtual facility's rubber, a real robot, or ``ReplayRubbingProbe`` over a recorded bundle).
"""
from __future__ import annotations

import dataclasses

import numpy as np
from scipy.spatial import cKDTree

from physcan.bundle.records import ContactTextureRecords
from physcan.contact_texture.ar import ar_spectrum, fit_ar_covariance, select_order
from physcan.contact_texture.fit import DEFAULT_STEP_M, analyze_rub
from physcan.plan.rubs import plan_rubs_at

NEIGHBOURS = 4
PROFILE_NEIGHBOURS = 48
_FREQS = np.linspace(0.01, 0.5, 64)


def log_spectrum(mu_e, mu, pieces=None) -> np.ndarray:
    """AR roughness spectrum (64,) in dB of one rub's μ_e (K,) about μ (BIC order ≤ 4); with
    ``pieces`` (the rub's gap-free runs of μ_e) the AR fit never bridges a rejected bin."""
    segs = [np.asarray(p, float) - mu for p in (pieces or ()) if len(p) >= 12]
    if not segs:
        segs = [np.asarray(mu_e, float) - mu]
    n = sum(len(x) for x in segs)
    p = select_order(segs, max(1, min(4, n // 8)), "bic")
    ar = fit_ar_covariance(segs, p)
    return 10 * np.log10(ar_spectrum(ar.a, max(ar.sigma, 1e-12), _FREQS))


def profile_scores(Xc, Nc, pts, *, reach: float, z_crit: float = 3.0, min_step: float = 0.02):
    """Where the measured friction changes: for candidate vertices Xc (C, 3) m with normals
    Nc (C, 3), the rub-profile points (``profile.stretch_profile`` fields, concatenated) within
    ``reach`` m on the same side of the surface are compared with the nearest one. A change
    is significant when |Δμ| > z_crit·√(var₁ + var₂) (each stretch's own variance of its mean)
    and |Δμ| > ``min_step``. Returns score (C,) (largest |Δμ| / min_step among significant
    changes, 0 if none), the distance (C,) m to the nearest profile point, and the direction
    (C, 3) from the nearest point toward the most different one (to rub across the change)."""
    C = len(Xc)
    score, direc = np.zeros(C), np.zeros((C, 3))
    dist = np.full(C, reach)
    P = pts["points"]
    if len(P) == 0:
        return score, dist, direc
    k = min(PROFILE_NEIGHBOURS, len(P))
    d, j = cKDTree(P).query(Xc, k=k)
    d, j = d.reshape(C, k), j.reshape(C, k)
    ok = (np.einsum("ckx,cx->ck", pts["normal"][j], Nc) > 0) & (d <= reach)
    d = np.where(ok, d, np.inf)
    first = np.argmin(d, axis=1)
    has = np.isfinite(d[np.arange(C), first])
    j0 = j[np.arange(C), first]
    dist = np.where(has, d[np.arange(C), first], reach)
    dmu = np.abs(pts["mu"][j] - pts["mu"][j0][:, None])
    z = dmu / np.sqrt(pts["var"][j] + pts["var"][j0][:, None] + 1e-12)
    sig = ok & has[:, None] & (z > z_crit) & (dmu > min_step)
    val = np.where(sig, dmu / min_step, 0.0)
    best = np.argmax(val, axis=1)
    score = val[np.arange(C), best]
    jb = j[np.arange(C), best]
    direc = np.where((score > 0)[:, None], P[jb] - P[j0], 0.0)
    return score, dist, direc


def spectrum_scores(X, ids, cand, mu, spec) -> np.ndarray:
    """Largest log-spectral distance (dB) between the AR spectra of a candidate's nearest rubbed
    vertices (the roughness changes there)."""
    k = min(NEIGHBOURS, len(ids))
    m_sp = np.array([np.mean(spec[v], axis=0) for v in ids])
    _, nb = cKDTree(X[ids]).query(X[cand], k=k)
    nb = nb.reshape(len(cand), k)
    out = np.zeros(len(cand))
    for i in range(k):
        for j in range(i + 1, k):
            out = np.maximum(out, np.sqrt(np.mean((m_sp[nb[:, i]] - m_sp[nb[:, j]]) ** 2, axis=1)))
    return out


def explored_plan(records: ContactTextureRecords, *, seed: int = 0, holdout_fraction: float = 0.0) -> dict:
    """A manifest plan entry describing the rubs exploration made (``holdout`` drawn at random)."""
    ids = [int(r.rub_id) for r in records.rubs]
    rng = np.random.default_rng(seed)
    n_hold = int(round(holdout_fraction * len(ids)))
    hold = sorted(int(h) for h in rng.choice(ids, n_hold, replace=False)) if n_hold else []
    plan = {"mode": "active", "rub_ids": ids, "vertices": [int(r.vertex) for r in records.rubs],
            "paths": [np.asarray(r.path, float).tolist() for r in records.rubs], "holdout": hold}
    if records.rubs:
        r0 = records.rubs[0]
        plan.update(speed=float(r0.speed), normal_force=float(r0.normal_force),
                    path_length=float(np.linalg.norm(np.asarray(r0.path)[-1] - np.asarray(r0.path)[0])))
    return plan


def explore_contact_texture(mesh, rig, *, seed: int, budget: int, progress=None,
                            initial_level: int = 0, min_step: float = 0.02, z_crit: float = 3.0,
                            tau_lsd_db: float = 6.0, separation: float = 1.6, reach: float = 2.5,
                            step: float = DEFAULT_STEP_M, plan_options: dict | None = None,
                            ) -> ContactTextureRecords:
    """Rub ``mesh`` adaptively with at most ``budget`` rubs.

    Parameters
    ----------
    mesh : MultiresMesh
    rig : physcan.rig.RubbingProbe, executes each round's plan → (ContactTextureRecords,
        instruments dict)
    seed : int, seeds the plans' stroke directions; budget : int ≥ 1, maximum number of rubs
    initial_level : mesh level rubbed in round 0
    min_step, z_crit : a friction change between rub stretches is significant when |Δμ| >
        ``min_step`` and > ``z_crit`` standard errors (``profile_scores``)
    tau_lsd_db : a significant change of the roughness spectrum (dB)
    reach : profile points up to this many path lengths from a candidate are compared
    separation : refinement rubs of one round are at least this many path lengths apart
    plan_options : extra keyword arguments of ``plan_rubs_at`` (path_length, speed, normal_force)

    Returns
    -------
    ContactTextureRecords with every usable rub, renumbered 0 … n−1 (a rub whose strokes
    cannot be analysed, e.g. across an edge, counts against the budget but is dropped).
    """
    budget = int(budget)
    if budget < 1:
        raise ValueError(f"budget={budget!r}; must be ≥ 1 rub")
    opts = dict(plan_options or {})
    V = len(mesh.vertices)
    X = np.asarray(mesh.vertices, dtype=np.float64)
    normals = mesh.vertex_normals(-1)
    n0 = mesh.level_vertex_counts[initial_level]
    first = np.arange(n0)
    n_first = max(1, budget // 2)
    if n0 > n_first:   # keep half the budget for refinement: farthest-point subset of the level
        first = [0]
        d = np.linalg.norm(X[:n0] - X[0], axis=1)
        while len(first) < n_first:
            first.append(int(np.argmax(d)))
            d = np.minimum(d, np.linalg.norm(X[:n0] - X[first[-1]], axis=1))
        first = np.array(first)
    rubs, mu, spec, done, failed = [], {}, {}, np.zeros(V, bool), []
    prof = {k: [] for k in ("points", "mu", "var", "normal")}
    path_length = float(opts.get("path_length", 0.01))

    def made():   # every rub costs budget, usable or not
        return len(rubs) + len(failed)
    manifest = {}

    def run(vertices, rnd, directions=None):
        plan = plan_rubs_at(mesh, vertices, seed=seed + 7919 * rnd, first_rub_id=made(),
                            directions=directions, **opts)
        recs, inst = rig.acquire(plan)
        manifest["instruments"] = inst
        returned = {int(r.vertex) for r in recs.rubs}
        for v in plan["vertices"]:   # a planned rub the rig did not deliver (unreachable, not in
            if int(v) not in returned:   # a replayed recording) costs budget and is not planned again
                done[int(v)] = True
                failed.append(int(v))
        for r in recs.rubs:
            done[int(r.vertex)] = True
            try:
                e = analyze_rub(r, manifest, step, normals[int(r.vertex)])
            except ValueError:   # e.g. a rub over an edge: not a usable measurement, not kept
                failed.append(int(r.vertex))
                continue
            rubs.append(dataclasses.replace(r, rub_id=len(rubs)))
            mu.setdefault(e.vertex, []).append(e.mu)
            spec.setdefault(e.vertex, []).append(log_spectrum(e.mu_e, e.mu, e.pieces))
            for k in prof:
                prof[k].append(e.profile[k])

    run(first, 0)
    rnd = 0
    while made() < budget:
        rnd += 1
        if progress is not None:
            progress(len(rubs) / budget, f"active exploration round {rnd}: {len(rubs)} rubs")
        ids = np.array(sorted(mu), dtype=np.int64)
        cand = np.flatnonzero(~done)
        if len(ids) == 0 or len(cand) == 0:
            break
        pts = {k: np.concatenate(v) for k, v in prof.items()}
        score, dist, direc = profile_scores(X[cand], normals[cand], pts, reach=reach * path_length,
                                            z_crit=z_crit, min_step=min_step)
        lsd = spectrum_scores(X, ids, cand, mu, spec) / tau_lsd_db
        score = np.maximum(score, np.where(lsd > 1, lsd, 0.0))
        signif = score > 1
        if not np.any(signif):
            break
        pri = np.where(signif, np.minimum(score, 3.0) * dist, -np.inf)
        order = np.argsort(-pri)
        batch = min(budget - made(), max(8, budget // 10))
        picks, sep = [], separation * path_length
        for c in order:
            if not np.isfinite(pri[c]) or len(picks) >= batch:
                break
            p = X[cand[c]]
            if all(np.linalg.norm(p - X[cand[q]]) >= sep for q in picks):
                picks.append(int(c))
        run(cand[picks], rnd, direc[picks])
    if progress is not None:
        progress(1.0, f"active exploration: {len(rubs)} rubs in {rnd + 1} rounds")
    return ContactTextureRecords(rubs=tuple(rubs))
