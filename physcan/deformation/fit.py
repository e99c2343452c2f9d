"""Estimate the Green's function U from probe and range-flow records (paper §5).

Pipeline: calibrated probes → per probed vertex j, P (m, 3) tractions and Y (m, 3n)
displacements → one block column (``column.py``: rank from the tractions, FAST-LTS probe
selection on the outputs that carry signal, flow outlier entries dropped, James–Stein
shrinkage of rings of distance from the probe, from each output's own noise) → reciprocity fill of hidden blocks
between measured columns, then Laplace fill of the remaining unobserved rows
(``laplace.py``) → columns of unprobed vertices from their measured neighbours' shifted
responses (``unprobed.py``) and of odd vertices by multiresolution inference
(``multires.py``). Reads only the bundle.
"""
from __future__ import annotations

import numpy as np

from ..bundle.findings import raise_first_error, warnings_of
from ..bundle.keys import manifest_key
from ..geometry.model import MultiresMesh
from ..parallel import ordered_map
from .column import distance_rings, fit_column
from .contact import stand_in_of
from .laplace import laplace_fill
from .measurements import read_probes
from .model import GreensFunction
from .multires import infer_odd_columns
from .preconditions import check_deformation
from .unprobed import infer_unprobed_columns


def _tip_noise(samples, c, N):
    """σ_y (N,) m: NaN (estimate from the flow) except the probed vertex's own output c, whose
    noise is the tip's: the position scatter plus the force noise carried through the
    response (errors in variables), the median over the vertex's probes."""
    sig = np.full(N, np.nan)
    rel_f = [s.force_noise / np.sqrt(s.n_hold) / max(np.linalg.norm(s.force), 1e-300) for s in samples]
    tip = [np.hypot(s.tip_noise, r * np.linalg.norm(s.tip)) for s, r in zip(samples, rel_f)]
    sig[3 * c:3 * c + 3] = float(np.median(tip))
    return sig


def _infer_unprobed(U, free, have, observed, mesh, level, probe_level, method, diag):
    """Unprobed probe-level vertices by shifted neighbour responses (amplitude calibrated on
    ``observed`` (n, |have|), rows seen in the measured columns), then odd vertices of
    finer levels by multiresolution (from measured and inferred parents), then anything
    left by shifted neighbour responses again; returns the inferred mask (n,)."""
    v, f = mesh.level(level)
    geo = {"vertices": v.astype(np.float64), "faces": f, "areas": mesh.vertex_areas(level),
           "normals": mesh.vertex_normals(level).astype(np.float64)}
    even = free < mesh.level_vertex_counts[probe_level]
    first = infer_unprobed_columns(U, free, have, targets=even, observed=observed, **geo)
    inferred = first["inferred"]
    if level > probe_level:
        inferred |= infer_odd_columns(U, free, have | inferred, mesh, level, method=method)
    rest = infer_unprobed_columns(U, free, have | inferred, **geo)
    inferred |= rest["inferred"]
    diag["inferred_shifted"] = int(first["inferred"].sum() + rest["inferred"].sum())
    diag["inferred_any_normal"] = first["any_normal"] + rest["any_normal"]
    diag["unprobed_gain"] = first["gain"] + rest["gain"]
    return inferred


def stand_in_vertices(x: np.ndarray, free: np.ndarray, responds: np.ndarray,
                      targets: np.ndarray) -> list:
    """[[level vertex id, nearest level vertex id with a response], …] for the free positions
    ``targets`` (n,) bool, from those that ``responds`` (n,) bool; x (V, 3) m level vertices.
    Empty when nothing responds. The vertex whose column the contact solver uses instead of
    a zero one (``contact.stand_in_of``, the same rule)."""
    if not responds.any():
        return []
    src = stand_in_of(responds.astype(np.uint8), x[free])
    return [[int(free[k]), int(free[src[k]])] for k in np.flatnonzero(targets)]


