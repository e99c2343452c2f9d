"""Contact texture estimation from rubs: μ, normals, μ_e, AR roughness per vertex (paper §6).

Per rub: split and match strokes (``strokes``), μ = tan(θ/2) (``friction``), the normal model
n(s) (``normal``), μ_e on the step Δ (``roughness``). Per rubbed vertex: μ the mean of its
rubs, μ̃ = μ_e − μ, AR order by BIC and coefficients by the covariance method (``ar``),
stored as reflection coefficients. Unrubbed vertices of the finest level: harmonic
interpolation in the reflection domain (``interpolate``). Reads only the bundle.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from physcan.contact_texture.ar import fit_ar_covariance, select_order, stable_reflection
from physcan.contact_texture.friction import estimate_mu, estimate_mu_naive
from physcan.contact_texture.interpolate import harmonic_fill, mesh_adjacency
from physcan.contact_texture.model import ContactTexture
from physcan.contact_texture.normal import fit_normal_model
from physcan.contact_texture.roughness import effective_friction
from physcan.contact_texture.strokes import split_rub

DEFAULT_STEP_M = 1e-4
DEFAULT_MAX_ORDER = 6


@dataclass(frozen=True, eq=False)
class RubEstimate:
    """rub_id, vertex; mu (paper's estimate); mu_naive (trusting the mesh normal, NaN if no
    mesh normal given); s (K,) m and mu_e (K,) on the step Δ; normal_coef (see ``normal``)."""

    rub_id: int
    vertex: int
    mu: float
    mu_naive: float
    s: np.ndarray
    mu_e: np.ndarray
    normal_coef: np.ndarray


@dataclass(frozen=True, eq=False)
class VertexFit:
    """mu; order p; a (p,), a_ci (p, 2); sigma, sigma_ci (2,); reflection (p,)."""

    mu: float
    order: int
    a: np.ndarray
    a_ci: np.ndarray
    sigma: float
    sigma_ci: np.ndarray
    reflection: np.ndarray


def analyze_rub(rub, manifest: dict, step: float = DEFAULT_STEP_M, mesh_normal=None) -> RubEstimate:
    """One RubRecord → RubEstimate (raises ValueError naming the rub on bad data)."""
    sig = split_rub(rub, manifest, step)
    if len(sig.s_bin) < 4:
        raise ValueError(f"rub {rub.rub_id}: only {len(sig.s_bin)} matched points; "
                         "the path is too short for the step Δ")
    mu = estimate_mu(sig.f_plus, sig.f_minus)
    naive = (estimate_mu_naive(sig.f_plus, sig.f_minus, mesh_normal, sig.direction)
             if mesh_normal is not None else float("nan"))
    coef = fit_normal_model(sig.s_bin, sig.f_plus, sig.f_minus)
    s, mu_e = effective_friction(sig, coef, step)
    return RubEstimate(rub_id=sig.rub_id, vertex=sig.vertex, mu=mu, mu_naive=naive, s=s,
                       mu_e=mu_e, normal_coef=coef)


def fit_vertex(estimates, *, max_order: int = DEFAULT_MAX_ORDER, criterion: str = "bic") -> VertexFit:
    """The model of one vertex from its rub estimates (AR on μ̃ segments, one per rub)."""
    mu = float(np.mean([e.mu for e in estimates]))
    segs = [e.mu_e - mu for e in estimates]
    n = sum(len(s) for s in segs)
    mo = max(1, min(int(max_order), (n // len(segs)) // 6))
    p = select_order(segs, mo, criterion)
    ar = fit_ar_covariance(segs, p)
    return VertexFit(mu=mu, order=p, a=ar.a, a_ci=ar.ci, sigma=ar.sigma, sigma_ci=ar.sigma_ci,
                     reflection=stable_reflection(ar.a))


def holdout_ids(manifest: dict) -> set:
    """Rub ids the plan holds out for validation."""
    return set(int(h) for h in manifest.get("plan", {}).get("contact_texture", {}).get("holdout", []))


def fit_contact_texture(bundle, mesh, *, progress=None, step: float = DEFAULT_STEP_M,
                        max_order: int = DEFAULT_MAX_ORDER, criterion: str = "bic") -> ContactTexture:
    """Estimate a ContactTexture for every vertex of ``mesh``'s finest level.

    Parameters
    ----------
    bundle : ScanBundle with ``contact_texture`` records (held-out rubs are skipped)
    mesh : MultiresMesh, the registration mesh (rub vertex ids in its finest numbering)
    step : float, m, the spatial step Δ of the AR model
    max_order : int, largest AR order tried; criterion : "bic" | "aic"

    Raises
    ------
    ValueError
        No contact-texture records or no usable rub. A rub that cannot be analysed (strokes
        that do not overlap, too few matched points) is skipped and its reason recorded in
        ``diagnostics["rejected_rubs"]``.
    """
    if bundle.contact_texture is None or not bundle.contact_texture.rubs:
        raise ValueError("bundle has no contact_texture rubs to fit")
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"step={step!r} m; must be > 0")
    hold = holdout_ids(bundle.manifest)
    rubs = [r for r in bundle.contact_texture.rubs if int(r.rub_id) not in hold]
    if not rubs:
        raise ValueError("every rub is held out; nothing to fit")
    normals = mesh.vertex_normals(-1)
    by_vertex: dict[int, list] = {}
    rejected = {}
    for i, r in enumerate(rubs):
        # A real rig spoils some rubs (a stroke across an edge, too short to match): skip
        # them with the reason recorded, as the paper's robot would re-plan them.
        try:
            e = analyze_rub(r, bundle.manifest, step, normals[int(r.vertex)])
        except ValueError as err:
            rejected[str(int(r.rub_id))] = str(err)
            continue
        by_vertex.setdefault(e.vertex, []).append(e)
        if progress is not None and i % 20 == 0:
            progress(0.8 * (i + 1) / len(rubs), f"contact texture: rub {i + 1}/{len(rubs)}")
    if not by_vertex:
        raise ValueError(f"no usable rub among {len(rubs)}: " + "; ".join(list(rejected.values())[:3]))
    ids = np.array(sorted(by_vertex), dtype=np.int64)
    fits = [fit_vertex(by_vertex[v], max_order=max_order, criterion=criterion) for v in ids]
    P = max(f.order for f in fits)
    K = np.zeros((len(ids), P))
    for i, f in enumerate(fits):
        K[i, : f.order] = f.reflection
    vals = np.column_stack([[f.mu for f in fits], [f.sigma for f in fits], K])
    full = harmonic_fill(mesh_adjacency(mesh, -1), ids, vals)
    V = len(full)
    measured = np.zeros(V, np.uint8)
    measured[ids] = 1
    order = np.full(V, P, np.uint8)
    order[ids] = [f.order for f in fits]
    refl = np.clip(full[:, 2:], -0.999, 0.999)
    if progress is not None:
        progress(1.0, f"contact texture: {len(ids)} vertices rubbed, {V - len(ids)} interpolated")
    diag = {"n_rubs": len(rubs), "n_holdout": len(hold), "rejected_rubs": rejected, "n_measured": int(len(ids)),
            "n_interpolated": int(V - len(ids)), "criterion": criterion,
            "measured_vertex": ids.tolist(),
            "mu_naive": [float(np.mean([e.mu_naive for e in by_vertex[v]])) for v in ids],
            "a": [f.a.tolist() for f in fits], "a_ci": [f.a_ci.tolist() for f in fits],
            "sigma_ci": [f.sigma_ci.tolist() for f in fits]}
    return ContactTexture(vertex_ids=np.arange(V, dtype=np.uint32),
                          mu=np.maximum(full[:, 0], 0).astype(np.float32),
                          reflection=refl.astype(np.float32), order=order,
                          sigma=np.maximum(full[:, 1], 0).astype(np.float32), step=float(step),
                          measured=measured, diagnostics=diag)
