"""Contact texture estimation from rubs: μ, normals, μ_e, AR roughness per vertex (paper §6).

Per rub: split and match strokes (``strokes``), μ = tan(θ/2) (``friction``), the normal model
n(s) (``normal``), μ_e on the step Δ with its sensor-noise variance (``roughness``), and the
friction profile of every homogeneous stretch along the path. Per rubbed vertex: μ the mean
of its rubs, μ̃ = μ_e − μ, AR order by BIC and coefficients by the noise-compensated
covariance method (``ar_noise``), stored as reflection coefficients. Unrubbed vertices of
the finest level: μ from the nearest rub stretch, roughness from rubbed vertices of the same
friction (``interpolate``; or the plain geodesic 1/d² fill). Reads only the bundle.

Limit (per rub μ): one rub's μ is the path mean of μ_e, which carries the path mean of the
roughness itself — for an AR process with Σa near 1 that is a floor no estimator of one rub
beats (std ≈ σ / ((1 − Σa) √K); 0.014 on the paper's rough band over 10 mm). The region mean
over many rubs is then the accurate figure.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from physcan.bundle.findings import raise_first_error
from physcan.bundle.keys import manifest_key
from physcan.contact_texture.ar import select_order, stable_reflection
from physcan.contact_texture.ar_noise import fit_ar_noisy
from physcan.contact_texture.friction import estimate_mu, estimate_mu_naive, mu_from_angle
from physcan.contact_texture.interpolate import profile_fill, region_aware_fill
from physcan.contact_texture.model import ContactTexture
from physcan.contact_texture.normal import eval_normal_model, fit_normal_model
from physcan.contact_texture.preconditions import check_contact_texture
from physcan.contact_texture.profile import stretch_profile
from physcan.contact_texture.roughness import effective_friction_with_noise
from physcan.contact_texture.segment import SPIKE_K, bisectors, find_changes, spike_mask, stretches
from physcan.contact_texture.strokes import split_rub
from physcan.meshops import edge_lengths, geodesic_fill
from physcan.parallel import ordered_map

DEFAULT_STEP_M = 1e-4
DEFAULT_MAX_ORDER = 6
MIN_STRETCH_BINS = 20          # shortest homogeneous stretch a rub may contribute (2 mm at Δ)
MIN_PIECE_BINS = 12            # shortest gap-free run of μ_e given to the AR fit
PROFILE_RADIUS_M = 0.015       # farthest rub stretch an unrubbed vertex takes its μ from
REGION_MU_TOL = 0.03           # rubbed vertices within this μ count as the same region (roughness fill)
NORMAL_OUTLIER_MIN_DEG = 2.0   # a bin's bisector this far off n(s) (and > SPIKE_K robust σ) is dropped


@dataclass(frozen=True, eq=False)
class RubEstimate:
    """rub_id, vertex; mu (paper's estimate); mu_naive (trusting the mesh normal, NaN if no
    mesh normal given); s (K,) m and mu_e (K,) on the step Δ over the accepted bins of the
    stretch used; pieces: contiguous runs of μ_e between rejected bins (AR data never
    spans a gap); normal_coef (see ``normal``); changes: creases / μ steps found in the rub
    (``segment.Change.as_dict``); span (2,) m the stretch of s used; n_rejected: spike or
    normal-outlier bins dropped inside it; n_bins: matched bins of the whole rub; noise_var
    (K,) the sensor-noise variance of each μ_e bin and noise_pieces its runs matching
    ``pieces`` (for the noise-compensated AR fit, ``ar_noise``); profile: the friction of
    every homogeneous stretch of the rub where it was measured (``profile``)."""

    rub_id: int
    vertex: int
    mu: float
    mu_naive: float
    s: np.ndarray
    mu_e: np.ndarray
    normal_coef: np.ndarray
    pieces: tuple = ()
    changes: tuple = ()
    span: tuple = (0.0, 0.0)
    n_rejected: int = 0
    n_bins: int = 0
    noise_var: np.ndarray | None = None
    noise_pieces: tuple = ()
    profile: dict | None = None


@dataclass(frozen=True, eq=False)
class VertexFit:
    """mu; order p; a (p,), a_ci (p, 2); sigma, sigma_ci (2,); reflection (p,); noise_limited:
    the roughness was below the sensor-noise floor (plain coefficients kept, see ``ar_noise``)."""

    mu: float
    order: int
    a: np.ndarray
    a_ci: np.ndarray
    sigma: float
    sigma_ci: np.ndarray
    reflection: np.ndarray
    noise_limited: bool = False


def _choose_stretch(spans, s_bin, s_center):
    """The stretch holding the rubbed vertex (the path centre), or the nearest long one."""
    good = [(a, b) for a, b in spans if b - a >= MIN_STRETCH_BINS]
    if not good:
        return None
    dist = [0.0 if s_bin[a] <= s_center <= s_bin[b - 1] else
            min(abs(s_bin[a] - s_center), abs(s_bin[b - 1] - s_center)) for a, b in good]
    return good[int(np.argmin(dist))]


def _runs(s, keep, step):
    """Contiguous runs of indices where ``keep`` holds and s advances by one step."""
    out, cur = [], []
    for i in range(len(s)):
        if keep[i] and cur and s[i] - s[cur[-1]] < 1.5 * step:
            cur.append(i)
            continue
        if len(cur):
            out.append(cur)
        cur = [i] if keep[i] else []
    if cur:
        out.append(cur)
    return [np.asarray(r) for r in out]


def analyze_rub(rub, manifest: dict, step: float = DEFAULT_STEP_M, mesh_normal=None) -> RubEstimate:
    """One RubRecord → RubEstimate (raises ValueError naming the rub on bad data).

    Robust version of the paper's per-rub estimation (§6): the matched bins are split at
    creases and μ steps (``segment.find_changes``); the stretch holding the rubbed vertex is
    used; spikes in the per-bin μ and in μ_e and bins off the normal model are rejected
    (``segment.spike_mask``) before μ, n(s), μ_e are estimated.
    """
    sig = split_rub(rub, manifest, step)
    K = len(sig.s_bin)
    if K < 4:
        raise ValueError(f"rub {rub.rub_id}: only {K} matched points; "
                         "the path is too short for the step Δ")
    mu_k = mu_from_angle(sig.f_plus, sig.f_minus)
    b = bisectors(sig.f_plus, sig.f_minus)
    changes = find_changes(sig.s_bin, mu_k, b) if K >= 2 * MIN_STRETCH_BINS else []
    path = np.asarray(rub.path, dtype=np.float64)
    s_center = 0.5 * float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    span = _choose_stretch(stretches(K, changes), sig.s_bin, s_center)
    if span is None:
        where = ", ".join(f"{c.kind} at {1e3 * c.s:.2g} mm" for c in changes)
        raise ValueError(f"rub {rub.rub_id}: no homogeneous stretch of ≥ {MIN_STRETCH_BINS} "
                         f"matched points ({where or 'too few points'})")
    i0, i1 = span
    keep = ~spike_mask(mu_k[i0:i1])
    sb, fp, fm = sig.s_bin[i0:i1], sig.f_plus[i0:i1], sig.f_minus[i0:i1]
    coef = fit_normal_model(sb[keep], fp[keep], fm[keep])
    ang = np.degrees(np.arccos(np.clip(np.sum(b[i0:i1] * eval_normal_model(coef, sb), axis=1), -1, 1)))
    off = ang > max(NORMAL_OUTLIER_MIN_DEG, SPIKE_K * 1.4826 * float(np.median(ang[keep])))
    if np.any(off & keep):
        keep &= ~off
        coef = fit_normal_model(sb[keep], fp[keep], fm[keep])
    mu = estimate_mu(fp[keep], fm[keep])
    naive = (estimate_mu_naive(fp[keep], fm[keep], mesh_normal, sig.direction)
             if mesh_normal is not None else float("nan"))
    noise_std = manifest_key(manifest, "instruments.force_sensor.noise_std")
    s, mu_e, nvar = effective_friction_with_noise(sig, coef, step, (sb[0] - step / 4, sb[-1] + step / 4),
                                                  noise_std)
    bad_bins = sb[~keep]
    ok = ~spike_mask(mu_e)
    if len(bad_bins):
        ok &= np.min(np.abs(s[:, None] - bad_bins[None]), axis=1) > step / 4
    runs = _runs(s, ok, step)
    pieces = tuple(mu_e[r] for r in runs)
    return RubEstimate(rub_id=sig.rub_id, vertex=sig.vertex, mu=mu, mu_naive=naive, s=s[ok],
                       mu_e=mu_e[ok], normal_coef=coef, pieces=pieces,
                       changes=tuple(c.as_dict() for c in changes),
                       span=(float(sb[0]), float(sb[-1])),
                       n_rejected=int(np.sum(~keep) + np.sum(~ok)), n_bins=int(K),
                       noise_var=nvar[ok], noise_pieces=tuple(nvar[r] for r in runs),
                       profile=stretch_profile(sig, mu_k, b, stretches(K, changes), span, mu))


def roughness_segments(estimates, mu: float, min_bins: int = MIN_PIECE_BINS):
    """μ̃ pieces (μ_e − ``mu``) of rub estimates, never across a gap, and their noise variances."""
    segs, nvar = [], []
    for e in estimates:
        pieces = e.pieces or (e.mu_e,)
        npieces = e.noise_pieces if len(e.noise_pieces) == len(pieces) else tuple(
            np.zeros(len(p)) for p in pieces)
        for p, v in zip(pieces, npieces):
            if len(p) >= min_bins:
                segs.append(p - mu)
                nvar.append(v)
    if not segs:
        segs = [e.mu_e - mu for e in estimates]
        nvar = [e.noise_var if e.noise_var is not None else np.zeros(len(e.mu_e)) for e in estimates]
    return segs, nvar


def _analyze_or_reason(rub, *, manifest, step, normals):
    """``(analyze_rub(rub, …), None)``, or ``(None, reason)`` for a spoiled rub (its ValueError)."""
    try:
        return analyze_rub(rub, manifest, step, normals[int(rub.vertex)]), None
    except ValueError as err:
        return None, str(err)


def fit_vertex(estimates, *, max_order: int = DEFAULT_MAX_ORDER, criterion: str = "bic") -> VertexFit:
    """The model of one vertex from its rub estimates: AR on μ̃ pieces (never across a gap),
    order by ``criterion``, coefficients by the noise-compensated covariance method."""
    mu = float(np.mean([e.mu for e in estimates]))
    segs, nvar = roughness_segments(estimates, mu)
    n = sum(len(s) for s in segs)
    mo = max(1, min(int(max_order), n // (6 * len(estimates))))
    p = select_order(segs, mo, criterion)
    ar = fit_ar_noisy(segs, nvar, p)
    return VertexFit(mu=mu, order=p, a=ar.a, a_ci=ar.ci, sigma=ar.sigma, sigma_ci=ar.sigma_ci,
                     reflection=stable_reflection(ar.a), noise_limited=ar.noise_limited)


def holdout_ids(manifest: dict) -> set:
    """Rub ids the plan holds out for validation."""
    return set(int(h) for h in manifest_key(manifest, "plan.contact_texture.holdout"))


def _profile_interpolation(mesh, lengths, ids, vals, estimates):
    """Unrubbed vertices: μ from the nearest rub stretch, roughness region-aware (``interpolate``)."""
    X = np.asarray(mesh.vertices, dtype=np.float64)
    Xn = mesh.vertex_normals(-1)
    prof = [e.profile for e in estimates if e.profile is not None and len(e.profile["mu"])]
    geo = geodesic_fill(lengths, ids, vals[:, :1])[:, 0]
    mu = geo
    if prof:
        pm, found, _ = profile_fill(np.concatenate([p["points"] for p in prof]),
                                    np.concatenate([p["mu"] for p in prof]),
                                    np.concatenate([p["normal"] for p in prof]), X, Xn, PROFILE_RADIUS_M)
        mu = np.where(found, pm, geo)
    mu[ids] = vals[:, 0]
    rest = region_aware_fill(lengths, ids, vals[:, 1:], vals[:, 0], mu, tol=REGION_MU_TOL)
    return np.column_stack([mu, rest])


def fit_contact_texture(bundle, mesh, *, progress=None, step: float = DEFAULT_STEP_M,
                        max_order: int = DEFAULT_MAX_ORDER, criterion: str = "bic",
                        interpolation: str = "profile") -> ContactTexture:
    """Estimate a ContactTexture for every vertex of ``mesh``'s finest level.

    Parameters
    ----------
    bundle : ScanBundle with ``contact_texture`` records (held-out rubs are skipped)
    mesh : MultiresMesh, the registration mesh (rub vertex ids in its finest numbering)
    step : float, m, the spatial step Δ of the AR model
    max_order : int, largest AR order tried; criterion : "bic" | "aic"
    interpolation : "profile" (unrubbed vertices from the nearest rub stretch, region-aware
        roughness, see ``interpolate``) | "geodesic" (1/d² mean of the nearest rubbed vertices)

    Raises
    ------
    BundleError
        The first error of ``preconditions.check_contact_texture`` (wrong force sign, forces
        or positions in the wrong unit, too few samples per Δ bin, every rub held out …);
        its warnings are kept in ``diagnostics["warnings"]``.
    ValueError
        No contact-texture records or no usable rub. A rub that cannot be analysed (strokes
        that do not overlap, too few matched points) is skipped and its reason recorded in
        ``diagnostics["rejected_rubs"]``. Within a usable rub, rejected spike / normal-outlier
        bins are counted in ``diagnostics["rejected_samples"]`` (per rub id) and creases or
        friction steps found (the rub was split, the stretch at the vertex kept) are listed
        in ``diagnostics["rub_changes"]``.
    """
    if bundle.contact_texture is None or not bundle.contact_texture.rubs:
        raise ValueError("bundle has no contact_texture rubs to fit")
    if interpolation not in ("profile", "geodesic"):
        raise ValueError(f"interpolation={interpolation!r}; allowed: 'profile', 'geodesic'")
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"step={step!r} m; must be > 0")
    findings = check_contact_texture(bundle, mesh)
    raise_first_error(findings)
    hold = holdout_ids(bundle.manifest)
    rubs = [r for r in bundle.contact_texture.rubs if int(r.rub_id) not in hold]
    normals = mesh.vertex_normals(-1)
    by_vertex: dict[int, list] = {}
    rejected = {}
    analyzed = ordered_map(_analyze_or_reason, rubs, manifest=bundle.manifest, step=step, normals=normals)
    for i, (r, (e, reason)) in enumerate(zip(rubs, analyzed)):
        # A real rig spoils some rubs (a stroke across an edge, too short to match): skip
        # them with the reason recorded, as the paper's robot would re-plan them.
        if reason is not None:
            rejected[str(int(r.rub_id))] = reason
            continue
        by_vertex.setdefault(e.vertex, []).append(e)
        if progress is not None and i % 20 == 0:
            progress(0.8 * (i + 1) / len(rubs), f"contact texture: rub {i + 1}/{len(rubs)}")
    if not by_vertex:
        raise ValueError(f"no usable rub among {len(rubs)}: " + "; ".join(list(rejected.values())[:3]))
    ids = np.array(sorted(by_vertex), dtype=np.int64)
    fits = list(ordered_map(fit_vertex, [by_vertex[v] for v in ids], max_order=max_order, criterion=criterion))
    P = max(f.order for f in fits)
    K = np.zeros((len(ids), P))
    for i, f in enumerate(fits):
        K[i, : f.order] = f.reflection
    vals = np.column_stack([[f.mu for f in fits], [f.sigma for f in fits], K])
    L = edge_lengths(mesh, -1)
    if interpolation == "geodesic":
        full = geodesic_fill(L, ids, vals)
    else:
        full = _profile_interpolation(mesh, L, ids, vals, [e for v in ids for e in by_vertex[v]])
    V = len(full)
    measured = np.zeros(V, np.uint8)
    measured[ids] = 1
    order = np.full(V, P, np.uint8)
    order[ids] = [f.order for f in fits]
    refl = np.clip(full[:, 2:], -0.999, 0.999)
    if progress is not None:
        progress(1.0, f"contact texture: {len(ids)} vertices rubbed, {V - len(ids)} interpolated")
    diag = {"warnings": [f.to_json() for f in findings], "n_rubs": len(rubs), "n_holdout": len(hold), "rejected_rubs": rejected, "n_measured": int(len(ids)),
            "n_interpolated": int(V - len(ids)), "criterion": criterion,
            "measured_vertex": ids.tolist(),
            "mu_naive": [float(np.mean([e.mu_naive for e in by_vertex[v]])) for v in ids],
            "a": [f.a.tolist() for f in fits], "a_ci": [f.a_ci.tolist() for f in fits],
            "sigma_ci": [f.sigma_ci.tolist() for f in fits],
            "n_noise_limited": int(sum(f.noise_limited for f in fits)), "interpolation": interpolation,
            "rejected_samples": {str(e.rub_id): e.n_rejected for v in ids for e in by_vertex[v]
                                 if e.n_rejected},
            "n_rejected_samples": int(sum(e.n_rejected for v in ids for e in by_vertex[v])),
            "rub_changes": {str(e.rub_id): list(e.changes) for v in ids for e in by_vertex[v]
                            if e.changes},
            "bins_used_fraction": float(sum(len(e.mu_e) for v in ids for e in by_vertex[v])
                                        / max(sum(e.n_bins for v in ids for e in by_vertex[v]), 1))}
    return ContactTexture(vertex_ids=np.arange(V, dtype=np.uint32),
                          mu=np.maximum(full[:, 0], 0).astype(np.float32),
                          reflection=refl.astype(np.float32), order=order,
                          sigma=np.maximum(full[:, 1], 0).astype(np.float32), step=float(step),
                          measured=measured, diagnostics=diag)