def fill_by_reciprocity(U: np.ndarray, have: np.ndarray, areas: np.ndarray) -> int:
    """Fill unobserved blocks between two measured columns from reciprocity, in place.

    Betti: A_i U_ij = (A_j U_ji)ᵀ, so a block U_ij whose row vertex i was hidden from the
    cameras is U_jiᵀ A_j / A_i when vertex j was seen under the load at i. Returns the
    number of blocks filled. (An addition to the paper, which fills by Laplace only.)
    """
    n = len(have)
    B = U.reshape(n, 3, n, 3)
    M = np.flatnonzero(have)
    hole = np.isnan(B[np.ix_(M, [0], M, [0])][:, 0, :, 0])            # (|M|, |M|): row i, col j
    src = hole & ~hole.T
    ii, jj = np.nonzero(src)
    for a, b in zip(M[ii], M[jj]):
        B[a, :, b, :] = B[b, :, a, :].T * (areas[b] / areas[a])
    return int(len(ii))


def _probed_column(item, *, areas, free, pos, xf, edge, robust):
    """``fit_column`` of the probed vertex ``item = (j, its samples)``: its 3 columns of U."""
    j, ss = item
    P = np.array([s.force for s in ss]) / areas[j]
    Y = np.stack([s.u[free].reshape(-1) for s in ss])
    sigma_p = float(np.median([s.force_noise / np.sqrt(s.n_hold) for s in ss])) / areas[j]
    rings = distance_rings(np.linalg.norm(xf - xf[pos[j]], axis=1), edge)
    return fit_column(P, Y, sigma_p, _tip_noise(ss, pos[j], 3 * len(free)), seed=j, robust=robust,
                      groups=np.repeat(rings, 3))


