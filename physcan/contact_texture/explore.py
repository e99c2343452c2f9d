"""Active exploration: rub coarsely, then more where the texture changes (paper §6).

"Models are initially sampled over the object surface at a low resolution, with further,
higher resolution sampling in areas where the model parameters change significantly."
Round 0 rubs the vertices of a coarse mesh level (at most half the budget; a farthest-point
subset if the level is larger). Each later round scores every unrubbed
finest-level vertex by how much its nearest rubbed neighbours disagree — |Δμ| / ``tau_mu``
or the log-spectral distance of their AR roughness spectra / ``tau_lsd_db``, or the size of a
friction step found inside a rub within one path length / ``tau_mu`` — times its
distance to the nearest rub (so the rubs bisect the gaps across a change), and rubs the
best-scoring, mutually separated candidates. It stops at ``budget`` rubs or when no pair of
neighbours differs significantly. Only measurements are used: the instrument is a callable.
"""
from __future__ import annotations

import dataclasses

import numpy as np
from scipy.spatial import cKDTree

from physcan.bundle.records import ContactTextureRecords
from physcan.contact_texture.ar import ar_spectrum, fit_ar_covariance, select_order
from physcan.contact_texture.fit import DEFAULT_STEP_M, analyze_rub

NEIGHBOURS = 4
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


def explore_contact_texture(obj, mesh, *, seed: int, budget: int, progress=None, instrument=None,
                            initial_level: int = 0, tau_mu: float = 0.03, tau_lsd_db: float = 6.0,
                            step: float = DEFAULT_STEP_M, plan_options: dict | None = None,
                            ) -> ContactTextureRecords:
    """Rub ``mesh`` adaptively with at most ``budget`` rubs.

    Parameters
    ----------
    obj : VirtualObject, handed only to the default instrument (``acquire_rubs``); never read here
    mesh : MultiresMesh
    seed : int; budget : int ≥ 1, maximum number of rubs
    instrument : callable(plan) → (ContactTextureRecords, instruments dict), default the
        virtual rubber on ``obj``
    initial_level : mesh level rubbed in round 0
    tau_mu, tau_lsd_db : what counts as a significant change of μ and of the spectrum (dB)
    plan_options : extra keyword arguments of ``plan_rubs_at`` (path_length, speed, normal_force)

    Returns
    -------
    ContactTextureRecords with every usable rub, renumbered 0 … n−1 (a rub whose strokes
    cannot be analysed, e.g. across an edge, counts against the budget but is dropped).
    """
    from physcan.facility.instruments.rubber import acquire_rubs, plan_rubs_at

    budget = int(budget)
    if budget < 1:
        raise ValueError(f"budget={budget!r}; must be ≥ 1 rub")
    opts = dict(plan_options or {})
    if instrument is None:
        def instrument(plan):
            return acquire_rubs(obj, mesh, plan, seed=seed)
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
    steps = []    # (point (3,), |Δμ|) of friction steps found inside rubs: re-rub around them

    def made():   # every rub costs budget, usable or not
        return len(rubs) + len(failed)
    manifest, plan_last = {}, {}

    def run(vertices, rnd):
        plan = plan_rubs_at(mesh, vertices, seed=seed + 7919 * rnd, first_rub_id=made(), **opts)
        plan_last.update(plan)
        recs, inst = instrument(plan)
        manifest["instruments"] = inst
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
            path = np.asarray(r.path, float)
            d = (path[-1] - path[0]) / max(np.linalg.norm(path[-1] - path[0]), 1e-30)
            for c in e.changes:
                if c["kind"] == "mu_step":
                    steps.append((path[0] + c["s_m"] * d, abs(c["mu_right"] - c["mu_left"])))

    run(first, 0)
    rnd = 0
    while made() < budget:
        rnd += 1
        if progress is not None:
            progress(len(rubs) / budget, f"active exploration round {rnd}: {len(rubs)} rubs")
        ids = np.array(sorted(mu), dtype=np.int64)
        if len(ids) == 0:
            break
        m_mu = np.array([np.mean(mu[v]) for v in ids])
        m_sp = np.array([np.mean(spec[v], axis=0) for v in ids])
        cand = np.flatnonzero(~done)
        if len(cand) == 0:
            break
        k = min(NEIGHBOURS, len(ids))
        dist, nb = cKDTree(X[ids]).query(X[cand], k=k)
        dist, nb = dist.reshape(len(cand), k), nb.reshape(len(cand), k)
        score = np.zeros(len(cand))
        for i in range(k):
            for j in range(i + 1, k):
                dmu = np.abs(m_mu[nb[:, i]] - m_mu[nb[:, j]]) / tau_mu
                lsd = np.sqrt(np.mean((m_sp[nb[:, i]] - m_sp[nb[:, j]]) ** 2, axis=1)) / tau_lsd_db
                score = np.maximum(score, np.maximum(dmu, lsd))
        if steps:   # a rub that crossed a region boundary: its neighbourhood needs more rubs
            reach = float(np.linalg.norm(np.asarray(plan_last["paths"][0][-1])
                                         - np.asarray(plan_last["paths"][0][0])))
            sp, sz = np.array([q for q, _ in steps]), np.array([z for _, z in steps])
            dq, iq = cKDTree(sp).query(X[cand])
            score = np.maximum(score, np.where(dq < reach, sz[iq] / tau_mu, 0.0))
        signif = score > 1
        if not np.any(signif):
            break
        pri = np.where(signif, score * dist[:, 0], -np.inf)
        order = np.argsort(-pri)
        batch = min(budget - made(), max(8, budget // 10))
        picks, sep = [], 0.5 * np.median(dist[signif, 0])
        for c in order:
            if not np.isfinite(pri[c]) or len(picks) >= batch:
                break
            p = X[cand[c]]
            if all(np.linalg.norm(p - X[q]) >= sep for q in picks):
                picks.append(int(cand[c]))
        run(np.array(picks), rnd)
    if progress is not None:
        progress(1.0, f"active exploration: {len(rubs)} rubs in {rnd + 1} rounds")
    return ContactTextureRecords(rubs=tuple(rubs))


def plan_and_acquire_explored(obj, mesh, *, seed: int, budget: int | None = None, progress=None,
                              holdout_fraction: float = 0.1, **options):
    """Active exploration as a drop-in for the scan pipeline's plan + acquire of rubs.

    Parameters
    ----------
    obj : VirtualObject (read only by the virtual rubber); mesh : MultiresMesh
    seed : int; budget : int, maximum number of rubs (default: the vertex count of mesh
        level 0, the same number of rubs as the default ``plan_rubs``)
    progress : callable(fraction, message) or None
    holdout_fraction : share of the rubs the plan holds out for ``validate_contact_texture``
    options : further keyword arguments of ``explore_contact_texture``

    Returns
    -------
    (ContactTextureRecords, plan dict (JSON-serialisable, ``mode = "active"``, with
    ``holdout``), instruments dict (the manifest entries of the rubbing probe))
    """
    from physcan.facility.instruments.rubber import rubber_instruments

    budget = int(mesh.level_vertex_counts[0]) if budget is None else int(budget)
    recs = explore_contact_texture(obj, mesh, seed=seed, budget=budget, progress=progress, **options)
    plan = explored_plan(recs, seed=seed, holdout_fraction=holdout_fraction)
    plan["budget"] = budget
    return recs, plan, rubber_instruments()