def fit_deformation(bundle, mesh: MultiresMesh, *, progress=None, symmetrize: bool = False,
                    infer: str = "shifted", fill: bool = True, robust: bool = True) -> GreensFunction:
    """The Green's function model at the records' level.

    Parameters
    ----------
    bundle : ScanBundle with ``deformation`` records; holdout probes
        (``manifest["plan"]["deformation"]["holdout"]``) are skipped
    mesh : MultiresMesh the records' vertex ids refer to
    symmetrize : bool, enforce reciprocity: diag(A)·U made symmetric
    infer : "shifted" (paper), "plain", or "none": odd-vertex column inference
    fill : bool, Laplace fill of unobserved entries (False leaves NaN, for figures/benchmarks)
    robust : bool, LTS probe selection and outlier-entry rejection (False: plain least
        squares, for comparison)

    Raises
    ------
    ValueError
        If the bundle has no deformation records or the level is not in ``mesh``.
    BundleError
        The first error of ``preconditions.check_deformation`` (a probe on a fixed vertex, a
        force log without rest/push/hold, NaN samples, flow in mm, start points off the
        surface, …); its warnings go to ``diagnostics["warnings"]``.
    """
    report = progress or (lambda f, msg: None)
    rec = bundle.deformation
    if rec is None:
        raise ValueError("bundle has no deformation records (bundle.deformation is None)")
    level = int(rec.level)
    if not 0 <= level < mesh.levels:
        raise ValueError(f"deformation records level={level}; the mesh has levels 0…{mesh.levels - 1}")
    v, f = mesh.level(level)
    nv = len(v)
    fixed = np.unique(np.asarray(rec.fixed_vertices, dtype=np.int64))
    free = np.setdiff1d(np.arange(nv), fixed)
    pos = np.full(nv, -1, dtype=np.int64)
    pos[free] = np.arange(len(free))
    areas = mesh.vertex_areas(level)
    findings = check_deformation(bundle, mesh)
    raise_first_error(findings)
    report(0.0, "deformation: reading probes and range-flow")
    samples = read_probes(bundle, v.astype(np.float64), f,
                          skip=manifest_key(bundle.manifest, "plan.deformation.holdout"))
    n = len(free)
    U = np.full((3 * n, 3 * n), np.nan)
    have = np.zeros(n, dtype=bool)
    by_vertex: dict[int, list] = {}
    for s in samples:
        by_vertex.setdefault(s.vertex, []).append(s)
    n_spoiled, n_rejected, deficient, trimmed = 0, 0, [], []
    xf = v[free].astype(np.float64)
    edge = float(np.mean(np.linalg.norm(v[f[:, 0]].astype(np.float64) - v[f[:, 1]], axis=1)))
    probed = sorted(by_vertex.items())
    columns = ordered_map(_probed_column, probed, areas=areas, free=free, pos=pos, xf=xf, edge=edge, robust=robust)
    for k, ((j, ss), col) in enumerate(zip(probed, columns)):
        if col["rank"] < 3:
            deficient.append({"vertex": int(j), "rank": int(col["rank"])})
        n_spoiled += int((~col["keep"]).sum())
        trimmed += [s.probe_id for s, kept in zip(ss, col["keep"]) if not kept]
        n_rejected += col["rejected"]
        U[:, 3 * pos[j]:3 * pos[j] + 3] = col["X"].T
        have[pos[j]] = True
        if k % 10 == 0:
            report(0.1 + 0.7 * k / max(len(by_vertex), 1), f"deformation: column {k}/{len(by_vertex)}")
    diag = {"warnings": [w.message() for w in warnings_of(findings)], "probes_used": len(samples), "probes_trimmed": n_spoiled, "trimmed_ids": sorted(trimmed),
            "entries_rejected": n_rejected,
            "rank_deficient": deficient}
    cols = np.flatnonzero(have)
    unobs = np.isnan(U[:, np.repeat(have, 3)]).reshape(n, 3, -1).any(1)   # (n, 3·|have|)
    diag["unobserved_fraction"] = float(unobs.mean()) if unobs.size else 0.0
    if len(cols):
        counts = unobs[:, ::3].sum(0)           # a typical column: 75th percentile of holes
        worst = int(np.argmin(np.abs(counts - np.percentile(counts, 75))))
        diag["fill_example"] = {"vertex": int(free[cols[worst]]),
                                "unobserved": free[unobs[:, 3 * worst]].tolist()}
    if fill and len(cols):
        report(0.8, "deformation: reciprocity and Laplace fill")
        diag["reciprocity_filled"] = fill_by_reciprocity(U, have, areas[free])
        dof = np.repeat(have, 3)
        full = np.full((nv, 3, int(dof.sum()) ), np.nan)
        full[free] = U[:, dof].reshape(n, 3, -1)
        full = laplace_fill(full.reshape(nv, -1), f, fixed).reshape(nv, 3, -1)
        U[:, dof] = full[free].reshape(3 * n, -1)
    inferred = np.zeros(n, dtype=bool)
    if infer != "none" and fill and have.any():
        report(0.9, "deformation: inference of unprobed columns")
        inferred = _infer_unprobed(U, free, have, ~unobs[:, ::3], mesh, level, rec.probe_level,
                                   infer, diag)
    missing = ~(have | inferred)
    diag["unknown_columns"] = free[missing].tolist()
    diag["stand_in"] = stand_in_vertices(v.astype(np.float64), free, ~missing, missing)
    if missing.any():
        diag["warnings"].append(
            f"{int(missing.sum())} free vertices have no response (neither probed nor inferred, "
            f"infer={infer!r}): their columns are zero and measured = 0; a contact there uses the "
            "column of the nearest vertex with a response, which diagnostics['stand_in'] names for "
            "each (use infer='shifted' to infer them)")
    U[:, np.repeat(missing, 3)] = 0.0
    if fill:
        U = np.nan_to_num(U)
    A3 = np.repeat(areas[free], 3)
    AU = A3[:, None] * U
    diag["asymmetry"] = float(np.linalg.norm(AU - AU.T) / max(np.linalg.norm(AU), 1e-300)) if fill else None
    if symmetrize:
        U = 0.5 * (AU + AU.T) / A3[:, None]
    measured = np.where(have, 2, np.where(inferred, 1, 0)).astype(np.uint8)
    # no wall-clock times in the diagnostics: the same bundle must give a bit-identical model
    diag.update(symmetrized=bool(symmetrize), infer=infer, robust=bool(robust))
    report(1.0, "deformation: fitted")
    return GreensFunction(level=level, free_ids=free.astype(np.uint32), fixed_ids=fixed.astype(np.uint32),
                          vertex_areas=areas[free].astype(np.float32), U=U.astype(np.float32),
                          measured=measured, diagnostics=diag)
